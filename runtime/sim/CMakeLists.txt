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
