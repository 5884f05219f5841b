add_executable(model_bench model_bench.cc)
target_link_libraries(model_bench PRIVATE skyweave_env_role skyweave_bs_role benchmark::benchmark)
add_executable(learn_bench learn_bench.cc)
target_link_libraries(learn_bench PRIVATE skyweave_common benchmark::benchmark)
