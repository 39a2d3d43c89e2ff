# Unit, golden, robustness and fuzz-corpus tests; ctest also runs `devo check` on genomes/.
find_package(GTest REQUIRED)
include(GoogleTest)

# Genome tests run once per engine: the VM, and the generated C++ (suffix .cpp), whose compiled
# genomes are cached in the build tree.
set(DEVO_ENGINE_CACHE "DEVO_CACHE_DIR=${PROJECT_BINARY_DIR}/engine-cache")
function(devo_discover_on_every_engine target)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 30
                       PROPERTIES ENVIRONMENT "DEVO_TEST_ENGINE=vm;${DEVO_ENGINE_CACHE}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 30 TEST_SUFFIX .cpp
                       PROPERTIES ENVIRONMENT "DEVO_TEST_ENGINE=cpp;${DEVO_ENGINE_CACHE}")
endfunction()

add_executable(front_end_tests
  unit/diagnostics_test.cpp
  unit/checker_test.cpp
  unit/robustness_test.cpp
  unit/golden_test.cpp)
target_link_libraries(front_end_tests PRIVATE devo_front GTest::gtest_main)
target_compile_options(front_end_tests PRIVATE ${DEVO_WARNINGS})
target_compile_definitions(front_end_tests PRIVATE DEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(front_end_tests DISCOVERY_TIMEOUT 30)

add_executable(core_tests core/phenotype_test.cpp core/core_test.cpp core/listings_golden_test.cpp core/bounds_test.cpp
                          core/fixed_test.cpp core/isa_test.cpp)
target_link_libraries(core_tests PRIVATE devo_harness devo_psiswarm_profile GTest::gtest_main)
target_compile_options(core_tests PRIVATE ${DEVO_WARNINGS})
target_compile_definitions(core_tests PRIVATE DEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
devo_discover_on_every_engine(core_tests)

# A fuzz target, tests/fuzz/fuzz_NAME.cpp over LIBRARY: with DEVO_FUZZ the libFuzzer binary
# fuzz_NAME, else a plain runner of its CORPUS directories as the test fuzz_corpus.NAME.
function(devo_fuzz_target name library)
  cmake_parse_arguments(FUZZ "" "" "COMPILE_OPTIONS;CORPUS;ENVIRONMENT" ${ARGN})
  add_library(devo_fuzz_${name} OBJECT fuzz/fuzz_${name}.cpp)
  target_link_libraries(devo_fuzz_${name} PUBLIC ${library})
  target_compile_options(devo_fuzz_${name} PRIVATE ${DEVO_WARNINGS} ${FUZZ_COMPILE_OPTIONS})
  if(DEVO_FUZZ)
    add_executable(fuzz_${name} $<TARGET_OBJECTS:devo_fuzz_${name}>)
    target_link_libraries(fuzz_${name} PRIVATE ${library} -fsanitize=fuzzer)
  else()
    add_executable(fuzz_corpus_${name} fuzz/run_corpus.cpp $<TARGET_OBJECTS:devo_fuzz_${name}>)
    target_link_libraries(fuzz_corpus_${name} PRIVATE ${library})
    target_compile_options(fuzz_corpus_${name} PRIVATE ${DEVO_WARNINGS})
    add_test(NAME fuzz_corpus.${name} COMMAND fuzz_corpus_${name} ${FUZZ_CORPUS})
    if(FUZZ_ENVIRONMENT)
      set_tests_properties(fuzz_corpus.${name} PROPERTIES ENVIRONMENT "${FUZZ_ENVIRONMENT}")
    endif()
  endif()
endfunction()

# The front end: any bytes through screen, lex, parse, check and render.
devo_fuzz_target(front_end devo_front
                 CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/front_end
                        ${CMAKE_CURRENT_SOURCE_DIR}/golden/check ${PROJECT_SOURCE_DIR}/genomes)
# The experiment loader: the shipped experiments, the test data and every golden experiment
# (each refused with a reason).
devo_fuzz_target(experiment devo_experiment_files
                 CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/golden/experiment
                        ${CMAKE_CURRENT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/genomes)

# The shipped genomes check clean, warnings included.
file(GLOB shipped_genomes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/genomes/*.genome)
add_test(NAME shipped_genomes_check_clean COMMAND devo check --werror ${shipped_genomes})

# Tests of a command's exit status (exactly: a crash or another status fails them) and of
# what it printed: MATCH over stdout and stderr, STDERR over stderr alone, REJECT over neither
# (tests/exit_status.cmake).
function(devo_status_test name)
  # PARSE_ARGV keeps a regular expression's semicolons; an empty one is not checked.
  cmake_parse_arguments(PARSE_ARGV 1 CHECK "" "STATUS;MATCH;STDERR;REJECT" "COMMAND")
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DSTATUS=${CHECK_STATUS} "-DMATCH=${CHECK_MATCH}"
                   "-DSTDERR=${CHECK_STDERR}" "-DREJECT=${CHECK_REJECT}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake -- ${CHECK_COMMAND})
endfunction()
# The common case: STATUS, and MATCH over both streams.
function(devo_exit_test name status match)
  devo_status_test(${name} STATUS ${status} MATCH "${match}" COMMAND ${ARGN})
endfunction()
set(devo $<TARGET_FILE:devo>)
# A command-line mistake's stderr: CLI11's one-line reason and the pointer to --help.
set(usage_hint "\nRun 'devo --help' for usage\\.\n$")

# The checker itself fails on a wrong status and on a crash.
devo_status_test(exit_status.refuses_a_wrong_status STATUS 1
                 STDERR "exit status 3, expected 0\n"
                 COMMAND ${CMAKE_COMMAND} -DSTATUS=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake
                         -- sh -c "exit 3")
devo_status_test(exit_status.refuses_a_crash STATUS 1
                 STDERR "exit status [^\n0-9][^\n]*, expected 0\n"
                 COMMAND ${CMAKE_COMMAND} -DSTATUS=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake
                         -- sh -c "kill -SEGV $$")

# The command line: help works, misuse is a one-line reason and exit 2, bad files exit 1.
add_test(NAME cli.help COMMAND devo --help)
add_test(NAME cli.check_help COMMAND devo check --help)
devo_status_test(cli.no_subcommand STATUS 2
                 STDERR "^devo: A subcommand is required${usage_hint}" COMMAND ${devo})
devo_status_test(cli.unknown_subcommand STATUS 2
                 STDERR "^devo: unknown command 'frobnicate'; the commands are [a-z, ]+${usage_hint}"
                 COMMAND ${devo} frobnicate)
devo_status_test(cli.misspelt_subcommand STATUS 2
                 STDERR "^devo: unknown command 'buidl'; did you mean 'build'[?]${usage_hint}"
                 COMMAND ${devo} buidl genomes/chain.genome)
devo_status_test(cli.check_without_files STATUS 2
                 STDERR "^devo: files is required${usage_hint}" COMMAND ${devo} check)
devo_status_test(cli.check_unknown_flag STATUS 2
                 STDERR "^devo: The following argument was not expected: --frob${usage_hint}"
                 COMMAND ${devo} check --frob ${PROJECT_SOURCE_DIR}/genomes/chain.genome)
devo_status_test(cli.check_missing_file STATUS 1
                 MATCH "no-such.genome: FAILED \\(1 error\\(s\\), 0 warning\\(s\\)\\)\n"
                 STDERR "^[^\n]*/no-such.genome: error: no such file \\[unreadable-file\\]\n$"
                 COMMAND ${devo} check ${CMAKE_CURRENT_BINARY_DIR}/no-such.genome)
devo_status_test(cli.check_directory STATUS 1
                 STDERR "^[^\n]*/genomes: error: is a directory, not a genome file \\[unreadable-file\\]\n$"
                 COMMAND ${devo} check ${PROJECT_SOURCE_DIR}/genomes)

# Image robustness (issue 3): every shipped genome's image, mutated (bit flips, truncations,
# splices, random corruptions), is refused with a reason or runs within its bounds; hand-made
# corruptions are refused with the precise reason.
add_executable(image_tests core/image_mutation_test.cpp)
target_link_libraries(image_tests PRIVATE devo_harness GTest::gtest_main)
target_compile_options(image_tests PRIVATE ${DEVO_WARNINGS})
target_compile_definitions(image_tests PRIVATE DEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Under the debug preset's sanitizers, undefined behaviour fails the test instead of a warning.
set(DEVO_SANITIZER_ENV "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
gtest_discover_tests(image_tests DISCOVERY_TIMEOUT 30 PROPERTIES ENVIRONMENT "${DEVO_SANITIZER_ENV}")
# devo_core has no RTTI, so UBSan's vptr check (which needs the core classes' typeinfo) cannot
# link against it; every other check of -fsanitize=undefined stays on.
set(DEVO_NO_VPTR_CHECK -fno-sanitize=vptr)
target_compile_options(image_tests PRIVATE ${DEVO_NO_VPTR_CHECK})

# The image fuzz target (load + verify + run), and its corpus as a test in every other build.
devo_fuzz_target(image devo_core COMPILE_OPTIONS ${DEVO_NO_VPTR_CHECK}
                 CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/image
                 ENVIRONMENT "${DEVO_SANITIZER_ENV}")

# The host simulator (issue 4).
add_executable(sim_tests sim/world_test.cpp sim/overseer_test.cpp sim/engines_test.cpp
                         sim/workers_test.cpp sim/shape_test.cpp)
find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED CONFIG)
target_link_libraries(sim_tests PRIVATE nlohmann_json::nlohmann_json Threads::Threads devo_harness devo_experiment devo_sim devo_front devo_core devo_neighbourhood GTest::gtest_main)
target_compile_options(sim_tests PRIVATE ${DEVO_WARNINGS})
target_compile_definitions(sim_tests PRIVATE DEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
devo_discover_on_every_engine(sim_tests)

# Experiment files (issue 4): golden broken files in golden/experiment, valid files parsed into
# the expected structure, the shipped genomes/*.experiment clean.
add_executable(experiment_tests sim/experiment_test.cpp)
target_link_libraries(experiment_tests PRIVATE devo_experiment_files GTest::gtest_main)
target_compile_options(experiment_tests PRIVATE ${DEVO_WARNINGS})
target_compile_definitions(experiment_tests PRIVATE DEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(experiment_tests DISCOVERY_TIMEOUT 30)

# devo isa: every opcode with its format's and operand kind's names (the table once indexed past
# its names).
devo_status_test(cli.isa_lists_every_format STATUS 0
                 MATCH "JUMP_IF_NE_SMALL +i16 i8 +1 +0  jump[+]constant "
                 REJECT " [?] " COMMAND ${devo} isa)

# devo sim and devo test on the command line.
set(chain9 ${PROJECT_SOURCE_DIR}/genomes/chain_9.experiment)
devo_status_test(cli.sim_runs_an_experiment STATUS 0
                 MATCH "chain-9 seed 3: (passed|FAILED) after [0-9]+ steps"
                 COMMAND ${devo} sim ${chain9} --seed 3 --out ${CMAKE_CURRENT_BINARY_DIR}/sim-out)
devo_status_test(cli.sim_missing_experiment STATUS 1
                 STDERR "^[^\n]*/none.experiment: error: no such file \\[unreadable-file\\]\n$"
                 COMMAND ${devo} sim ${CMAKE_CURRENT_BINARY_DIR}/none.experiment)
devo_status_test(cli.sim_bad_set STATUS 2
                 STDERR "^[^\n]*/chain_9.experiment: error: --set nope=1: genome 'chain' has no parameter 'nope'; it has [^\n]* \\[bad-set\\]\n$"
                 COMMAND ${devo} sim ${chain9} --set nope=1)
devo_status_test(cli.test_missing_path STATUS 1
                 MATCH "FAIL [^\n]*/none.experiment: does not load\n0 passed, 1 failed\n"
                 STDERR "^[^\n]*/none.experiment: error: no such file \\[unreadable-file\\]\n$"
                 COMMAND ${devo} test ${CMAKE_CURRENT_BINARY_DIR}/none.experiment)
devo_status_test(cli.build_bad_symbol STATUS 2
                 STDERR "^devo: --symbol: not a C identifier: 9abc${usage_hint}"
                 COMMAND ${devo} build --emit cpp --symbol 9abc ${PROJECT_SOURCE_DIR}/genomes/chain.genome)
devo_status_test(cli.sim_unknown_engine STATUS 2
                 STDERR "^devo: --engine: foo not in {vm,cpp}${usage_hint}"
                 COMMAND ${devo} sim --engine foo ${chain9})
devo_status_test(cli.test_zero_jobs STATUS 2
                 STDERR "^devo: --jobs: Value 0 not in range 1 to 256${usage_hint}"
                 COMMAND ${devo} test -j 0 ${chain9})
# Command-line mistakes exit 2 with a one-line reason (docs/cli.md, Exit status).
devo_exit_test(cli.sim_negative_seed 2 "--seed: Value -1 not in range 0 to 4294967295"
               $<TARGET_FILE:devo> sim ${chain9} --seed -1)
devo_exit_test(cli.sim_seed_past_32_bits 2 "--seed: Value 4294967296 not in range"
               $<TARGET_FILE:devo> sim ${chain9} --seed 4294967296)
devo_exit_test(cli.sim_set_without_value 2 "--set x_N: expected NAME=VALUE \\[bad-set\\]"
               $<TARGET_FILE:devo> sim ${chain9} --set x_N)
devo_exit_test(cli.sim_set_unknown_parameter 2
               "--set N=3: genome 'chain' has no parameter 'N'; did you mean 'x_N'\\?"
               $<TARGET_FILE:devo> sim ${chain9} --set N=3)
devo_exit_test(cli.sim_set_lists_parameters 2
               "has no parameter 'zzzz'; it has x_N, k_att, L_att, k_rep, L_rep, free_repulsion"
               $<TARGET_FILE:devo> sim ${chain9} --set zzzz=3)
devo_exit_test(cli.sim_set_hex_value 2 "--set x_N=0x10: '0x10' is not a decimal number, true or false"
               $<TARGET_FILE:devo> sim ${chain9} --set x_N=0x10)
devo_exit_test(cli.sim_set_nan_value 2 "'nan' is not a decimal number"
               $<TARGET_FILE:devo> sim ${chain9} --set k_att=nan)
devo_exit_test(cli.sim_set_two_signs 2 "'\\+-3' is not a decimal number"
               $<TARGET_FILE:devo> sim ${chain9} --set x_N=+-3)
devo_exit_test(cli.sim_set_trailing_junk 2 "'3abc' is not a decimal number"
               $<TARGET_FILE:devo> sim ${chain9} --set x_N=3abc)
devo_exit_test(cli.sim_set_out_of_range 2 "-4 is outside the range 1..64 of 'x_N'"
               $<TARGET_FILE:devo> sim ${chain9} --set x_N=-4)
devo_exit_test(cli.sim_set_real_for_int 2 "parameter 'x_N' is an integer, not 3.5"
               $<TARGET_FILE:devo> sim ${chain9} --set x_N=3.5)
devo_exit_test(cli.test_directory_without_experiments 2 "devo: [^\n]*/docs holds no .experiment files"
               $<TARGET_FILE:devo> test ${PROJECT_SOURCE_DIR}/docs)
# An unwritable --out fails before the run; --trace-every 0 writes no trace.
devo_exit_test(cli.sim_unwritable_out 1 "devo: cannot write to [^\n]*/CTestTestfile.cmake/out: "
               $<TARGET_FILE:devo> sim ${chain9} --out ${CMAKE_CURRENT_BINARY_DIR}/CTestTestfile.cmake/out)
devo_exit_test(cli.sim_without_trace 0 "wrote [^\n]*/chain-9-seed1.json and .svg\n"
               $<TARGET_FILE:devo> sim ${chain9} --trace-every 0 --out ${CMAKE_CURRENT_BINARY_DIR}/sim-no-trace)
devo_exit_test(cli.sim_crowded_placement 1
               "devo: too-crowded: seed 1: robot 13 of the free group at line 12 overlaps a robot already placed in each of 1000 draws"
               $<TARGET_FILE:devo> sim ${CMAKE_CURRENT_SOURCE_DIR}/data/too_crowded.experiment --out ${CMAKE_CURRENT_BINARY_DIR}/sim-crowded)
devo_exit_test(cli.test_crowded_placement 1
               "FAIL too-crowded: 0 of 3 seeds passed \\(need 3\\)[^\n]*failed seeds 1, 2, 3\n0 passed, 1 failed\ndevo: too-crowded: seed 1: [^\n]*too crowded"
               $<TARGET_FILE:devo> test ${CMAKE_CURRENT_SOURCE_DIR}/data/too_crowded.experiment)
# cmake --install: the installed devo compiles genomes against the headers installed with it.
add_test(NAME cli.installed_devo_runs_on_its_own
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                 -DROOT=${CMAKE_CURRENT_BINARY_DIR}/install-test -P ${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
add_test(NAME cli.sim_failure_keeps_earlier_outputs
         COMMAND ${CMAKE_COMMAND} -DDEVO=$<TARGET_FILE:devo>
                 -DEXPERIMENT=${CMAKE_CURRENT_SOURCE_DIR}/data/too_crowded.experiment
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sim-kept -DNAME=too-crowded-seed1
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/keeps_outputs.cmake)
devo_exit_test(cli.sim_colour_by_unknown_state 2
               "devo: --colour-by regin: genome 'body_limbs' has no state 'regin'; did you mean 'region'\\?"
               $<TARGET_FILE:devo> sim ${PROJECT_SOURCE_DIR}/genomes/body_limbs.experiment --colour-by regin)
# devo test --seeds N runs seeds 1..N in place of the file's, the block's share applied to N.
devo_exit_test(cli.test_seeds_override 1
               "FAIL too-short: 0 of 3 seeds passed \\(need 2\\); settle step median -; failed seeds 1, 2, 3\n0 passed, 1 failed"
               $<TARGET_FILE:devo> test --seeds 3 ${CMAKE_CURRENT_SOURCE_DIR}/data/too_short.experiment)
devo_exit_test(cli.test_seeds_zero 2 "devo: --seeds: Value 0 not in range 1 to 100000"
               $<TARGET_FILE:devo> test --seeds 0 ${CMAKE_CURRENT_SOURCE_DIR}/data/too_short.experiment)
devo_exit_test(cli.sim_on_a_genome 1
               "chain.genome: error: this is a genome; devo sim and devo test take an experiment \\(.experiment\\) that names its genome"
               $<TARGET_FILE:devo> sim ${PROJECT_SOURCE_DIR}/genomes/chain.genome)
devo_exit_test(cli.sim_on_a_directory 1 "genomes: error: is a directory, not an experiment file \\[unreadable-file\\]"
               $<TARGET_FILE:devo> sim ${PROJECT_SOURCE_DIR}/genomes)
devo_exit_test(cli.sim_steps_override 0 "chain-9 seed 1: FAILED after 5 steps"
               $<TARGET_FILE:devo> sim ${chain9} --steps 5 --out ${CMAKE_CURRENT_BINARY_DIR}/sim-steps)
devo_exit_test(cli.sim_steps_zero 2 "devo: --steps: Value 0 not in range 1 to 1000000000"
               $<TARGET_FILE:devo> sim ${chain9} --steps 0)
# A failing experiment names its failing seeds (the first ten), and devo test exits 1.
devo_exit_test(cli.test_names_failing_seeds 1
               "FAIL too-short: 0 of 12 seeds passed \\(need 6\\); settle step median [^\n]*; failed seeds 1, 2, 3, 4, 5, 6, 7, 8, 9, 10 and 2 more\n0 passed, 1 failed"
               ${devo} test ${CMAKE_CURRENT_SOURCE_DIR}/data/too_short.experiment)

# The generated C++: warning-free under the strictest flags, for every shipped genome; and a
# compiler that fails is a one-line reason naming its log.
foreach(genome chain branched t_shape body_limbs)
  add_test(NAME cpp_engine.${genome}_compiles_warning_free
           COMMAND sh -c "'$<TARGET_FILE:devo>' build --emit cpp '${PROJECT_SOURCE_DIR}/genomes/${genome}.genome' -o '${CMAKE_CURRENT_BINARY_DIR}/${genome}.generated.cpp' && '${CMAKE_CXX_COMPILER}' -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Wshadow -Werror -fno-exceptions -fno-rtti -I'${PROJECT_SOURCE_DIR}' '${CMAKE_CURRENT_BINARY_DIR}/${genome}.generated.cpp'")
endforeach()
devo_status_test(cpp_engine.failing_compiler_is_reported STATUS 1
                 STDERR "^devo: [^\n]*/chain_9.experiment: engine cpp: cannot compile the generated C\\+\\+ with false \\(log: [^\n]*/failing-cache/genome-[0-9a-f]+\\.log\\)\n$"
                 COMMAND ${devo} sim --engine cpp ${chain9} --out ${CMAKE_CURRENT_BINARY_DIR}/sim-out)
set_tests_properties(cpp_engine.failing_compiler_is_reported PROPERTIES
                     ENVIRONMENT "DEVO_CXX=false;DEVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/failing-cache")

# Every shipped experiment reaches its bar, on every engine (the longest tests: started first).
add_test(NAME phenotype.genomes COMMAND devo test ${PROJECT_SOURCE_DIR}/genomes)
add_test(NAME phenotype.genomes.cpp COMMAND devo test --engine cpp ${PROJECT_SOURCE_DIR}/genomes)
set_tests_properties(phenotype.genomes phenotype.genomes.cpp PROPERTIES
                     ENVIRONMENT "${DEVO_ENGINE_CACHE}" COST 10000)

# No include points up a layer (docs/architecture.md).
add_test(NAME layers COMMAND ${PROJECT_SOURCE_DIR}/tests/check-layers.sh ${PROJECT_SOURCE_DIR})
