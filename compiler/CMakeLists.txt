# The compiler: ANTLR4 parser generated at build time, AST, checks, IR and its passes, back ends,
# and the pipeline that composes them.
set(GENOME_GRAMMAR ${PROJECT_SOURCE_DIR}/grammar/Genome.g4)
set(GENOME_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GENOME_GEN_SOURCES
  ${GENOME_GEN_DIR}/GenomeLexer.cpp
  ${GENOME_GEN_DIR}/GenomeParser.cpp
  ${GENOME_GEN_DIR}/GenomeVisitor.cpp
  ${GENOME_GEN_DIR}/GenomeBaseVisitor.cpp)

add_custom_command(
  OUTPUT ${GENOME_GEN_SOURCES}
  COMMAND ${ANTLR4_TOOL} -Dlanguage=Cpp -no-listener -visitor -package devo::grammar
          -Xexact-output-dir -o ${GENOME_GEN_DIR} ${GENOME_GRAMMAR}
  DEPENDS ${GENOME_GRAMMAR}
  COMMENT "Generating the genome parser with ANTLR4"
  VERBATIM)

# Generated code is not ours to keep warning-free.
add_library(devo_grammar STATIC ${GENOME_GEN_SOURCES})
target_include_directories(devo_grammar SYSTEM PUBLIC ${GENOME_GEN_DIR} ${ANTLR4_INCLUDE_DIR})
target_link_libraries(devo_grammar PUBLIC antlr4_shared)
target_compile_options(devo_grammar PRIVATE -w)
# ANTLR 4.7.2 emits u8"" literals, which C++20 makes char8_t: build this part as C++17.
set_target_properties(devo_grammar PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)

add_library(devo_front STATIC
  parse.cpp
  check.cpp
  ir.cpp
  lower.cpp
  bytecode.cpp
  emit_cpp.cpp
  bounds.cpp
  ast_dump.cpp
  pipeline.cpp)
target_include_directories(devo_front PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(devo_front PUBLIC devo_support devo_core PRIVATE devo_grammar)
target_compile_options(devo_front PRIVATE ${DEVO_WARNINGS})

# The generated-C++ engine on the host: compiles a genome's C++ and loads it (dlopen). The
# executables that use it export their symbols (CMAKE_ENABLE_EXPORTS) for the loaded code.
add_library(devo_cpp_engine STATIC cpp_engine.cpp)
target_link_libraries(devo_cpp_engine PUBLIC devo_front PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(devo_cpp_engine PRIVATE ${DEVO_WARNINGS})
# The agent-core headers it compiles genomes against: a copy taken as devo is built, so that
# a checkout edited after the build does not change what the built devo compiles (its inline
# code and the agent's layout must be the ones devo itself was compiled with).
set(DEVO_ENGINE_INCLUDE_DIR ${PROJECT_BINARY_DIR}/engine-include)
file(GLOB DEVO_CORE_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/core/*.h)
set(DEVO_ENGINE_HEADERS)
foreach(header ${DEVO_CORE_HEADERS})
  get_filename_component(name ${header} NAME)
  set(copy ${DEVO_ENGINE_INCLUDE_DIR}/runtime/core/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${header} ${copy}
                     DEPENDS ${header} COMMENT "Copying ${name} for the generated-C++ engine")
  list(APPEND DEVO_ENGINE_HEADERS ${copy})
endforeach()
add_custom_target(devo_engine_headers DEPENDS ${DEVO_ENGINE_HEADERS})
install(FILES ${DEVO_ENGINE_HEADERS} DESTINATION ${DEVO_INSTALL_INCLUDE_DIR}/runtime/core)
# The installed headers as the installed devo finds them: relative to its own directory, so
# that the prefix given to `cmake --install` is the one that counts.
file(RELATIVE_PATH DEVO_INSTALLED_INCLUDE_DIR /prefix/${CMAKE_INSTALL_BINDIR}
     /prefix/${DEVO_INSTALL_INCLUDE_DIR})
add_dependencies(devo_cpp_engine devo_engine_headers)
target_compile_definitions(devo_cpp_engine PRIVATE DEVO_HOST_CXX="${CMAKE_CXX_COMPILER}"
                                                   DEVO_INCLUDE_DIR="${DEVO_ENGINE_INCLUDE_DIR}"
                                                   DEVO_INSTALLED_INCLUDE_DIR="${DEVO_INSTALLED_INCLUDE_DIR}"
                                                   DEVO_HOST_NATIVE=$<BOOL:${DEVO_NATIVE}>)
