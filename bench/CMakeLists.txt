# Benchmarks (Google Benchmark): `cmake --build build --target bench && ./build/bench/core_bench`.
find_package(benchmark REQUIRED)
add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE devo_harness benchmark::benchmark)
target_compile_options(core_bench PRIVATE ${DEVO_WARNINGS})
target_compile_definitions(core_bench PRIVATE DEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_target(bench DEPENDS core_bench)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE devo_harness devo_sim benchmark::benchmark)
target_compile_options(sim_bench PRIVATE ${DEVO_WARNINGS})
target_compile_definitions(sim_bench PRIVATE DEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench sim_bench)
