// The devo instruction set: the one table that the emitter, disassembler, verifier,
// interpreter and the C++/LLVM back ends all include. Freestanding.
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

// Operand formats: the bytes that follow the opcode.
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

// X(NAME, FORMAT, POPS, PUSHES, MEANING). POPS = -1: the message's field count (+1 for SEND).
#define DEVO_OPCODES(X)                                                                            \
    X(PUSH, I32, 0, 1, "push the constant a")                                                      \
    X(PUSH_SMALL, I8, 0, 1, "push the constant a (-128..127)")                                     \
    X(LOAD, U16, 0, 1, "push this agent's slot a")                                                 \
    X(STORE, U16, 1, 0, "pop into this agent's slot a, clamped to the slot's range")               \
    X(PARAM, U16, 0, 1, "push parameter a (as set for this run)")                                  \
    X(LOCAL_GET, U8, 0, 1, "push local a")                                                         \
    X(LOCAL_SET, U8, 1, 0, "pop into local a")                                                     \
    X(NFIELD, U16, 1, 1,                                                                           \
      "pop a neighbour, push its last broadcast slot a (0 or UNDEFINED for NOBODY)")               \
    X(NDIST, None, 1, 1, "pop a neighbour, push its distance in thousandths (0 for NOBODY)")       \
    X(NANGLE, None, 1, 1, "pop a neighbour, push its bearing in degrees -180..180")                \
    X(CURRENT, U8, 0, 1, "push the neighbour of the query at depth a")                             \
    X(SENDER, None, 0, 1, "push the sender of the message being handled (NOBODY if out of range)") \
    X(FIELD, U8, 0, 1, "push field a of the message being handled")                                \
    X(PHASE, None, 0, 1, "push the current phase")                                                 \
    X(ADD, None, 2, 1, "int +, wrapping")                                                          \
    X(SUB, None, 2, 1, "int -, wrapping")                                                          \
    X(MUL, None, 2, 1, "int *, wrapping")                                                          \
    X(DIV, None, 2, 1, "int /, toward zero; x / 0 = 0")                                            \
    X(MOD, None, 2, 1, "int %, sign of the dividend; x % 0 = 0")                                   \
    X(NEG, None, 1, 1, "int unary -, wrapping")                                                    \
    X(ABS, None, 1, 1, "int absolute value, wrapping")                                             \
    X(MIN, None, 2, 1, "the smaller int")                                                          \
    X(MAX, None, 2, 1, "the larger int")                                                           \
    X(HADD, None, 2, 1, "+ on gradient values: UNDEFINED if either is")                            \
    X(HSUB, None, 2, 1, "- on gradient values: UNDEFINED if either is")                            \
    X(HMUL, None, 2, 1, "* on gradient values: UNDEFINED if either is")                            \
    X(HDIV, None, 2, 1, "/ on gradient values: UNDEFINED if either is")                            \
    X(HMOD, None, 2, 1, "% on gradient values: UNDEFINED if either is")                            \
    X(HNEG, None, 1, 1, "unary - on a gradient value")                                             \
    X(HABS, None, 1, 1, "absolute value of a gradient value")                                      \
    X(HMIN, None, 2, 1, "the smaller gradient value: UNDEFINED if either is")                      \
    X(HMAX, None, 2, 1, "the larger gradient value: UNDEFINED if either is")                       \
    X(EQ, None, 2, 1, "a == b (UNDEFINED equals only UNDEFINED)")                                  \
    X(NE, None, 2, 1, "a != b")                                                                    \
    X(LT, None, 2, 1, "int a < b")                                                                 \
    X(LE, None, 2, 1, "int a <= b")                                                                \
    X(GT, None, 2, 1, "int a > b")                                                                 \
    X(GE, None, 2, 1, "int a >= b")                                                                \
    X(HLT, None, 2, 1, "a < b; false if either is UNDEFINED")                                      \
    X(HLE, None, 2, 1, "a <= b; false if either is UNDEFINED")                                     \
    X(HGT, None, 2, 1, "a > b; false if either is UNDEFINED")                                      \
    X(HGE, None, 2, 1, "a >= b; false if either is UNDEFINED")                                     \
    X(NOT, None, 1, 1, "bool not")                                                                 \
    X(DEFINED, None, 1, 1, "1 if the value is not UNDEFINED")                                      \
    X(DEFINED_OR, None, 2, 1, "a if a is not UNDEFINED, else b")                                   \
    X(IS_CLASS, U8, 1, 1, "pop a neighbour, push 1 if it is in class a")                           \
    X(LINKED, U8, 1, 1, "pop a neighbour, push 1 if linked on port end selector a (0xFF any)")     \
    X(RANDOM, None, 2, 1, "pop hi, lo; push a random int in lo..hi from the agent's generator")    \
    X(QUERY, Query, 0, 1, "run a neighbour query (see QueryKind)")                                 \
    X(JUMP, I16, 0, 0, "jump forward by a")                                                        \
    X(JUMP_IF_FALSE, I16, 1, 0, "pop; jump forward by a if zero")                                  \
    X(JUMP_IF_TRUE, I16, 1, 0, "pop; jump forward by a if not zero")                               \
    X(KEEP_IF_FALSE, I16, 1, 1, "if the top is zero jump forward by a, keeping it; else pop it")   \
    X(KEEP_IF_TRUE, I16, 1, 1,                                                                     \
      "if the top is not zero jump forward by a, keeping it; else pop it")                         \
    X(POP, None, 1, 0, "drop the top value")                                                       \
    X(PORT_OPEN, U8, 0, 0, "open port end a (2 * port + 0 for in, + 1 for out) if closed")         \
    X(PORT_CLOSE, U8, 0, 0, "close port end a and break its links")                                \
    X(SOURCE_BECOME, U8, 0, 0, "become a source of gradient a (its value is 0 at once)")           \
    X(SOURCE_STOP, U8, 0, 0, "stop being a source of gradient a")                                  \
    X(HANDOVER, U8, 1, 0, "pop a neighbour; hand the source of gradient a to it")                  \
    X(SEND, U8, -1, 0, "pop the fields of message a, then the receiver; queue it")                 \
    X(BROADCAST, U8U32, -1, 0, "pop the fields of message a; queue it to neighbours of classes b") \
    X(MOVE, U8, 0, 0, "set this step's motion to a (see Motion)")                                  \
    X(RETURN, None, 0, 0, "end a body function")                                                   \
    X(RETURN_VALUE, None, 1, 0, "end a value function with the top value")                         \
    X(LOAD_DEFINED, U16, 0, 1, "push 1 if this agent's slot a is not UNDEFINED (LOAD a; DEFINED)") \
    X(EQ_SMALL, I8, 1, 1, "pop v, push v == a (PUSH_SMALL a; EQ)")                                 \
    X(NFIELD_CURRENT, U16, 0, 1,                                                                   \
      "push slot a of the neighbour of the query at depth 0 (CURRENT 0; NFIELD a)")                \
    X(JUMP_IF_NE_SMALL, I16I8, 1, 0,                                                               \
      "pop v; jump forward by a if v != b (EQ_SMALL b; JUMP_IF_FALSE a)")                          \
    X(JUMP_IF_EQ_SMALL, I16I8, 1, 0,                                                               \
      "pop v; jump forward by a if v == b (EQ_SMALL b; JUMP_IF_TRUE a)")

