# devo: genome language, compiler and runtime for morphogenetic robot swarms.
cmake_minimum_required(VERSION 3.25)
project(devo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DEVO_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(DEVO_WERROR "Treat warnings as errors" OFF)
option(DEVO_TESTS "Build the tests and benchmarks (needs ./setup.sh --dev)" ON)
option(DEVO_NATIVE "Compile for this machine's processor (-march=native)" ON)

# Floating-point results must not depend on the processor: no fused multiply-adds, which
# -march=native would otherwise let the compiler contract a * b + c into (the simulator's runs
# and hashes are the same on every x86-64 machine). -march=native only picks the instructions
# (AVX, BMI): 7-12% more robot-steps per second on the simulator benchmark (README, Speed).
add_compile_options(-ffp-contract=off)
if(DEVO_NATIVE)
  add_compile_options(-march=native)
endif()

set(DEVO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(DEVO_WERROR)
  list(APPEND DEVO_WARNINGS -Werror)
endif()

if(DEVO_FUZZ)
  # Coverage for libFuzzer on all of our code; the fuzz targets add -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(antlr4-runtime 4.9 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_program(ANTLR4_TOOL antlr4 REQUIRED)

if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # ANTLR 4.9's InterpreterDataReader.h does not compile with clang + libstdc++; hide it.
  configure_file(cmake/antlr-clang-overlay.yaml.in antlr-clang-overlay.yaml @ONLY)
  add_compile_options(-ivfsoverlay ${PROJECT_BINARY_DIR}/antlr-clang-overlay.yaml)
endif()

# Executables export their symbols: code of the generated-C++ engine, loaded at run time,
# calls the agent core linked into them.
set(CMAKE_ENABLE_EXPORTS ON)

enable_testing()

# `cmake --install build --prefix PREFIX`: PREFIX/bin/devo, the agent-core headers its
# generated-C++ engine compiles genomes against (PREFIX/share/devo/include), the shipped genomes
# and experiments (PREFIX/share/devo/genomes) and the documentation (PREFIX/share/doc/devo).
include(GNUInstallDirs)
set(DEVO_INSTALL_INCLUDE_DIR ${CMAKE_INSTALL_DATADIR}/devo/include)

add_subdirectory(runtime)
add_subdirectory(support)
add_subdirectory(compiler)
add_subdirectory(experiment)
add_subdirectory(targets/psiswarm)
add_subdirectory(targets/host)
if(DEVO_TESTS)
  add_subdirectory(harness)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()

install(DIRECTORY genomes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/devo/genomes
        FILES_MATCHING PATTERN "*.genome" PATTERN "*.experiment")
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
