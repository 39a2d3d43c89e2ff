// Diagnostics as data: collected records, printed clang-style with the source line and a caret.
#pragma once

#include "support/source.h"

#include <fmt/format.h>

#include <cstddef>
#include <string>
#include <vector>

namespace devo {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
    Severity severity;
    std::string code; // a stable kebab-case name, e.g. "unknown-name"
    std::string message;
    Location location; // invalid for whole-file problems
};

// Collects the diagnostics of one source file. Stops accepting errors after a limit so that
// garbage input cannot flood the output; the last error then says so.
class Diagnostics {
  public:
    static constexpr std::size_t error_limit = 50;

    explicit Diagnostics(const SourceFile& source) : source_(&source) {}

    template <typename... Args>
    void error(Location at, const char* code, fmt::format_string<Args...> format, Args&&... args) {
        add(Severity::Error, at, code, fmt::format(format, std::forward<Args>(args)...));
    }
    template <typename... Args>
    void warning(Location at, const char* code, fmt::format_string<Args...> format,
                 Args&&... args) {
        add(Severity::Warning, at, code, fmt::format(format, std::forward<Args>(args)...));
    }
    template <typename... Args>
    void note(Location at, fmt::format_string<Args...> format, Args&&... args) {
        add(Severity::Note, at, "", fmt::format(format, std::forward<Args>(args)...));
    }

    void add(Severity severity, Location at, std::string code, std::string message);

    const std::vector<Diagnostic>& all() const { return records_; }
    const SourceFile& source() const { return *source_; }
    std::size_t error_count() const { return errors_; }
    std::size_t warning_count() const { return warnings_; }
    bool has_errors() const { return errors_ != 0; }
    bool at_limit() const { return errors_ >= error_limit; }

  private:
    const SourceFile* source_;
    std::vector<Diagnostic> records_;
    std::size_t errors_ = 0;
    std::size_t warnings_ = 0;
};

// Renders every diagnostic as `file:line:col: severity: message [code]`, the line and a caret.
std::string render(const Diagnostics& diagnostics);

} // namespace devo
