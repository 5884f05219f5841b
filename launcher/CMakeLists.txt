add_library(skyweave_launcher STATIC sim_run.cc progress.cc)
target_compile_options(skyweave_launcher PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave_launcher PUBLIC skyweave_env_role skyweave_uav_role skyweave_bs_role)

add_executable(skyweave main.cc)
target_compile_options(skyweave PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave PRIVATE skyweave_launcher CLI11::CLI11)
