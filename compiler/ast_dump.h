// The (checked) AST as indented text, for `devo build --emit=ast`.
#pragma once

#include "compiler/ast.h"

#include <string>

namespace devo {

std::string dump_ast(const ast::Genome& genome);

} // namespace devo
