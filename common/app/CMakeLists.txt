add_library(skyweave_app STATIC role_process.cc)
target_compile_options(skyweave_app PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave_app PUBLIC skyweave_dds CLI11::CLI11)
