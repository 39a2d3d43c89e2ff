# The experiment layer, above the compiler and the world: experiment files, binding, runs,
# phenotype checks, outputs.
# Experiment files (YAML) loaded into plain data; yaml-cpp is confined to yaml_reader.* and
# experiment.cpp.
find_package(yaml-cpp REQUIRED CONFIG)
add_library(devo_experiment_files STATIC yaml_reader.cpp experiment.cpp shape_tree.cpp)
target_include_directories(devo_experiment_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(devo_experiment_files PUBLIC devo_support devo_robot_models PRIVATE yaml-cpp)
target_compile_options(devo_experiment_files PRIVATE ${DEVO_WARNINGS})

# Running experiments: binding to the genome, placement, the run with the overseer, phenotype
# checks, outputs.
find_package(nlohmann_json REQUIRED CONFIG)
add_library(devo_experiment STATIC binding.cpp placement.cpp phenotype.cpp run.cpp outputs.cpp
                                   shape.cpp test_runner.cpp)
target_link_libraries(devo_experiment PUBLIC devo_sim devo_experiment_files devo_front devo_cpp_engine PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(devo_experiment PRIVATE ${DEVO_WARNINGS})
# Eigen (header-only) for the shape checks' covariances and principal axes, in shape.cpp alone.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(devo_experiment PRIVATE Eigen3::Eigen)
# 2x2 matrices gain nothing from vectors, and scalar code gives the same measures on every
# processor (a run's summary does not depend on -march=native).
set_source_files_properties(shape.cpp PROPERTIES COMPILE_DEFINITIONS EIGEN_DONT_VECTORIZE)
