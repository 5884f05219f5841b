include(GoogleTest)
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(skyweave_tests ${test_sources})
target_compile_options(skyweave_tests PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave_tests PRIVATE skyweave_launcher skyweave_dds GTest::gtest_main)
target_compile_definitions(skyweave_tests PRIVATE
  SKYWEAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKYWEAVE_BINARY="$<TARGET_FILE:skyweave>")
add_dependencies(skyweave_tests skyweave)
# Sanitizer build: Fast DDS 2.9.1 trips new-delete-type-mismatch inside itself (FACTS.md).
gtest_discover_tests(skyweave_tests
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0:detect_leaks=1"
  DISCOVERY_TIMEOUT 60)
