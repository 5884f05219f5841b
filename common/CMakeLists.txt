file(GLOB_RECURSE common_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/formation/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/learn/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/bo/*.cc)
add_library(skyweave_common STATIC ${common_sources})
target_compile_options(skyweave_common PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave_common PUBLIC yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json
                      Eigen3::Eigen)
# bo/: the EI maximizer; NLopt's C++ header wraps the C library (no NLopt::nlopt_cxx is exported).
target_link_libraries(skyweave_common PUBLIC NLopt::nlopt)
