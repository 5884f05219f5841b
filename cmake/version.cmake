# Writes the build's generated build_info.cc (common/version/version.h) from its template; run at
# every build (common/CMakeLists.txt), so the commit is the one the sources are at when they are
# compiled, not when CMake configured. configure_file writes only a changed text: an unchanged
# commit recompiles nothing. A source tree that is not the top of a git checkout (a tarball, even
# one unpacked inside another repository) says "unknown".
#
#   cmake -DSOURCE_DIR=... -DGIT_EXECUTABLE=... -DTEMPLATE=... -DOUTPUT=... -DSKYWEAVE_...=... -P version.cmake
set(SKYWEAVE_COMMIT unknown)
if(GIT_EXECUTABLE)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE top_status ERROR_QUIET)
  file(REAL_PATH "${SOURCE_DIR}" source_real)
  if(top_status EQUAL 0 AND top)
    file(REAL_PATH "${top}" top_real)
  endif()
  if(top_status EQUAL 0 AND top_real STREQUAL source_real)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                    WORKING_DIRECTORY ${SOURCE_DIR}
                    OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE status ERROR_QUIET)
    if(status EQUAL 0 AND commit)
      set(SKYWEAVE_COMMIT ${commit})
    endif()
  endif()
endif()
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
