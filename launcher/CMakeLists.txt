skyweave_layer(launcher EXCLUDE "/main\\.cc$" DIRS . figures)
target_link_libraries(skyweave_launcher PUBLIC CLI11::CLI11 spdlog::spdlog
                      nlohmann_json::nlohmann_json)
# `skyweave plot` runs the source tree's script; SKYWEAVE_PLOT_SCRIPT in the environment overrides.
target_compile_definitions(skyweave_launcher PRIVATE
  SKYWEAVE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot.py"
  SKYWEAVE_DRAW_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/experiment_draw.py")

add_executable(skyweave main.cc)
target_compile_options(skyweave PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave PRIVATE skyweave_launcher CLI11::CLI11)
add_dependencies(skyweave skyweave-env skyweave-uav skyweave-bs)
