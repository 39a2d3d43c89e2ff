// The devo instruction set: the one table that the encoder, disassembler, verifier,
// interpreter and the C++ back end all include. Freestanding.
//
// A genome image holds functions of straight-line code with forward jumps only (a genome step
// has no loops); neighbour queries are single instructions that run a sub-function once per
// neighbour. Every instruction is one opcode byte followed by its operands, little-endian:
//
//   +--------+----------- operands (per format) -----------+
//   | opcode |  u8 | u16 | i16 | i32 | u8 u8 u32 u16 u16    |
//   +--------+---------------------------------------------+
//
// Values on the stack are int32: ints, bools (0/1), enum members, reals in thousandths,
// gradient values (UNDEFINED = INT32_MIN), port states, phases and neighbour references
// (an index into the neighbour table, or NOBODY = -1).
#pragma once

#include <stdint.h>

namespace devo::isa {

// Operand formats: the bytes that follow the opcode (what the operands mean is their kind).
enum class Format : uint8_t {
    None,  // -
    U8,    // a: u8
    I8,    // a: i8
    U16,   // a: u16
    I16,   // a: i16 (a forward jump offset, relative to the next instruction)
    I32,   // a: i32
    U8U32, // a: u8, b: u32
    Query, // kind: u8, depth: u8, classes: u32, filter: u16, value: u16
    I16I8, // a: i16 (a forward jump offset, relative to the next instruction), b: i8
};

// Operand bytes per format.
constexpr int operand_bytes(Format format) {
    switch (format) {
    case Format::None:
        return 0;
    case Format::U8:
    case Format::I8:
        return 1;
    case Format::U16:
    case Format::I16:
        return 2;
    case Format::I32:
        return 4;
    case Format::U8U32:
        return 5;
    case Format::Query:
        return 10;
    case Format::I16I8:
        return 3;
    }
    return 0;
}

// How `devo isa` names a format (every format here: the switch has no default).
constexpr const char* format_name(Format format) {
    switch (format) {
    case Format::None:
        return "-";
    case Format::U8:
        return "u8";
    case Format::I8:
        return "i8";
    case Format::U16:
        return "u16";
    case Format::I16:
        return "i16";
    case Format::I32:
        return "i32";
    case Format::U8U32:
        return "u8 u32";
    case Format::Query:
        return "query";
    case Format::I16I8:
        return "i16 i8";
    }
    return "?";
}

// Operand kinds: what the operands of an instruction name, so that the verifier checks each
// against the program's tables by its kind, not by its opcode. Each kind has its formats.
enum class OperandKind : uint8_t {
    None,             // -
    Constant,         // a: a value (I8, I32)
    Slot,             // a: one of this agent's slots (U16)
    WritableSlot,     // a: a slot the genome may store into: a state or a relay (U16)
    BroadcastSlot,    // a: a broadcast slot, read from a neighbour's record (U16)
    Param,            // a: a parameter (U16)
    Local,            // a: a local (U8)
    QueryDepth,       // a: the depth of a running query (U8)
    Field,            // a: a field of the message being handled (U8)
    Class,            // a: a neighbour class (U8)
    LinkSelector,     // a: a port end, link_any_end_of | port, or any_port (U8)
    PortEnd,          // a: a port end, 2 * port + 0 for in, + 1 for out (U8)
    Gradient,         // a: a gradient (U8)
    Message,          // a: a message, whose fields are popped (U8)
    MessageToClasses, // a: a message, whose fields are popped; b: a class mask (U8U32)
    Motion,           // a: a Motion (U8)
    Query,            // a neighbour query: kind, depth, classes, filter, value (Query)
    Jump,             // a: a forward jump offset, relative to the next instruction (I16)
    JumpOnConstant,   // a: a forward jump offset; b: the constant compared with (I16I8)
};

// How `devo isa` names an operand kind (every kind here: the switch has no default).
constexpr const char* kind_name(OperandKind kind) {
    switch (kind) {
    case OperandKind::None:
        return "-";
    case OperandKind::Constant:
        return "constant";
    case OperandKind::Slot:
        return "slot";
    case OperandKind::WritableSlot:
        return "writable-slot";
    case OperandKind::BroadcastSlot:
        return "broadcast-slot";
    case OperandKind::Param:
        return "param";
    case OperandKind::Local:
        return "local";
    case OperandKind::QueryDepth:
        return "query-depth";
    case OperandKind::Field:
        return "field";
    case OperandKind::Class:
        return "class";
    case OperandKind::LinkSelector:
        return "link-selector";
    case OperandKind::PortEnd:
        return "port-end";
    case OperandKind::Gradient:
        return "gradient";
    case OperandKind::Message:
        return "message";
    case OperandKind::MessageToClasses:
        return "message+classes";
    case OperandKind::Motion:
        return "motion";
    case OperandKind::Query:
        return "query";
    case OperandKind::Jump:
        return "jump";
    case OperandKind::JumpOnConstant:
        return "jump+constant";
    }
    return "?";
}

// Whether `format` is one that operands of `kind` come in.
constexpr bool kind_fits(OperandKind kind, Format format) {
    using K = OperandKind;
    switch (kind) {
    case K::None:
        return format == Format::None;
    case K::Constant:
        return format == Format::I8 || format == Format::I32;
    case K::Slot:
    case K::WritableSlot:
    case K::BroadcastSlot:
    case K::Param:
        return format == Format::U16;
    case K::Local:
    case K::QueryDepth:
    case K::Field:
    case K::Class:
    case K::LinkSelector:
    case K::PortEnd:
    case K::Gradient:
    case K::Message:
    case K::Motion:
        return format == Format::U8;
    case K::MessageToClasses:
        return format == Format::U8U32;
    case K::Query:
        return format == Format::Query;
    case K::Jump:
        return format == Format::I16;
    case K::JumpOnConstant:
        return format == Format::I16I8;
    }
    return false;
}

// X(NAME, BYTE, FORMAT, OPERANDS, POPS, PUSHES, MEANING).
// BYTE is the opcode in the image, the wire format robots receive: it is fixed once given and
// never reused (tests/core/isa_test.cpp pins every one). Rows are listed in byte order without
// gaps, so that tables indexed by row are indexed by byte (the VM's threaded dispatch, `devo
// isa`): a new opcode takes the next byte and goes last. OPERANDS is the operand kind.
// POPS < 0: the message's field count, plus -1 - POPS values under them (SEND's receiver).
#define DEVO_OPCODES(X)                                                                            \
    X(PUSH, 0, I32, Constant, 0, 1, "push the constant a")                                         \
    X(PUSH_SMALL, 1, I8, Constant, 0, 1, "push the constant a (-128..127)")                        \
    X(LOAD, 2, U16, Slot, 0, 1, "push this agent's slot a")                                        \
    X(STORE, 3, U16, WritableSlot, 1, 0,                                                           \
      "pop into this agent's slot a, clamped to the slot's range")                                 \
    X(PARAM, 4, U16, Param, 0, 1, "push parameter a (as set for this run)")                        \
    X(LOCAL_GET, 5, U8, Local, 0, 1, "push local a")                                               \
    X(LOCAL_SET, 6, U8, Local, 1, 0, "pop into local a")                                           \
    X(NFIELD, 7, U16, BroadcastSlot, 1, 1,                                                         \
      "pop a neighbour, push its last broadcast slot a (0 or UNDEFINED for NOBODY)")               \
    X(NDIST, 8, None, None, 1, 1,                                                                  \
      "pop a neighbour, push its distance in thousandths (0 for NOBODY)")                          \
    X(NANGLE, 9, None, None, 1, 1, "pop a neighbour, push its bearing in degrees -180..180")       \
    X(CURRENT, 10, U8, QueryDepth, 0, 1, "push the neighbour of the query at depth a")             \
    X(SENDER, 11, None, None, 0, 1,                                                                \
      "push the sender of the message being handled (NOBODY if out of range)")                     \
    X(FIELD, 12, U8, Field, 0, 1, "push field a of the message being handled")                     \
    X(PHASE, 13, None, None, 0, 1, "push the current phase")                                       \
    X(ADD, 14, None, None, 2, 1, "int +, wrapping")                                                \
    X(SUB, 15, None, None, 2, 1, "int -, wrapping")                                                \
    X(MUL, 16, None, None, 2, 1, "int *, wrapping")                                                \
    X(DIV, 17, None, None, 2, 1, "int /, toward zero; x / 0 = 0")                                  \
    X(MOD, 18, None, None, 2, 1, "int %, sign of the dividend; x % 0 = 0")                         \
    X(NEG, 19, None, None, 1, 1, "int unary -, wrapping")                                          \
    X(ABS, 20, None, None, 1, 1, "int absolute value, wrapping")                                   \
    X(MIN, 21, None, None, 2, 1, "the smaller int")                                                \
    X(MAX, 22, None, None, 2, 1, "the larger int")                                                 \
    X(HADD, 23, None, None, 2, 1, "+ on gradient values: UNDEFINED if either is")                  \
    X(HSUB, 24, None, None, 2, 1, "- on gradient values: UNDEFINED if either is")                  \
    X(HMUL, 25, None, None, 2, 1, "* on gradient values: UNDEFINED if either is")                  \
    X(HDIV, 26, None, None, 2, 1, "/ on gradient values: UNDEFINED if either is")                  \
    X(HMOD, 27, None, None, 2, 1, "% on gradient values: UNDEFINED if either is")                  \
    X(HNEG, 28, None, None, 1, 1, "unary - on a gradient value")                                   \
    X(HABS, 29, None, None, 1, 1, "absolute value of a gradient value")                            \
    X(HMIN, 30, None, None, 2, 1, "the smaller gradient value: UNDEFINED if either is")            \
    X(HMAX, 31, None, None, 2, 1, "the larger gradient value: UNDEFINED if either is")             \
    X(EQ, 32, None, None, 2, 1, "a == b (UNDEFINED equals only UNDEFINED)")                        \
    X(NE, 33, None, None, 2, 1, "a != b")                                                          \
    X(LT, 34, None, None, 2, 1, "int a < b")                                                       \
    X(LE, 35, None, None, 2, 1, "int a <= b")                                                      \
    X(GT, 36, None, None, 2, 1, "int a > b")                                                       \
    X(GE, 37, None, None, 2, 1, "int a >= b")                                                      \
    X(HLT, 38, None, None, 2, 1, "a < b; false if either is UNDEFINED")                            \
    X(HLE, 39, None, None, 2, 1, "a <= b; false if either is UNDEFINED")                           \
    X(HGT, 40, None, None, 2, 1, "a > b; false if either is UNDEFINED")                            \
    X(HGE, 41, None, None, 2, 1, "a >= b; false if either is UNDEFINED")                           \
    X(NOT, 42, None, None, 1, 1, "bool not")                                                       \
    X(DEFINED, 43, None, None, 1, 1, "1 if the value is not UNDEFINED")                            \
    X(DEFINED_OR, 44, None, None, 2, 1, "a if a is not UNDEFINED, else b")                         \
    X(IS_CLASS, 45, U8, Class, 1, 1, "pop a neighbour, push 1 if it is in class a")                \
    X(LINKED, 46, U8, LinkSelector, 1, 1,                                                          \
      "pop a neighbour, push 1 if linked on port end selector a (0xFF any)")                       \
    X(RANDOM, 47, None, None, 2, 1,                                                                \
      "pop hi, lo; push a random int in lo..hi from the agent's generator")                        \
    X(QUERY, 48, Query, Query, 0, 1, "run a neighbour query (see QueryKind)")                      \
    X(JUMP, 49, I16, Jump, 0, 0, "jump forward by a")                                              \
    X(JUMP_IF_FALSE, 50, I16, Jump, 1, 0, "pop; jump forward by a if zero")                        \
    X(JUMP_IF_TRUE, 51, I16, Jump, 1, 0, "pop; jump forward by a if not zero")                     \
    X(KEEP_IF_FALSE, 52, I16, Jump, 1, 1,                                                          \
      "if the top is zero jump forward by a, keeping it; else pop it")                             \
    X(KEEP_IF_TRUE, 53, I16, Jump, 1, 1,                                                           \
      "if the top is not zero jump forward by a, keeping it; else pop it")                         \
    X(POP, 54, None, None, 1, 0, "drop the top value")                                             \
    X(PORT_OPEN, 55, U8, PortEnd, 0, 0,                                                            \
      "open port end a (2 * port + 0 for in, + 1 for out) if closed")                              \
    X(PORT_CLOSE, 56, U8, PortEnd, 0, 0, "close port end a and break its links")                   \
    X(SOURCE_BECOME, 57, U8, Gradient, 0, 0,                                                       \
      "become a source of gradient a (its value is 0 at once)")                                    \
    X(SOURCE_STOP, 58, U8, Gradient, 0, 0, "stop being a source of gradient a")                    \
    X(HANDOVER, 59, U8, Gradient, 1, 0, "pop a neighbour; hand the source of gradient a to it")    \
    X(SEND, 60, U8, Message, -2, 0, "pop the fields of message a, then the receiver; queue it")    \
    X(BROADCAST, 61, U8U32, MessageToClasses, -1, 0,                                               \
      "pop the fields of message a; queue it to neighbours of classes b")                          \
    X(MOVE, 62, U8, Motion, 0, 0, "set this step's motion to a (see Motion)")                      \
    X(RETURN, 63, None, None, 0, 0, "end a body function")                                         \
    X(RETURN_VALUE, 64, None, None, 1, 0, "end a value function with the top value")               \
    X(LOAD_DEFINED, 65, U16, Slot, 0, 1,                                                           \
      "push 1 if this agent's slot a is not UNDEFINED (LOAD a; DEFINED)")                          \
    X(EQ_SMALL, 66, I8, Constant, 1, 1, "pop v, push v == a (PUSH_SMALL a; EQ)")                   \
    X(NFIELD_CURRENT, 67, U16, BroadcastSlot, 0, 1,                                                \
      "push slot a of the neighbour of the query at depth 0 (CURRENT 0; NFIELD a)")                \
    X(JUMP_IF_NE_SMALL, 68, I16I8, JumpOnConstant, 1, 0,                                           \
      "pop v; jump forward by a if v != b (EQ_SMALL b; JUMP_IF_FALSE a)")                          \
    X(JUMP_IF_EQ_SMALL, 69, I16I8, JumpOnConstant, 1, 0,                                           \
      "pop v; jump forward by a if v == b (EQ_SMALL b; JUMP_IF_TRUE a)")

// The opcode bytes, row by row, for the compile-time checks below.
inline constexpr uint8_t opcode_bytes[] = {
#define DEVO_OPCODE_BYTE(name, byte, format, operands, pops, pushes, meaning) byte,
    DEVO_OPCODES(DEVO_OPCODE_BYTE)
#undef DEVO_OPCODE_BYTE
};

inline constexpr int opcode_count = static_cast<int>(sizeof opcode_bytes);

constexpr bool opcode_bytes_distinct() {
    for (int i = 0; i < opcode_count; ++i) {
        for (int j = i + 1; j < opcode_count; ++j) {
            if (opcode_bytes[i] == opcode_bytes[j]) {
                return false;
            }
        }
    }
    return true;
}
static_assert(opcode_bytes_distinct(), "two rows of DEVO_OPCODES share an opcode byte");

constexpr bool opcode_rows_in_byte_order() {
    for (int i = 0; i < opcode_count; ++i) {
        if (opcode_bytes[i] != i) {
            return false;
        }
    }
    return true;
}
static_assert(opcode_rows_in_byte_order(),
              "DEVO_OPCODES rows must be in byte order without gaps (row i has byte i): a new "
              "opcode takes the next byte and goes last, existing bytes never change");

enum class Opcode : uint8_t {
#define DEVO_OPCODE_ENUM(name, byte, format, operands, pops, pushes, meaning) name = byte,
    DEVO_OPCODES(DEVO_OPCODE_ENUM)
#undef DEVO_OPCODE_ENUM
        Count // one past the last byte: not an opcode (the IR marks labels with it)
};
static_assert(static_cast<int>(Opcode::Count) == opcode_count);

// What the core needs of an opcode, indexed by its byte. Names and meanings are separate
// arrays that only host tools use, so the firmware carries none of their strings.
struct OpcodeInfo {
    Format format;
    OperandKind operands;
    int8_t pops;
    int8_t pushes;
};

inline constexpr OpcodeInfo opcode_table[] = {
#define DEVO_OPCODE_INFO(name, byte, format, operands, pops, pushes, meaning)                      \
    {Format::format, OperandKind::operands, pops, pushes},
    DEVO_OPCODES(DEVO_OPCODE_INFO)
#undef DEVO_OPCODE_INFO
};

inline constexpr const char* opcode_names[] = {
#define DEVO_OPCODE_NAME(name, byte, format, operands, pops, pushes, meaning) #name,
    DEVO_OPCODES(DEVO_OPCODE_NAME)
#undef DEVO_OPCODE_NAME
};

inline constexpr const char* opcode_meanings[] = {
#define DEVO_OPCODE_MEANING(name, byte, format, operands, pops, pushes, meaning) meaning,
    DEVO_OPCODES(DEVO_OPCODE_MEANING)
#undef DEVO_OPCODE_MEANING
};

constexpr bool operand_kinds_fit_formats() {
    for (const OpcodeInfo& info : opcode_table) {
        if (!kind_fits(info.operands, info.format)) {
            return false;
        }
    }
    return true;
}
static_assert(operand_kinds_fit_formats(), "an opcode's operand kind does not fit its format");

// Rows whose pops vary (POPS < 0) pop a message's fields: their operand names the message.
constexpr bool variable_pops_name_a_message() {
    for (const OpcodeInfo& info : opcode_table) {
        bool message =
            info.operands == OperandKind::Message || info.operands == OperandKind::MessageToClasses;
        if (info.pops < 0 && !message) {
            return false;
        }
    }
    return true;
}
static_assert(variable_pops_name_a_message(), "an opcode with POPS < 0 names no message");

// Whether `byte` is an opcode (the verifier refuses any other).
constexpr bool is_opcode(uint8_t byte) {
    return byte < opcode_count;
}
constexpr const OpcodeInfo& info(Opcode op) {
    return opcode_table[static_cast<int>(op)];
}
// The jumps: every opcode whose operand starts with a forward jump offset.
constexpr bool is_jump(Opcode op) {
    return info(op).operands == OperandKind::Jump ||
           info(op).operands == OperandKind::JumpOnConstant;
}
// The values `op` pops, given the field count of its message (for SEND and BROADCAST).
constexpr int pops_of(const OpcodeInfo& info, int message_fields) {
    return info.pops >= 0 ? info.pops : message_fields + (-1 - info.pops);
}
constexpr const char* name(Opcode op) {
    return opcode_names[static_cast<int>(op)];
}

// The query kinds of QUERY.
enum class QueryKind : uint8_t { Exists, Count, Min, Max, ArgMin, ArgMax };

// The motions of MOVE.
enum class Motion : uint8_t { Springs, Search, RandomWalk, Explore, Halt };

inline constexpr int32_t undefined_value = INT32_MIN;
inline constexpr int32_t nobody = -1;
inline constexpr uint16_t no_function = 0xFFFF;
inline constexpr uint8_t any_port = 0xFF;
inline constexpr uint32_t all_classes = 0xFFFFFFFFu;

// LINKED selectors: 0xFF any link; 0x80 | port: any link on that port pair; else a port end.
inline constexpr uint8_t link_any_end_of = 0x80;

} // namespace devo::isa
