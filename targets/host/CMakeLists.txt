# The devo command line.
add_executable(devo main.cpp)
find_package(Threads REQUIRED)
target_link_libraries(devo PRIVATE devo_front devo_psiswarm_profile devo_experiment CLI11::CLI11 fmt::fmt Threads::Threads)
target_compile_options(devo PRIVATE ${DEVO_WARNINGS})
target_compile_definitions(devo PRIVATE DEVO_VERSION="${PROJECT_VERSION}")
set_target_properties(devo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS devo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
