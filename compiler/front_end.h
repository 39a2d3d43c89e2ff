// The front end in one call: read a genome file, parse it, check it, collect diagnostics.
#pragma once

#include "compiler/ast.h"
#include "compiler/check.h"
#include "compiler/diagnostics.h"

#include <memory>
#include <optional>
#include <string>

namespace devo {

// Files larger than this are refused before parsing (a genome is a few kilobytes).
inline constexpr std::size_t max_source_bytes = 64u << 20;

struct FrontEndResult {
    std::unique_ptr<SourceFile> source; // owned here: diagnostics point into it
    std::unique_ptr<Diagnostics> diagnostics;
    std::optional<ast::Genome> genome; // present when parsing succeeded
    CheckedGenome checked;             // meaningful when !diagnostics->has_errors()

    bool ok() const { return genome && !diagnostics->has_errors(); }
};

// Reads `path`; a missing, unreadable or oversized file becomes a diagnostic, never a throw.
// `kind` names what the file should hold, for the reasons ("a genome", "an experiment").
std::unique_ptr<SourceFile> read_source(const std::string& path, std::string& error,
                                        const char* kind = "a genome");

// Parses and checks text already in memory (named `name` in diagnostics).
FrontEndResult check_text(std::string name, std::string text);

// Parses and checks the genome file at `path`.
FrontEndResult check_file(const std::string& path);

} // namespace devo
