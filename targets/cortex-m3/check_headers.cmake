# The negative header check: with exactly the flags the core is built with, a file that
# includes a host header must fail to compile, and the freestanding headers must still work.
# Run as: cmake -DFLAGS_FILE=freestanding_flags.cmake -DWORK_DIR=dir -P check_headers.cmake
# (FLAGS_FILE sets DEVO_M3_CXX and DEVO_M3_CXX_FLAGS, written by CMakeLists.txt).
include("${FLAGS_FILE}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(try_header header expect_ok)
  string(MAKE_C_IDENTIFIER "${header}" id)
  set(source "${WORK_DIR}/header_${id}.cpp")
  file(WRITE "${source}" "#include ${header}\nint devo_header_check;\n")
  execute_process(
    COMMAND ${DEVO_M3_CXX} ${DEVO_M3_CXX_FLAGS} -c "${source}" -o "${WORK_DIR}/header_${id}.o"
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect_ok)
    if(NOT result EQUAL 0)
      message(FATAL_ERROR "header check: ${header} must compile freestanding but did not:\n${err}")
    endif()
    message(STATUS "header check: ${header} compiles (allowed)")
  else()
    if(result EQUAL 0)
      message(FATAL_ERROR "header check: ${header} compiled, but the core's flags must refuse it")
    endif()
    if(NOT err MATCHES "No such file or directory")
      message(FATAL_ERROR "header check: ${header} failed for another reason than a missing "
                          "header (is the check itself broken?):\n${err}")
    endif()
    message(STATUS "header check: ${header} refused (good)")
  endif()
endfunction()

# Allowed: the two C headers of the core and the core's own headers.
foreach(header <stdint.h> <stddef.h> "\"runtime/core/vm.h\"")
  try_header(${header} TRUE)
endforeach()

# Refused: C++ library headers, newlib's C headers, and the project's host-side code.
foreach(header <vector> <string> <cstdio> <iostream> <memory> <cstring> <stdio.h> <stdlib.h>
               <string.h> <math.h> <assert.h> "\"compiler/ast.h\"")
  try_header(${header} FALSE)
endforeach()

file(WRITE "${WORK_DIR}/header_check.ok" "")
