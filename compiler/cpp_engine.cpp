// Compiling and loading generated C++ on the host (POSIX: fork/exec, dlopen).
#include "compiler/cpp_engine.h"

#include "compiler/emit_cpp.h"
#include "runtime/core/hash.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#ifndef DEVO_HOST_CXX
#define DEVO_HOST_CXX "c++"
#endif
#ifndef DEVO_INCLUDE_DIR
#define DEVO_INCLUDE_DIR "."
#endif
#ifndef DEVO_HOST_NATIVE
#define DEVO_HOST_NATIVE 0
#endif
#ifndef DEVO_INSTALLED_INCLUDE_DIR
#define DEVO_INSTALLED_INCLUDE_DIR "../share/devo/include"
#endif

namespace devo {

namespace fs = std::filesystem;

namespace {

std::string from_env(const char* name, const std::string& fallback) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' ? std::string(value) : fallback;
}

// The processor, as far as -march=native sees it (its model and instruction-set flags), so that a
// cache shared between machines never hands one an object built for another's instructions.
std::string host_processor() {
    std::ifstream in("/proc/cpuinfo");
    std::string line, found;
    while (std::getline(in, line)) {
        if (line.rfind("model name", 0) == 0 || line.rfind("flags", 0) == 0) {
            found += line + '\n';
        }
        if (line.rfind("flags", 0) == 0) {
            break; // the first processor's
        }
    }
    return found;
}

std::string default_cache_dir() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
        return (fs::path(xdg) / "devo").string();
    }
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
        return (fs::path(home) / ".cache" / "devo").string();
    }
    return (fs::temp_directory_path() / "devo-cache").string();
}

std::uint64_t hash64(const std::string& text) {
    core::Fnv1a64 hash;
    hash.add_bytes(reinterpret_cast<const std::uint8_t*>(text.data()),
                   static_cast<std::uint32_t>(text.size()));
    return hash.value();
}

// Runs `argv` with stdout and stderr written to `log`; true when it exits with status 0.
// Everything the child needs is prepared before fork: after it, the child of a threaded
// process may only make async-signal-safe calls.
bool run(const std::vector<std::string>& argv, const std::string& log) {
    std::vector<char*> args;
    for (const std::string& a : argv) {
        args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    static const char cannot_run[] = "devo: cannot run the C++ compiler\n";
    pid_t pid = fork();
    if (pid < 0) {
        return false;
    }
    if (pid == 0) {
        int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        execvp(args[0], args.data());
        ssize_t ignored = write(2, cannot_run, sizeof cannot_run - 1);
        (void)ignored;
        _exit(127);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            return false;
        }
    }
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// The compiler's first error line in its log, else the log's first line.
std::string reason_in(const std::string& path) {
    std::ifstream in(path);
    std::string line, first;
    while (std::getline(in, line)) {
        if (line.find("error") != std::string::npos) {
            return line;
        }
        if (first.empty()) {
            first = line;
        }
    }
    return first;
}

} // namespace

std::string CppEngine::built_include_dir() {
    return DEVO_INCLUDE_DIR;
}

std::string CppEngine::installed_include_dir() {
    // The running executable's own path (Linux), not argv[0], which a shell's PATH search or
    // a symbolic link may not resolve.
    std::error_code error;
    const fs::path executable = fs::read_symlink("/proc/self/exe", error);
    if (error || executable.empty()) {
        return {};
    }
    return fs::weakly_canonical(executable.parent_path() / DEVO_INSTALLED_INCLUDE_DIR, error)
        .string();
}

std::string CppEngine::default_include_dir() {
    const std::string installed = installed_include_dir();
    std::error_code error;
    if (!installed.empty() &&
        fs::is_regular_file(fs::path(installed) / "runtime" / "core" / "agent.h", error)) {
        return installed;
    }
    return built_include_dir();
}

std::string CppEngine::include_dir(const CppEngineOptions& options) {
    return !options.include_dir.empty() ? options.include_dir
                                        : from_env("DEVO_INCLUDE_DIR", default_include_dir());
}