enum class Opcode : uint8_t {
#define DEVO_OPCODE_ENUM(name, format, pops, pushes, meaning) name,
    DEVO_OPCODES(DEVO_OPCODE_ENUM)
#undef DEVO_OPCODE_ENUM
        Count
};

// What the core needs of an opcode. Names and meanings are separate arrays that only host
// tools use, so the firmware carries none of their strings.
struct OpcodeInfo {
    Format format;
    int8_t pops;
    int8_t pushes;
};

inline constexpr OpcodeInfo opcode_table[] = {
#define DEVO_OPCODE_INFO(name, format, pops, pushes, meaning) {Format::format, pops, pushes},
    DEVO_OPCODES(DEVO_OPCODE_INFO)
#undef DEVO_OPCODE_INFO
};

inline constexpr const char* opcode_names[] = {
#define DEVO_OPCODE_NAME(name, format, pops, pushes, meaning) #name,
    DEVO_OPCODES(DEVO_OPCODE_NAME)
#undef DEVO_OPCODE_NAME
};

inline constexpr const char* opcode_meanings[] = {
#define DEVO_OPCODE_MEANING(name, format, pops, pushes, meaning) meaning,
    DEVO_OPCODES(DEVO_OPCODE_MEANING)
#undef DEVO_OPCODE_MEANING
};

inline constexpr int opcode_count = static_cast<int>(Opcode::Count);

constexpr const OpcodeInfo& info(Opcode op) {
    return opcode_table[static_cast<int>(op)];
}
// The jumps: every opcode whose operand starts with a forward jump offset (formats I16, I16I8).
constexpr bool is_jump(Opcode op) {
    return info(op).format == Format::I16 || info(op).format == Format::I16I8;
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
