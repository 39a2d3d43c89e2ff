# CMake toolchain file: bare-metal Cortex-M3 with the GNU Arm Embedded toolchain
# (Debian: gcc-arm-none-eabi). Use with
#   cmake -S targets/cortex-m3 -B build-m3 -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake
#
# Only the CPU is set here; what may be included and linked (freestanding headers only, no C or
# C++ library) is the project's policy and lives in targets/cortex-m3/CMakeLists.txt.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(DEVO_ARM_PREFIX "arm-none-eabi-" CACHE STRING "Prefix of the bare-metal Arm tools")

find_program(CMAKE_C_COMPILER ${DEVO_ARM_PREFIX}gcc REQUIRED)
find_program(CMAKE_CXX_COMPILER ${DEVO_ARM_PREFIX}g++ REQUIRED)
find_program(CMAKE_ASM_COMPILER ${DEVO_ARM_PREFIX}gcc REQUIRED)
find_program(CMAKE_OBJCOPY ${DEVO_ARM_PREFIX}objcopy REQUIRED)
find_program(CMAKE_SIZE ${DEVO_ARM_PREFIX}size REQUIRED)
find_program(CMAKE_NM ${DEVO_ARM_PREFIX}nm REQUIRED)

# No OS to link a test program against: compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(DEVO_ARM_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(CMAKE_C_FLAGS_INIT "${DEVO_ARM_CPU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${DEVO_ARM_CPU_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${DEVO_ARM_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${DEVO_ARM_CPU_FLAGS}")

# Never pick up host libraries or headers when searching.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