std::unique_ptr<CppEngine> CppEngine::load(const core::Program& program,
                                           const CppEngineOptions& options, std::string& error) {
    const std::string symbol = "devo_genome";
    std::string compiler =
        !options.compiler.empty() ? options.compiler : from_env("DEVO_CXX", DEVO_HOST_CXX);
    std::string include = include_dir(options);
    std::string cache = !options.cache_dir.empty()
                            ? options.cache_dir
                            : from_env("DEVO_CACHE_DIR", default_cache_dir());
    std::vector<std::string> flags = {"-std=c++20",      "-O2",       "-fPIC", "-shared",
                                      "-fno-exceptions", "-fno-rtti", "-w",    "-I" + include};
    if (DEVO_HOST_NATIVE) { // as the executables are built (CMakeLists.txt, DEVO_NATIVE)
        flags.emplace_back("-march=native");
    }
    std::string source = emit_cpp(program, symbol);
    // The key covers what the object is built from: the source, the compiler and its flags,
    // and the core headers the source includes (their inline code is compiled into it).
    std::string key_text = source + '\n' + compiler;
    for (const std::string& f : flags) {
        key_text += ' ' + f;
    }
    if (DEVO_HOST_NATIVE) {
        key_text += '\n' + host_processor();
    }
    std::error_code list_error;
    std::vector<fs::path> headers;
    for (const auto& entry :
         fs::directory_iterator(fs::path(include) / "runtime" / "core", list_error)) {
        if (entry.path().extension() == ".h") {
            headers.push_back(entry.path());
        }
    }
    if (list_error || headers.empty()) {
        error =
            fmt::format("no agent core headers in {}/runtime/core (set DEVO_INCLUDE_DIR)", include);
        return nullptr;
    }
    std::sort(headers.begin(), headers.end());
    for (const fs::path& header : headers) {
        std::ifstream in(header, std::ios::binary);
        key_text += '\n' + header.filename().string() + '\n';
        key_text.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    std::string key = fmt::format("{:016x}", hash64(key_text));
    std::error_code ec;
    fs::create_directories(cache, ec);
    if (ec) {
        error = fmt::format("cannot create the engine cache {}: {}", cache, ec.message());
        return nullptr;
    }
    fs::path base = fs::path(cache) / ("genome-" + key);
    std::string object = base.string() + ".so";
    if (!fs::exists(object)) {
        // Several processes may compile the same genome at once: each writes its own files
        // and renames the object into place.
        std::string unique = fmt::format("{}.{}", base.string(), getpid());
        std::string cpp = unique + ".cpp";
        std::string log = base.string() + ".log";
        {
            std::ofstream out(cpp, std::ios::binary);
            out << source;
            if (!out) {
                error = fmt::format("cannot write {}", cpp);
                return nullptr;
            }
        }
        std::vector<std::string> argv = {compiler};
        argv.insert(argv.end(), flags.begin(), flags.end());
        argv.insert(argv.end(), {"-o", unique + ".so", cpp});
        std::string unique_log = unique + ".log";
        bool compiled = run(argv, unique_log);
        fs::remove(cpp, ec);
        if (!compiled) {
            fs::rename(unique_log, log, ec);
            fs::remove(unique + ".so", ec);
            std::string why = reason_in(log);
            error = fmt::format("cannot compile the generated C++ with {} (log: {}){}{}", compiler,
                                log, why.empty() ? "" : ": ", why);
            return nullptr;
        }
        fs::remove(unique_log, ec);
        fs::rename(unique + ".so", object, ec);
        if (ec) {
            error = fmt::format("cannot place {}: {}", object, ec.message());
            return nullptr;
        }
    }
    void* handle = dlopen(object.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* why = dlerror();
        error = fmt::format("cannot load {}: {}", object, why != nullptr ? why : "unknown");
        return nullptr;
    }
    auto* checksum = static_cast<const std::uint32_t*>(dlsym(handle, "devo_genome_image_checksum"));
    auto* bytes = static_cast<const std::uint32_t*>(dlsym(handle, "devo_genome_image_bytes"));
    auto* agent_layout =
        static_cast<const std::uint32_t*>(dlsym(handle, "devo_genome_agent_layout"));
    using Entry = const core::GenomeCode* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "devo_genome_code"));
    if (checksum == nullptr || bytes == nullptr || agent_layout == nullptr || entry == nullptr) {
        dlclose(handle);
        error = fmt::format("{} is not a devo engine (symbols missing)", object);
        return nullptr;
    }
    if (*checksum != image_checksum(program) || *bytes != program.image_bytes) {
        dlclose(handle);
        error = fmt::format("{} was built for another image", object);
        return nullptr;
    }
    if (*agent_layout != core::Agent::layout_signature()) {
        dlclose(handle);
        error = fmt::format("{} was compiled against agent-core headers ({}/runtime/core) that "
                            "lay out the agent otherwise than this devo was built with; unset "
                            "DEVO_INCLUDE_DIR to use the headers it was built with ({})",
                            object, include, default_include_dir());
        return nullptr;
    }
    std::unique_ptr<CppEngine> engine(new CppEngine());
    engine->handle_ = handle;
    engine->code_ = entry();
    engine->object_ = object;
    return engine;
}

CppEngine::~CppEngine() {
    if (handle_ != nullptr) {
        dlclose(handle_);
    }
}

} // namespace devo
