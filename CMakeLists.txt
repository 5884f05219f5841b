cmake_minimum_required(VERSION 3.25)
project(skyweave VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The code generation target (-march). Results are a function of the config, the seed and the
# binary: every CPU that runs one binary gives the same bits (docs/performance.md, "Build
# targets"), but another target rounds differently (FMA, vector width). x86-64-v3 (AVX2, FMA:
# Intel since 2013, AMD since 2015) is the release default; native is faster on AVX-512 CPUs and
# gives that machine's own results; empty = the compiler's default (x86-64, SSE2).
set(SKYWEAVE_MARCH "" CACHE STRING "-march for the project's code: x86-64-v3, native, ... (empty: compiler default)")
option(SKYWEAVE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SKYWEAVE_BENCH "Build the Google Benchmark programs in bench/" ON)
# The libFuzzer targets of fuzz/ (clang only, docs/security.md): the project's code instrumented
# for coverage-guided fuzzing with ASan and UBSan, and for source line coverage reports.
option(SKYWEAVE_FUZZ "Build the libFuzzer targets of fuzz/ instead of the programs and tests" OFF)

# Every dependency comes from Debian (see README, "Dependencies").
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

if(SKYWEAVE_MARCH)
  add_compile_options(-march=${SKYWEAVE_MARCH})
endif()
if(SKYWEAVE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKYWEAVE_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  # -O1: what libFuzzer's documentation recommends, fast enough and the stack traces still exact.
  add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer
                      -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fprofile-instr-generate -fcoverage-mapping)
  add_link_options(-fsanitize=address,undefined -fprofile-instr-generate)
endif()
if(SKYWEAVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings as errors for the project's own code; generated IDL code is built without them.
# -Wrestrict: GCC 12 at -O3 reports false positives on std::string concatenation (GCC bug 105329).
set(SKYWEAVE_WARNINGS -Wall -Wextra -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND SKYWEAVE_WARNINGS -Wno-restrict)
endif()
if(SKYWEAVE_MARCH STREQUAL "native")
  # GCC 12 reports -Wmaybe-uninitialized inside its own avx512fintrin.h when Eigen's AVX-512 code is
  # inlined into ours (a false positive in a system header it still attributes to our file).
  list(APPEND SKYWEAVE_WARNINGS -Wno-maybe-uninitialized)
endif()

include_directories(${PROJECT_SOURCE_DIR})
# Every program in one folder: the launcher finds skyweave-env/-uav/-bs next to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The layers (layers.txt): a layer's library links PUBLIC what the table says it uses, so its
# users get those too, and nothing more.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/layers.txt)
file(STRINGS ${PROJECT_SOURCE_DIR}/layers.txt skyweave_layer_rows REGEX "^[a-z]")
# `out` = the targets layer `layer` uses (skyweave_USED for each USED in its row).
function(skyweave_layer_uses layer out)
  foreach(row ${skyweave_layer_rows})
    string(REGEX REPLACE "#.*" "" row "${row}")
    string(REGEX REPLACE "[ \t]+" ";" row "${row}")
    list(POP_FRONT row name)
    if(name STREQUAL layer)
      list(POP_FRONT row)  # the folder
      list(FILTER row EXCLUDE REGEX "^$")
      list(TRANSFORM row PREPEND skyweave_)
      set(${out} ${row} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "layer ${layer} is not in layers.txt")
endfunction()

# Archiving a static library never resolves symbols, and a program that uses it fails only for
# the objects it pulls in, linked with whatever else it links: a call into a layer above would go
# unnoticed. The link check of a layer is a do-nothing program that takes every object of the
# layer's archive and only what layers.txt lets the layer use; it links only if nothing is left
# undefined, so such a call fails the build. One small link per layer, redone only when its
# archive changes.
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/link_check_main.cc CONTENT "int main() { return 0; }\n")
add_library(skyweave_link_check_main OBJECT ${CMAKE_BINARY_DIR}/link_check_main.cc)
function(skyweave_link_check layer)
  add_executable(skyweave_${layer}_link_check $<TARGET_OBJECTS:skyweave_link_check_main>)
  target_link_libraries(skyweave_${layer}_link_check PRIVATE
                        "$<LINK_LIBRARY:WHOLE_ARCHIVE,skyweave_${layer}>")
  set_target_properties(skyweave_${layer}_link_check PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/link_checks)
endfunction()

# Layer `layer` as library skyweave_<layer> from the .cc files of the caller's folder, or of the
# subfolders DIRS of it, without those matching EXCLUDE (a regex), with its link check.
function(skyweave_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXCLUDE" "DIRS")
  if(NOT arg_DIRS)
    set(arg_DIRS .)
  endif()
  set(sources)
  foreach(dir ${arg_DIRS})
    file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cc)
    list(APPEND sources ${dir_sources})
  endforeach()
  if(arg_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${arg_EXCLUDE}")
  endif()
  add_library(skyweave_${layer} STATIC ${sources})
  target_compile_options(skyweave_${layer} PRIVATE ${SKYWEAVE_WARNINGS})
  skyweave_layer_uses(${layer} uses)
  target_link_libraries(skyweave_${layer} PUBLIC ${uses})
  skyweave_link_check(${layer})
endfunction()

# A role folder: its logic as layer <name>_role (for sim and tests; DIRS as for skyweave_layer)
# and its main.cc as the process `program`, which links what layer <name>_main uses.
function(skyweave_role name program)
  skyweave_layer(${name}_role EXCLUDE "/main\\.cc$" ${ARGN})
  add_executable(${program} main.cc)
  target_compile_options(${program} PRIVATE ${SKYWEAVE_WARNINGS})
  skyweave_layer_uses(${name}_main uses)
  target_link_libraries(${program} PRIVATE ${uses})
endfunction()

# The fuzz build makes only the fuzzers and the libraries they link.
set(skyweave_product_only "")
if(SKYWEAVE_FUZZ)
  set(skyweave_product_only EXCLUDE_FROM_ALL)
endif()
add_subdirectory(idl ${skyweave_product_only})
add_subdirectory(common ${skyweave_product_only})
add_subdirectory(common/transport ${skyweave_product_only})
add_subdirectory(common/app ${skyweave_product_only})
add_subdirectory(environment ${skyweave_product_only})
add_subdirectory(uav_agent ${skyweave_product_only})
add_subdirectory(bs_agent ${skyweave_product_only})

enable_testing()
if(SKYWEAVE_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(launcher)
add_subdirectory(tests)
if(SKYWEAVE_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
