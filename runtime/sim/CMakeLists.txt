# The host simulator: a world of agent cores. CGAL is confined to neighbourhood.cpp.
find_package(CGAL REQUIRED)
add_library(devo_neighbourhood STATIC neighbourhood.cpp grid.cpp)
target_include_directories(devo_neighbourhood PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(devo_neighbourhood PRIVATE CGAL::CGAL)
target_compile_options(devo_neighbourhood PRIVATE ${DEVO_WARNINGS})

add_library(devo_robot_models STATIC robot_model.cpp)
target_include_directories(devo_robot_models PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(devo_robot_models PRIVATE ${DEVO_WARNINGS})

find_package(Threads REQUIRED)
add_library(devo_sim STATIC world.cpp workers.cpp)
target_link_libraries(devo_sim PUBLIC devo_core devo_robot_models Threads::Threads PRIVATE devo_neighbourhood)
target_compile_options(devo_sim PRIVATE ${DEVO_WARNINGS})

# Experiment files (YAML) loaded into plain data; yaml-cpp is confined to experiment.cpp.
find_package(yaml-cpp REQUIRED CONFIG)
add_library(devo_sim_experiment STATIC experiment.cpp)
target_include_directories(devo_sim_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(devo_sim_experiment PUBLIC devo_front devo_robot_models PRIVATE yaml-cpp)
target_compile_options(devo_sim_experiment PRIVATE ${DEVO_WARNINGS})

# Running experiments: genome binding, placement, overseer timers, expectations, outputs.
find_package(nlohmann_json REQUIRED CONFIG)
add_library(devo_sim_run STATIC run.cpp)
target_link_libraries(devo_sim_run PUBLIC devo_sim devo_sim_experiment devo_front devo_cpp_engine PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(devo_sim_run PRIVATE ${DEVO_WARNINGS})
