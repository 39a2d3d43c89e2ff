// The C++ back end: a verified image -> one C++ translation unit that implements
// core::GenomeCode for exactly that image. The generated code keeps the VM's semantics
// instruction by instruction (it includes the same semantics.h) with the stack turned into
// locals, jumps into gotos, queries into loops that call their sub-functions directly and
// broadcast-record reads with their bit layout folded to constants.
#pragma once

#include "runtime/core/program.h"

#include <array>
#include <cstdint>
#include <string>

namespace devo {

// The symbols the generated unit exports (extern "C", prefixed by `symbol`):
//   const devo::core::GenomeCode* <symbol>_code();  the engine
//   extern const uint32_t <symbol>_image_checksum;   the image it was generated from
//   extern const uint32_t <symbol>_image_bytes;
//   extern const uint32_t <symbol>_agent_layout;     core::Agent::layout_signature() it was built
//   with
// A loader must refuse the engine for any image whose checksum or size differ.
// `emitted`, if given, counts the instructions translated, by opcode byte (a test shows that
// every opcode of isa.h is translated over its genomes).
using OpcodeCounts = std::array<std::uint32_t, isa::opcode_count>;
std::string emit_cpp(const core::Program& program, const std::string& symbol = "devo_genome",
                     OpcodeCounts* emitted = nullptr);

// The body checksum stored in an image's header.
std::uint32_t image_checksum(const core::Program& program);

} // namespace devo
