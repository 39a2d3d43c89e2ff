# `cmake --install` gives a devo that runs on its own: its generated-C++ engine compiles genomes
# against the headers installed next to it, not against the build tree.
#   cmake -DBUILD=<build dir> -DROOT=<scratch dir> -P install.cmake
file(REMOVE_RECURSE "${ROOT}")
file(MAKE_DIRECTORY "${ROOT}")
file(REAL_PATH "${ROOT}" ROOT)
set(prefix "${ROOT}/prefix")
set(devo "${prefix}/bin/devo")
set(headers "${prefix}/share/devo/include/runtime/core")

function(run_devo output status)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DEVO_INCLUDE_DIR
                            "DEVO_CACHE_DIR=${ROOT}/cache" "${devo}" ${ARGN}
                    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE result)
    set(${output} "${out}${err}" PARENT_SCOPE)
    set(${status} "${result}" PARENT_SCOPE)
endfunction()

execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}"
                OUTPUT_QUIET RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "cmake --install failed: ${status}")
endif()
foreach(file "${devo}" "${headers}/agent.h" "${prefix}/share/devo/genomes/chain_9.experiment"
        "${prefix}/share/devo/genomes/chain.genome" "${prefix}/share/doc/devo/cli.md")
    if(NOT EXISTS "${file}")
        message(FATAL_ERROR "not installed: ${file}")
    endif()
endforeach()

run_devo(out status --version)
if(NOT out MATCHES "generated-C\\+\\+ engine: agent-core headers in ${headers}\n")
    message(FATAL_ERROR "the installed devo does not use the installed headers:\n${out}")
endif()

# An installed experiment, on the generated-C++ engine, compiled into an empty cache.
set(experiment "${prefix}/share/devo/genomes/chain_9.experiment")
run_devo(out status sim "${experiment}" --engine cpp --seed 3 --out "${ROOT}/out")
if(NOT status EQUAL 0 OR NOT out MATCHES "chain-9 seed 3: passed after")
    message(FATAL_ERROR "devo sim with the installed devo: status ${status}\n${out}")
endif()
file(GLOB objects "${ROOT}/cache/genome-*.so")
list(LENGTH objects count)
if(NOT count EQUAL 1)
    message(FATAL_ERROR "expected one compiled genome in the cache: ${objects}")
endif()

# The compile reads the installed headers: one that fails to compile fails the engine, and
# the reason names it.
file(APPEND "${headers}/agent.h" "\n#error installed header read\n")
run_devo(out status sim "${experiment}" --engine cpp --seed 3 --out "${ROOT}/out")
if(NOT status STREQUAL "1" OR NOT out MATCHES "${headers}/agent.h:[0-9]+:[0-9]+: error: #error installed header read")
    message(FATAL_ERROR "an edited installed header did not reach the compile: status ${status}\n${out}")
endif()

# Without installed headers it falls back to the build's copy, and says so.
file(REMOVE_RECURSE "${prefix}/share/devo/include")
run_devo(out status --version)
if(NOT out MATCHES "agent-core headers in ${BUILD}/engine-include/runtime/core\n")
    message(FATAL_ERROR "without installed headers, not the build's copy:\n${out}")
endif()
