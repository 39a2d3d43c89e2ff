// The bytecode back end: IR -> image bytes, and image -> listing.
#pragma once

#include "compiler/ir.h"
#include "runtime/core/program.h"

#include <cstdint>
#include <string>
#include <vector>

namespace devo {

// Encodes `module` as an image (format: runtime/core/program.h).
std::vector<std::uint8_t> encode_image(const ir::Module& module);

// Lists a loaded, verified image: one line per instruction with its genome line.
std::string disassemble(const core::Program& program);

} // namespace devo
