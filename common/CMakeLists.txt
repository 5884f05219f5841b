# The model layers and what sits on them (layers.txt says what each may use); one library per
# folder, its files found by glob.
# What this build is (common/version/version.h). The flags and the target are known now; the
# commit is taken at every build (cmake/version.cmake), so a new commit shows without reconfiguring.
skyweave_layer(version DIRS version)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
get_property(added_options DIRECTORY PROPERTY COMPILE_OPTIONS)
list(JOIN added_options " " added_options)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${added_options}"
       build_cxx_flags)
string(REGEX REPLACE " +" " " build_cxx_flags "${build_cxx_flags}")
# The last -march wins, as in the compiler.
set(build_march "")
string(REGEX MATCHALL "-march=[^ ]+" build_marches "${build_cxx_flags}")
if(build_marches)
  list(GET build_marches -1 build_march)
  string(REPLACE "-march=" "" build_march "${build_march}")
endif()
# -march=native names no CPU: GCC tells which one it means on this machine.
set(build_march_native "")
if(build_march STREQUAL "native" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
                  OUTPUT_VARIABLE target_help ERROR_QUIET)
  if(target_help MATCHES "-march=[ \t]+([^ \t\n]+)")
    set(build_march_native ${CMAKE_MATCH_1})
  endif()
endif()
find_package(Git QUIET)
set(build_info_cc ${CMAKE_CURRENT_BINARY_DIR}/version/build_info.cc)
add_custom_target(skyweave_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/version/build_info.cc.in -DOUTPUT=${build_info_cc}
          -DSKYWEAVE_VERSION=${PROJECT_VERSION}
          "-DSKYWEAVE_COMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DSKYWEAVE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DSKYWEAVE_MARCH=${build_march}
          -DSKYWEAVE_MARCH_NATIVE=${build_march_native} "-DSKYWEAVE_CXX_FLAGS=${build_cxx_flags}"
          -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${build_info_cc}
  COMMENT "build info: the source tree's git commit"
  VERBATIM)
target_sources(skyweave_version PRIVATE ${build_info_cc})
add_dependencies(skyweave_version skyweave_build_info)

# The elementary functions of the result path (common/math/elementary.h): compiled without
# contraction into FMA, so that they are the arithmetic they are written as, whatever the target.
skyweave_layer(math DIRS math)
target_compile_options(skyweave_math PRIVATE -ffp-contract=off)
skyweave_layer(util DIRS util)
target_link_libraries(skyweave_util PUBLIC Eigen3::Eigen)
skyweave_layer(model DIRS model)
skyweave_layer(formation DIRS formation)
skyweave_layer(learn DIRS learn)
target_link_libraries(skyweave_learn PUBLIC Eigen3::Eigen)
# errno is never read: std::sqrt may then be the vector instruction alone (Adam's update).
target_compile_options(skyweave_learn PRIVATE -fno-math-errno)
skyweave_layer(bo DIRS bo)
# The EI maximizer: NLopt's C++ header wraps the C library (no NLopt::nlopt_cxx is exported).
target_link_libraries(skyweave_bo PUBLIC Eigen3::Eigen NLopt::nlopt)
# Intervals and tests over seeds for `skyweave experiment draw`: the standard library only.
skyweave_layer(stats DIRS stats)
skyweave_layer(io DIRS io)
# spdlog for fmt, which it brings along.
target_link_libraries(skyweave_io PUBLIC yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json)
# zlib for the journal's CRC-32.
target_link_libraries(skyweave_io PRIVATE ZLIB::ZLIB)
skyweave_layer(protocol DIRS protocol)
