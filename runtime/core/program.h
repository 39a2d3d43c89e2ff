// A genome image, loaded and verified: the tables the agent core reads, in fixed-capacity
// arrays, and the code, which stays in the image's bytes. Freestanding.
//
// Image format (little-endian; version 2):
//   header   "DEVO" u16 version u16 0 u32 image_bytes u32 source_hash u32 checksum
//            u8 name_length, name bytes
//   params   u8 n   { u8 kind, i32 value, i32 low, i32 high }
//   slots    u8 n   { u8 kind, u8 broadcast, i32 low, i32 high, i32 init, u16 bit_offset,
//                     u8 bit_width }                                         u16 broadcast_bits
//   ports    u8 n   { u8 capacity, u8 in_slot, u8 out_slot }
//   classes  u8 n   { u16 condition, u8 flags (1 messages, 2 spring),
//                     u8 stiffness_is_param, i32 stiffness, u8 length_is_param, i32 length }
//   gradients u8 n  { u8 value_slot, u8 source_slot, u8 over_link, u8 port, u32 classes,
//                     u16 filter, i32 limit }
//   relays   u8 n   { u8 slot, u32 classes, u8 by_max }
//   messages u8 n   { u8 fields, { i32 low, i32 high } * fields }
//   u8 phases, u8 roles, u16 init_all, u16 init_role[roles], u16 enter_phase[phases]
//   rules    u8 n   { u16 function, u8 phase }
//   handlers u8 n   { u8 message, u8 phase, u16 function }
//   u8 locals
//   functions u16 n { u32 code_offset, u32 code_bytes, u8 kind (0 body, 1 value) }
//   u32 code_bytes, code
//   u32 line_bytes, per function: u16 entries { u16 pc, u16 line }
// checksum is FNV-1a over every byte of the image but its own four (image_checksum).
#pragma once

#include "runtime/core/hash.h"
#include "runtime/core/isa.h"

#include <stddef.h>
#include <stdint.h>

namespace devo::core {

// Capacities of one loaded program; an image that needs more is refused by the verifier.
// A target sets its own with -D (the robot's are far smaller than the host's).
#ifndef DEVO_PROGRAM_PARAMS
#define DEVO_PROGRAM_PARAMS 32
#endif
#ifndef DEVO_PROGRAM_SLOTS
#define DEVO_PROGRAM_SLOTS 96
#endif
#ifndef DEVO_PROGRAM_CLASSES
#define DEVO_PROGRAM_CLASSES 16
#endif
#ifndef DEVO_PROGRAM_GRADIENTS
#define DEVO_PROGRAM_GRADIENTS 16
#endif
#ifndef DEVO_PROGRAM_RULES
#define DEVO_PROGRAM_RULES 48
#endif
#ifndef DEVO_PROGRAM_FUNCTIONS
#define DEVO_PROGRAM_FUNCTIONS 160
#endif
#ifndef DEVO_PROGRAM_RELAYS
#define DEVO_PROGRAM_RELAYS 8
#endif
#ifndef DEVO_PROGRAM_MESSAGES
#define DEVO_PROGRAM_MESSAGES 8
#endif
#ifndef DEVO_PROGRAM_HANDLERS
#define DEVO_PROGRAM_HANDLERS 16
#endif
#ifndef DEVO_PROGRAM_FIELDS
#define DEVO_PROGRAM_FIELDS 6
#endif
#ifndef DEVO_PROGRAM_LOCALS
#define DEVO_PROGRAM_LOCALS 32
#endif
#ifndef DEVO_PROGRAM_BROADCAST_BYTES
#define DEVO_PROGRAM_BROADCAST_BYTES 64
#endif

struct ProgramLimits {
    static constexpr int params = DEVO_PROGRAM_PARAMS;
    static constexpr int slots = DEVO_PROGRAM_SLOTS;
    static constexpr int ports = 4;
    static constexpr int classes = DEVO_PROGRAM_CLASSES;
    static constexpr int gradients = DEVO_PROGRAM_GRADIENTS;
    static constexpr int relays = DEVO_PROGRAM_RELAYS;
    static constexpr int messages = DEVO_PROGRAM_MESSAGES;
    static constexpr int fields = DEVO_PROGRAM_FIELDS;
    static constexpr int phases = 8;
    static constexpr int roles = 8;
    static constexpr int rules = DEVO_PROGRAM_RULES;
    static constexpr int handlers = DEVO_PROGRAM_HANDLERS;
    static constexpr int functions = DEVO_PROGRAM_FUNCTIONS;
    static constexpr int locals = DEVO_PROGRAM_LOCALS;
    static constexpr int stack = 32;
    static constexpr int query_depth = 3;
    static constexpr int broadcast_bytes = DEVO_PROGRAM_BROADCAST_BYTES;
};

// Little-endian fields of an image, read wherever images are read.
inline uint16_t read_u16(const uint8_t* p) {
    return static_cast<uint16_t>(p[0] | p[1] << 8);
}
inline uint32_t read_u32(const uint8_t* p) {
    return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
           static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
}
inline int32_t read_i32(const uint8_t* p) {
    return static_cast<int32_t>(read_u32(p));
}

inline constexpr uint8_t image_magic[4] = {'D', 'E', 'V', 'O'};
inline constexpr uint16_t image_version = 2; // 2: the checksum covers the header too
inline constexpr int image_fixed_header = 20;

enum class SlotKind : uint8_t { State, Relay, GradientValue, SourceFlag, PortEnd };
enum class FunctionKind : uint8_t { Body, Value };

// 16 bytes: the robot keeps one per slot in RAM. Initial values stay in the image
// (Program::slot_init reads them at set-up).
struct SlotInfo {
    SlotKind kind;
    bool broadcast;
    uint8_t bit_width;
    uint16_t bit_offset;
    int32_t low;
    int32_t high;
};

struct ParamInfo {
    uint8_t kind;
    int32_t value;
    int32_t low;
    int32_t high;
};

struct PortInfo {
    uint8_t capacity;
    uint8_t in_slot;
    uint8_t out_slot;
};

struct SpringOperand {
    bool is_param;
    int32_t value;
};

struct ClassInfo {
    uint16_t condition;
    bool messages;
    bool spring;
    SpringOperand stiffness;
    SpringOperand length;
};

struct GradientInfo {
    uint8_t value_slot;
    uint8_t source_slot;
    bool over_link;
    uint8_t port;
    uint32_t classes;
    uint16_t filter;
    int32_t limit;
};

struct RelayInfo {
    uint8_t slot;
    uint32_t classes;
    bool by_max;
};

struct MessageInfo {
    uint8_t field_count;
    int32_t low[ProgramLimits::fields];
    int32_t high[ProgramLimits::fields];
};

struct RuleInfo {
    uint16_t function;
    uint8_t phase;
};

struct HandlerInfo {
    uint8_t message;
    uint8_t phase;
    uint16_t function;
};

// Kept small: the robot holds one per function in RAM.
struct FunctionInfo {
    uint16_t code_offset;
    uint16_t code_bytes;
    FunctionKind kind;
    uint8_t max_stack;    // computed by the verifier
    uint8_t query_height; // queries nested below this function (verifier), at most query_depth
    uint16_t line_offset; // into the image: this function's line entries
    uint16_t line_entries;
};

// Why an image was refused; `offset` is the byte (or code offset) where it was found.
struct VerifyError {
    const char* reason = nullptr; // null: accepted
    uint16_t site = 0;            // the verifier's source line of the failed check
    uint32_t offset = 0;
    int32_t function = -1;

