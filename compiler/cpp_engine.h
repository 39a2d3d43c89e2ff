// The generated-C++ engine on the host: emits a genome's C++ (emit_cpp), compiles it with the
// host's C++ compiler into a shared object, and loads it. Compiled objects are cached by a hash
// of the source, the compiler and its flags, so a genome compiles once.
//
// The loaded code calls the agent core of the running executable, which must export its symbols
// (CMake ENABLE_EXPORTS); the engine is refused if the object was built for another image or
// another agent layout.
#pragma once

#include "runtime/core/agent.h"

#include <memory>
#include <string>

namespace devo {

struct CppEngineOptions {
    std::string compiler;    // empty: $DEVO_CXX, else the compiler that built devo
    std::string cache_dir;   // empty: $DEVO_CACHE_DIR, else $XDG_CACHE_HOME/devo, ~/.cache/devo
    std::string include_dir; // empty: $DEVO_INCLUDE_DIR, else default_include_dir()
};

class CppEngine {
  public:
    // The tree whose runtime/core headers genomes are compiled against when neither the
    // options nor $DEVO_INCLUDE_DIR name one: the installed copy next to the executable
    // (installed_include_dir) if it holds them, else the copy the build took.
    static std::string default_include_dir();
    // The copy the build took (BUILD/engine-include).
    static std::string built_include_dir();
    // Where `cmake --install` puts the headers, seen from the running executable:
    // PREFIX/share/devo/include for PREFIX/bin/devo (empty if the executable is not found).
    static std::string installed_include_dir();
    // The tree `load` compiles against: the options', else $DEVO_INCLUDE_DIR, else
    // default_include_dir().
    static std::string include_dir(const CppEngineOptions& options);
    // Null on failure, with a one-line reason (the compiler's output is kept in the cache).
    static std::unique_ptr<CppEngine> load(const core::Program& program,
                                           const CppEngineOptions& options, std::string& error);
    ~CppEngine();
    CppEngine(const CppEngine&) = delete;
    CppEngine& operator=(const CppEngine&) = delete;

    const core::GenomeCode& code() const { return *code_; }
    const std::string& object_path() const { return object_; }

  private:
    CppEngine() = default;
    void* handle_ = nullptr;
    const core::GenomeCode* code_ = nullptr;
    std::string object_;
};

} // namespace devo
