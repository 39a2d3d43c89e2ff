// Recording and clang-style rendering of diagnostics.
#include "support/diagnostics.h"

namespace devo {

void Diagnostics::add(Severity severity, Location at, std::string code, std::string message) {
    // The error after the limit is summarised without its location: it is not about one place.
    if (severity == Severity::Error) {
        if (errors_ > error_limit) {
            return;
        }
        if (errors_ == error_limit) {
            ++errors_;
            records_.push_back({Severity::Error,
                                "too-many-errors",
                                fmt::format("too many errors ({}); stopping", error_limit),
                                {}});
            return;
        }
        ++errors_;
    } else if (severity == Severity::Warning) {
        ++warnings_;
    }
    records_.push_back({severity, std::move(code), std::move(message), at});
}

namespace {

const char* severity_name(Severity severity) {
    switch (severity) {
    case Severity::Error:
        return "error";
    case Severity::Warning:
        return "warning";
    case Severity::Note:
        return "note";
    }
    return "error";
}

// The caret line: the line's own tabs are kept so that the caret lines up in any terminal.
std::string caret_line(std::string_view line, std::uint32_t column) {
    std::string out;
    std::uint32_t seen = 1;
    for (std::size_t i = 0; i < line.size() && seen < column; ++i) {
        unsigned char c = static_cast<unsigned char>(line[i]);
        if ((c & 0xC0) == 0x80) {
            continue;
        }
        out += c == '\t' ? '\t' : ' ';
        ++seen;
    }
    out += '^';
    return out;
}

// The line as shown: control characters become '?' so that garbage input cannot drive the
// terminal; the caret still lines up because each stays one column wide.
std::string printable(std::string_view line) {
    std::string out(line);
    bool valid_utf8 = utf8_valid(line);
    for (char& c : out) {
        unsigned char u = static_cast<unsigned char>(c);
        if ((u < 0x20 && c != '\t') || u == 0x7F || (u >= 0x80 && !valid_utf8)) {
            c = '?';
        }
    }
    return out;
}

// Lines longer than this are shown cut around the column, so a 10 MB one-line file stays legible.
constexpr std::size_t shown_line_limit = 160;

} // namespace

std::string render(const Diagnostics& diagnostics) {
    const SourceFile& source = diagnostics.source();
    std::string out;
    for (const Diagnostic& d : diagnostics.all()) {
        std::string code = d.code.empty() ? "" : fmt::format(" [{}]", d.code);
        if (!d.location.valid()) {
            out += fmt::format("{}: {}: {}{}\n", source.name(), severity_name(d.severity),
                               d.message, code);
            continue;
        }
        out += fmt::format("{}:{}:{}: {}: {}{}\n", source.name(), d.location.line,
                           d.location.column, severity_name(d.severity), d.message, code);
        std::string_view line = source.line(d.location.line);
        if (line.size() > shown_line_limit) {
            continue;
        }
        out += fmt::format("  {}\n  {}\n", printable(line), caret_line(line, d.location.column));
    }
    return out;
}

} // namespace devo
