// Lowering of a checked genome to the genome IR.
#pragma once

#include "compiler/ast.h"
#include "compiler/check.h"
#include "compiler/ir.h"

#include <string>

namespace devo {

// `genome` must have passed the checker without errors. `source_text` feeds the image's hash.
ir::Module lower_genome(const ast::Genome& genome, const CheckedGenome& checked,
                        const std::string& source_text);

} // namespace devo
