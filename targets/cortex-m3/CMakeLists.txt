# The Cortex-M3 builds of the agent core (a standalone project, cross-compiled):
#   cmake -S targets/cortex-m3 -B build-m3 -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake -DDEVO_HOST_TOOL=build/devo
#   cmake --build build-m3
# targets/cortex-m3/build.sh does this, checks, and prints the sizes (docs/firmware-build.md).
#
# - devo_core_m3: runtime/core/*.cpp but the host's speed paths, with only the compiler's
#   freestanding headers reachable, so the build fails if the core includes a host header;
# - header_check: proves that with the same flags a host header does not compile;
# - size_probe.elf: core + VM + one genome image + our start-up, linked without any C or C++
#   library for the PsiSwarm's LPC1768 (512 KB flash, 32 KB RAM), sizes printed;
# - qemu_probe.elf: the same scene, semihosted, for QEMU's lm3s6965evb.
cmake_minimum_required(VERSION 3.25)
project(devo_cortex_m3 LANGUAGES C CXX)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "configure with -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake")
endif()

get_filename_component(DEVO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

set(DEVO_HOST_TOOL "${DEVO_ROOT}/build/devo" CACHE FILEPATH
    "The host devo command (builds the genome image that the probes embed)")
set(DEVO_GENOME "${DEVO_ROOT}/genomes/branched.genome" CACHE FILEPATH
    "The genome embedded in the probes")
set(DEVO_M3_CAPACITIES "-DDEVO_TARGET_PSISWARM;-include;${DEVO_ROOT}/targets/psiswarm/capacities.h"
    CACHE STRING "The agent core's capacities on the robot (targets/psiswarm/capacities.h)")
set(DEVO_M3_STACK_SIZE 1024 CACHE STRING "Main stack reserved by the linker (bytes)")
set(DEVO_PROBE_STEPS 64 CACHE STRING "Steps of the QEMU run")
option(DEVO_M3_WERROR "Treat warnings as errors in the Cortex-M3 build" OFF)

# ---------------------------------------------------------------- the freestanding setup

# GCC's own include directory holds only freestanding headers (stdint.h, stddef.h, stdarg.h,
# float.h, ...). -nostdinc removes everything else: newlib's C headers and libstdc++.
execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=include
                OUTPUT_VARIABLE DEVO_M3_GCC_INCLUDE OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT EXISTS "${DEVO_M3_GCC_INCLUDE}/stdint.h")
  message(FATAL_ERROR "no freestanding stdint.h in '${DEVO_M3_GCC_INCLUDE}'")
endif()

# The include root offers the core and this target, nothing else of the repository, so the
# core cannot reach compiler/ or other host-side code either.
set(DEVO_M3_INCLUDE_ROOT "${CMAKE_CURRENT_BINARY_DIR}/include")
file(MAKE_DIRECTORY "${DEVO_M3_INCLUDE_ROOT}/runtime" "${DEVO_M3_INCLUDE_ROOT}/targets")
foreach(dir runtime/core targets/cortex-m3)
  file(REMOVE "${DEVO_M3_INCLUDE_ROOT}/${dir}")
  file(CREATE_LINK "${DEVO_ROOT}/${dir}" "${DEVO_M3_INCLUDE_ROOT}/${dir}" SYMBOLIC)
endforeach()

set(DEVO_M3_ARCH_FLAGS -mcpu=cortex-m3 -mthumb -mfloat-abi=soft)
set(DEVO_M3_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(DEVO_M3_WERROR)
  list(APPEND DEVO_M3_WARNINGS -Werror)
endif()
# Every C++ file of this project is compiled with exactly these flags (plus warnings). Link-time
# optimisation inlines across the core, the VM and the verifier: about 1.5 KB less flash.
set(DEVO_M3_CXX_FLAGS
    -std=c++20 ${DEVO_M3_ARCH_FLAGS} -Os -flto
    -ffreestanding -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit
    -nostdlib -ffunction-sections -fdata-sections
    -nostdinc -nostdinc++ -isystem ${DEVO_M3_GCC_INCLUDE} -I${DEVO_M3_INCLUDE_ROOT}
    ${DEVO_M3_CAPACITIES})
set(DEVO_M3_C_FLAGS
    -std=gnu11 ${DEVO_M3_ARCH_FLAGS} -Os -ffreestanding -nostdlib -ffunction-sections
    -fdata-sections -nostdinc -isystem ${DEVO_M3_GCC_INCLUDE} -Wall -Wextra)

# CMake's own flags (CMAKE_CXX_FLAGS, build types) are not used: the lists above are all.
set(CMAKE_CXX_FLAGS "")
set(CMAKE_C_FLAGS "")
foreach(config DEBUG RELEASE RELWITHDEBINFO MINSIZEREL)
  set(CMAKE_CXX_FLAGS_${config} "")
  set(CMAKE_C_FLAGS_${config} "")
endforeach()

# The same flags for the header check script.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/freestanding_flags.cmake"
     "set(DEVO_M3_CXX \"${CMAKE_CXX_COMPILER}\")\nset(DEVO_M3_CXX_FLAGS \"${DEVO_M3_CXX_FLAGS}\")\n")

# ---------------------------------------------------------------- the agent core

