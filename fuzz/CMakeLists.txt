# The libFuzzer targets (docs/security.md): TARGET_fuzz.cc feeds one input reader; corpus/TARGET/
# holds its seeds and regressions/TARGET/ every input that once crashed it (replayed by ctest).
# Built only with SKYWEAVE_FUZZ (the `fuzz` preset), where the whole project is instrumented.
set(skyweave_fuzzers config sample checkpoint journal)
skyweave_layer_uses(fuzz fuzz_uses)

foreach(target ${skyweave_fuzzers})
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_compile_options(${target}_fuzz PRIVATE ${SKYWEAVE_WARNINGS})
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target}_fuzz PRIVATE ${fuzz_uses})
endforeach()

# fuzz/seed_corpus.cc: the binary seeds from a real run (scripts/fuzz.sh --seeds).
add_executable(seed_corpus seed_corpus.cc)
target_compile_options(seed_corpus PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(seed_corpus PRIVATE ${fuzz_uses})

# In the suite: each fuzzer replays its regressions, then mutates its seeds for a few seconds
# (a fixed generator seed; new inputs go to the build tree, never into the committed corpus).
foreach(target ${skyweave_fuzzers})
  add_test(NAME fuzz_${target}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ctest_run.sh $<TARGET_FILE:${target}_fuzz>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/ctest-fuzz/${target} ${target})
  set_tests_properties(fuzz_${target} PROPERTIES TIMEOUT 300)
endforeach()
