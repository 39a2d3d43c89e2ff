# Helpers shared by the tests and the benchmarks: a genome compiled onto the engine under test,
# agent cores run on a fixed neighbour graph.
add_library(devo_harness INTERFACE)
target_include_directories(devo_harness INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(devo_harness INTERFACE devo_front devo_core devo_cpp_engine)
