# A devo sim run that fails leaves the files of an earlier run of the same name as they were:
#   cmake -DDEVO=<devo> -DEXPERIMENT=<file> -DOUT=<dir> -DNAME=<experiment-seedN> -P keeps_outputs.cmake
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
file(WRITE "${OUT}/${NAME}.json" "an earlier run\n")
execute_process(COMMAND "${DEVO}" sim "${EXPERIMENT}" --out "${OUT}" RESULT_VARIABLE status
                OUTPUT_QUIET ERROR_QUIET)
if(NOT status STREQUAL "1") # exactly: a crash is no status
    message(FATAL_ERROR "devo sim ${EXPERIMENT}: exit status ${status}, expected 1")
endif()
file(READ "${OUT}/${NAME}.json" kept)
if(NOT kept STREQUAL "an earlier run\n")
    message(FATAL_ERROR "the earlier ${NAME}.json was overwritten: ${kept}")
endif()
file(GLOB left "${OUT}/*")
list(LENGTH left count)
if(NOT count EQUAL 1)
    message(FATAL_ERROR "the failed run left files behind: ${left}")
endif()
