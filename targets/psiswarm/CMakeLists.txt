# The PsiSwarm robot as the host sees it: its target profile for the compiler's static bounds.
add_library(devo_psiswarm_profile STATIC profile.cpp)
target_include_directories(devo_psiswarm_profile PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(devo_psiswarm_profile PUBLIC devo_front)
target_compile_options(devo_psiswarm_profile PRIVATE ${DEVO_WARNINGS})