file(GLOB DEVO_CORE_SOURCES CONFIGURE_DEPENDS "${DEVO_ROOT}/runtime/core/*.cpp")
# Not the host's speed paths (the memos and the AVX-512 spring lanes, off on the robot: agent.h,
# spring_lanes.h): the robot's step is agent.cpp alone.
list(FILTER DEVO_CORE_SOURCES EXCLUDE REGEX "/(agent_memo|spring_lanes)\\.cpp$")
add_library(devo_core_m3 STATIC ${DEVO_CORE_SOURCES})
target_compile_options(devo_core_m3 PRIVATE ${DEVO_M3_CXX_FLAGS} ${DEVO_M3_WARNINGS} -fstack-usage)

add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/header_check/header_check.ok
  COMMAND ${CMAKE_COMMAND} -DFLAGS_FILE=${CMAKE_CURRENT_BINARY_DIR}/freestanding_flags.cmake
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/header_check
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake
          ${CMAKE_CURRENT_BINARY_DIR}/freestanding_flags.cmake
  COMMENT "Checking that host headers do not compile with the core's flags"
  VERBATIM)
add_custom_target(header_check ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/header_check/header_check.ok)

# ---------------------------------------------------------------- the genome image

get_filename_component(DEVO_GENOME_NAME "${DEVO_GENOME}" NAME_WE)
set(DEVO_GENOME_IMAGE "${CMAKE_CURRENT_BINARY_DIR}/${DEVO_GENOME_NAME}.dvb")
set(DEVO_GENOME_SOURCE "${CMAKE_CURRENT_BINARY_DIR}/genome_image.cpp")
add_custom_command(
  OUTPUT ${DEVO_GENOME_IMAGE}
  COMMAND ${DEVO_HOST_TOOL} build ${DEVO_GENOME} -o ${DEVO_GENOME_IMAGE}
  DEPENDS ${DEVO_GENOME} ${DEVO_HOST_TOOL}
  COMMENT "Compiling ${DEVO_GENOME_NAME}.genome with the host devo tool"
  VERBATIM)
add_custom_command(
  OUTPUT ${DEVO_GENOME_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${DEVO_GENOME_IMAGE} -DOUTPUT=${DEVO_GENOME_SOURCE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_genome.cmake
  DEPENDS ${DEVO_GENOME_IMAGE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_genome.cmake
  COMMENT "Embedding ${DEVO_GENOME_NAME}.dvb"
  VERBATIM)

# ---------------------------------------------------------------- the probes

# The scene and the embedded image, shared by both boards.
add_library(devo_probe_m3 STATIC probe_scenario.cpp ${DEVO_GENOME_SOURCE})
target_compile_options(devo_probe_m3 PRIVATE ${DEVO_M3_CXX_FLAGS} ${DEVO_M3_WARNINGS})

# memcpy/memset and friends: not allowed to recognise their own loops as memcpy/memset, and
# outside link-time optimisation (which would drop them before it emits the calls to them).
add_library(devo_runtime_support_m3 STATIC runtime_support.cpp)
target_compile_options(devo_runtime_support_m3 PRIVATE ${DEVO_M3_CXX_FLAGS} ${DEVO_M3_WARNINGS}
                       -fno-builtin -fno-tree-loop-distribute-patterns -fno-lto)

# One firmware image: start-up, main, the scene, the core, then libgcc (the compiler's own
# support library, for the 64-bit division helpers), and nothing else.
function(devo_m3_firmware name linker_script)
  add_executable(${name} ${ARGN} startup.c)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINKER_LANGUAGE CXX)
  set_source_files_properties(startup.c PROPERTIES COMPILE_OPTIONS "${DEVO_M3_C_FLAGS}")
  target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${DEVO_M3_CXX_FLAGS}>
                         $<$<COMPILE_LANGUAGE:CXX>:${DEVO_M3_WARNINGS}>)
  target_link_libraries(${name} PRIVATE devo_probe_m3 devo_core_m3 devo_runtime_support_m3 gcc)
  target_link_options(${name} PRIVATE
    ${DEVO_M3_ARCH_FLAGS} -Os -flto -nostdlib -nostartfiles
    -Wl,--gc-sections -Wl,--print-memory-usage -Wl,--no-warn-rwx-segments
    -L${CMAKE_CURRENT_SOURCE_DIR} -T${linker_script}
    -Wl,--defsym=DEVO_STACK_SIZE=${DEVO_M3_STACK_SIZE}
    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/${linker_script} ${CMAKE_CURRENT_SOURCE_DIR}/sections.ld)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_SIZE} -A $<TARGET_FILE:${name}>
    COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}>
    VERBATIM)
  add_dependencies(${name} header_check)
endfunction()

devo_m3_firmware(size_probe lpc1768.ld size_probe.cpp)

devo_m3_firmware(qemu_probe lm3s6965.ld qemu_probe.cpp)
target_compile_definitions(qemu_probe PRIVATE DEVO_M3_PAINT_STACK
                           DEVO_PROBE_STEPS=${DEVO_PROBE_STEPS})

# What run_qemu.sh needs to build the same scene on the host and run QEMU.
string(REPLACE ";" " " DEVO_M3_CAPACITIES_WORDS "${DEVO_M3_CAPACITIES}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/probe_config.sh"
"# Written by targets/cortex-m3/CMakeLists.txt at configure time.
DEVO_ROOT='${DEVO_ROOT}'
DEVO_M3_CAPACITIES='${DEVO_M3_CAPACITIES_WORDS}'
DEVO_PROBE_STEPS='${DEVO_PROBE_STEPS}'
DEVO_GENOME_SOURCE='${DEVO_GENOME_SOURCE}'
DEVO_GENOME_NAME='${DEVO_GENOME_NAME}'
")
