add_executable(model_bench model_bench.cc)
target_link_libraries(model_bench PRIVATE skyweave_env_role skyweave_bs_role benchmark::benchmark)
include(${CMAKE_CURRENT_SOURCE_DIR}/bo_measure.cmake)
add_executable(learn_bench learn_bench.cc)
target_link_libraries(learn_bench PRIVATE skyweave_learn benchmark::benchmark)
# The single-core FP32 peak the MADDPG GFLOP/s are measured against (README "Performance"):
# x86 vector intrinsics of the ISA this build targets (AVX2 + FMA or AVX-512), so only with a
# -march that has them (x86-64-v3, native).
if(SKYWEAVE_MARCH AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_executable(peak_flops peak_flops.cc)
  target_compile_options(peak_flops PRIVATE ${SKYWEAVE_WARNINGS})
  target_link_libraries(peak_flops PRIVATE Eigen3::Eigen)
endif()
add_executable(journal_bench journal_bench.cc)
target_link_libraries(journal_bench PRIVATE skyweave_io skyweave_dds benchmark::benchmark)
