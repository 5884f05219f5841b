include(GoogleTest)
# Sanitizer build: Fast DDS 2.9.1 trips new-delete-type-mismatch inside itself (docs/dependencies.md). It also
# leaves its type-object singletons to the OS at exit: the debug test preset sets LSAN_OPTIONS to
# tests/lsan.supp (one ENVIRONMENT list entry is all gtest_discover_tests passes through).
set(test_env "ASAN_OPTIONS=new_delete_type_mismatch=0:detect_leaks=1")

# Unit and single-process tests: run in parallel.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER test_sources EXCLUDE REGEX "/swarm/")
add_executable(skyweave_tests ${test_sources})
target_compile_options(skyweave_tests PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave_tests PRIVATE skyweave_launcher skyweave_dds skyweave_app GTest::gtest_main)
# What run.json and --version must say of this build, known here without their code.
set(expected_build SKYWEAVE_EXPECTED_VERSION="${PROJECT_VERSION}"
                   SKYWEAVE_EXPECTED_MARCH="${SKYWEAVE_MARCH}")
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
# Nothing on the result path that rounds differently on another CPU (CPU-dispatched libm calls,
# approximate instructions).
add_test(NAME cpu_independent_code
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cpu_independent_code.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})

# The docker-compose experiment for real (docs/deployment.md): a private Docker daemon in a network
# namespace of its own, the image, a 3-UAV run equal to sim, nothing left behind. Alone: it builds
# the release binaries and runs containers. About 1 min once built (7 more for a release build from
# nothing, 1-2 more for a first debootstrap): the timeout leaves room for a slow mirror.
add_test(NAME compose_smoke COMMAND ${PROJECT_SOURCE_DIR}/scripts/compose-smoke.sh)
set_tests_properties(compose_smoke PROPERTIES RUN_SERIAL TRUE TIMEOUT 2400)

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

# Several hosts without multicast: network namespaces as hosts joined by a bridge, discovery
# through fast-discovery-server, the results byte-identical to a sim of this build (needs root).
add_test(NAME multihost_smoke
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/multihost-smoke.sh $<TARGET_FILE_DIR:skyweave>)
set_tests_properties(multihost_smoke PROPERTIES ENVIRONMENT "${test_env}" RUN_SERIAL TRUE TIMEOUT 900)