    bool ok() const { return reason == nullptr; }
};

struct Program {
    const uint8_t* image = nullptr;
    uint32_t image_bytes = 0;
    uint32_t source_hash = 0;
    const uint8_t* name = nullptr;
    uint8_t name_length = 0;

    uint8_t param_count = 0;
    ParamInfo params[ProgramLimits::params];
    uint8_t slot_count = 0;
    SlotInfo slots[ProgramLimits::slots];
    uint32_t slot_table = 0; // image offset of the slot records (17 bytes each)
    uint16_t broadcast_bits = 0;
    uint8_t port_count = 0;
    PortInfo ports[ProgramLimits::ports];
    uint8_t class_count = 0;
    ClassInfo classes[ProgramLimits::classes];
    uint8_t gradient_count = 0;
    GradientInfo gradients[ProgramLimits::gradients];
    uint8_t relay_count = 0;
    RelayInfo relays[ProgramLimits::relays];
    uint8_t message_count = 0;
    MessageInfo messages[ProgramLimits::messages];
    uint8_t phase_count = 0;
    uint8_t role_count = 0;
    uint16_t init_all = isa::no_function;
    uint16_t init_role[ProgramLimits::roles];
    uint16_t enter_phase[ProgramLimits::phases];
    uint8_t rule_count = 0;
    RuleInfo rules[ProgramLimits::rules];
    uint8_t handler_count = 0;
    HandlerInfo handlers[ProgramLimits::handlers];
    uint8_t locals = 0;
    uint16_t function_count = 0;
    FunctionInfo functions[ProgramLimits::functions];
    const uint8_t* code = nullptr;
    uint32_t code_bytes = 0;

    uint16_t broadcast_bytes() const { return static_cast<uint16_t>((broadcast_bits + 7) / 8); }
    // The same in whole 8-byte words (as records are copied and compared).
    uint16_t broadcast_words() const { return static_cast<uint16_t>((broadcast_bits + 63) / 64); }
    // The initial value of slot `s`, read from the image.
    int32_t slot_init(int s) const { return read_i32(image + slot_table + 17 * s + 10); }
    // The line of the instruction at `pc` in function `f`, 0 if unknown.
    uint32_t line_of(uint16_t f, uint32_t pc) const;
};

// Loads and completely verifies `bytes`: header, every table and index, every function's
// code (operands, jump targets, stack depth on every path, query nesting). Nothing in an
// accepted image can make the interpreter read or write outside the image or the agent.
VerifyError load_program(const uint8_t* bytes, uint32_t size, Program& program);

// FNV-1a (hash.h) of `size` bytes from `hash` on: the image's checksum and the genome's source
// hash.
uint32_t fnv1a(const uint8_t* bytes, uint32_t size, uint32_t hash = 2166136261u);
// The checksum an image's header carries (offset 16): FNV-1a of every byte of the image but
// the checksum itself, so that a flipped bit in the version, size or source hash is caught
// as surely as one in the body. `size` is at least image_fixed_header.
uint32_t image_checksum(const uint8_t* image, uint32_t size);

} // namespace devo::core
