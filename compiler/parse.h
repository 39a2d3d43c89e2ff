// Parsing a genome: input screening, the ANTLR4 parser, and the parse tree -> AST conversion.
#pragma once

#include "compiler/ast.h"
#include "support/diagnostics.h"

#include <optional>

namespace devo {

// Limits that keep any input, however hostile, from exhausting the stack.
inline constexpr int max_nesting_depth = 64;       // brackets, braces, prefix operators
inline constexpr int max_expression_depth = 256;   // operator chains in the parse tree
inline constexpr int max_statement_tokens = 10000; // keeps the parse tree's memory bounded

// Parses `source`; reports every problem to `diagnostics`. Returns the AST only when the
// text is syntactically valid.
std::optional<ast::Genome> parse_genome(const SourceFile& source, Diagnostics& diagnostics);

} // namespace devo
