include(GoogleTest)
# Sanitizer build: Fast DDS 2.9.1 trips new-delete-type-mismatch inside itself (README, "Dependencies"). It also
# leaves its type-object singletons to the OS at exit: the debug test preset sets LSAN_OPTIONS to
# tests/lsan.supp (one ENVIRONMENT list entry is all gtest_discover_tests passes through).
set(test_env "ASAN_OPTIONS=new_delete_type_mismatch=0:detect_leaks=1")

# Unit and single-process tests: run in parallel.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER test_sources EXCLUDE REGEX "/swarm/")
add_executable(skyweave_tests ${test_sources})
target_compile_options(skyweave_tests PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave_tests PRIVATE skyweave_launcher skyweave_dds GTest::gtest_main)
# What run.json and --version must say of this build, known here without their code.
set(expected_build SKYWEAVE_EXPECTED_VERSION="${PROJECT_VERSION}"
                   SKYWEAVE_EXPECTED_MARCH="$<$<BOOL:${SKYWEAVE_NATIVE}>:native>")
target_compile_definitions(skyweave_tests PRIVATE
  SKYWEAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKYWEAVE_BINARY="$<TARGET_FILE:skyweave>"
  ${expected_build})
add_dependencies(skyweave_tests skyweave)
gtest_discover_tests(skyweave_tests PROPERTIES ENVIRONMENT "${test_env}" DISCOVERY_TIMEOUT 60)

# Every #include of the project's code against the layer table (layers.txt).
add_test(NAME include_graph
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/include_graph.sh ${PROJECT_SOURCE_DIR})
# Every C++ file as .clang-format says.
add_test(NAME format_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh)

# Whole swarms of real processes over real Fast DDS: one at a time (they count processes and
# shared-memory segments of the machine, and two cores are all there is).
add_executable(skyweave_rogue tools/rogue.cc)
target_compile_options(skyweave_rogue PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave_rogue PRIVATE skyweave_app)

# swarm/recorder_test.cc builds tests/tools/cyclone_reader.c itself, against Debian's Cyclone DDS
# (installed by the test when missing) and Cyclone's own C types of idl/: not a target here.
file(GLOB swarm_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarm/*_test.cc)
add_executable(skyweave_swarm_tests ${swarm_test_sources})
target_compile_options(skyweave_swarm_tests PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave_swarm_tests PRIVATE skyweave_launcher GTest::gtest_main)
target_compile_definitions(skyweave_swarm_tests PRIVATE
  SKYWEAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKYWEAVE_BINARY="$<TARGET_FILE:skyweave>"
  ${expected_build}
  SKYWEAVE_ROGUE="$<TARGET_FILE:skyweave_rogue>")
add_dependencies(skyweave_swarm_tests skyweave skyweave_rogue)
gtest_discover_tests(skyweave_swarm_tests
  PROPERTIES ENVIRONMENT "${test_env}" RUN_SERIAL TRUE TIMEOUT 600 DISCOVERY_TIMEOUT 60)
