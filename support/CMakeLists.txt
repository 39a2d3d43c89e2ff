# The host support layer, under the compiler and the experiments: source files, diagnostics,
# name suggestions.
add_library(devo_support STATIC source.cpp diagnostics.cpp suggest.cpp)
target_include_directories(devo_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(devo_support PUBLIC fmt::fmt)
target_compile_options(devo_support PRIVATE ${DEVO_WARNINGS})
