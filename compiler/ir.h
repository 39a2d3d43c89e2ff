// The genome IR: declarations as tables and code as functions of ISA instructions with
// symbolic jump labels. Lowered from the checked AST; the bytecode and C++ back ends read it.
#pragma once

#include "runtime/core/isa.h"

#include <cstdint>
#include <string>
#include <vector>

namespace devo::ir {

// What an agent slot holds. Slots are the agent's int32 variables; the broadcast ones are
// packed, LOW-relative, into the record that neighbours read.
enum class SlotKind : std::uint8_t { State, Relay, GradientValue, SourceFlag, PortEnd };

struct Slot {
    std::string name;
    SlotKind kind;
    bool broadcast;
    std::int32_t low;
    std::int32_t high;
    std::int32_t init;
    std::uint16_t bit_offset = 0; // in the broadcast record, when broadcast
    std::uint8_t bit_width = 0;
    std::vector<std::string> members = {}; // an enum state's member names, by value; else empty
};

enum class ParamKind : std::uint8_t { Int, Real, Bool, Enum };

struct Param {
    std::string name;
    ParamKind kind;
    std::int32_t value; // default; reals in thousandths
    std::int32_t low;
    std::int32_t high;
};

struct Port {
    std::string name;
    std::uint8_t capacity;
    std::uint16_t in_slot;
    std::uint16_t out_slot;
};

// A spring constant: a literal (thousandths) or a parameter.
struct SpringOperand {
    bool is_param = false;
    std::int32_t value = 0; // thousandths, or the parameter index
};

struct NeighbourClass {
    std::string name;
    std::uint16_t condition; // function index (a value function of the neighbour at depth 0)
    bool messages;
    bool spring;
    SpringOperand stiffness;
    SpringOperand length;
};

struct Gradient {
    std::string name;
    std::uint16_t value_slot;
    std::uint16_t source_slot;
    bool over_link;
    std::uint8_t port;     // over_link
    std::uint32_t classes; // !over_link: class bit mask
    std::uint16_t filter;  // isa::no_function or a value function (neighbour at depth 0)
    std::int32_t limit;
};

struct Relay {
    std::string name;
    std::uint16_t slot;
    std::uint32_t classes;
    bool by_max;
};

struct Field {
    std::string name;
    std::int32_t low;
    std::int32_t high;
};

struct Message {
    std::string name;
    std::vector<Field> fields;
};

struct Rule {
    std::string name;
    std::uint16_t function;
    std::uint8_t phase; // 0xFF: every phase
};

struct Handler {
    std::uint8_t message;
    std::uint8_t phase; // 0xFF: every phase
    std::uint16_t function;
};

// One instruction. Operand use follows the opcode's format: a (u8/u16/i16/i32), b (u32),
// and for QUERY: a = kind, e = depth, b = classes, c = filter, d = value. A jump's `a` is a
// label id until the emitter resolves it. op == Opcode::Count marks a label (`a` = its id).
struct Instr {
    isa::Opcode op;
    std::int32_t a = 0;
    std::uint32_t b = 0;
    std::uint16_t c = 0;
    std::uint16_t d = 0;
    std::uint8_t e = 0;
    std::uint32_t line = 0;

    bool is_label() const { return op == isa::Opcode::Count; }
};

enum class FunctionKind : std::uint8_t { Body, Value };

struct Function {
    std::string name;
    FunctionKind kind;
    std::vector<Instr> code;
    int labels = 0;
};

inline constexpr std::uint8_t every_phase = 0xFF;

struct Module {
    std::string name;
    std::uint32_t source_hash = 0;
    std::vector<Param> params;
    std::vector<Slot> slots;
    std::uint16_t broadcast_bits = 0;
    std::vector<Port> ports;
    std::vector<NeighbourClass> classes;
    std::vector<Gradient> gradients;
    std::vector<Relay> relays;
    std::vector<Message> messages;
    std::vector<std::string> phases;
    std::vector<std::string> roles;
    std::uint16_t init_all = isa::no_function;
    std::vector<std::uint16_t> init_role; // per role, or no_function
    std::vector<Rule> rules;
    std::vector<Handler> handlers;
    std::vector<std::uint16_t> enter_phase; // per phase, or no_function
    std::uint8_t locals = 0;                // locals of the largest entry
    std::vector<Function> functions;
};

// The IR as text, for `devo build --emit=ir`.
std::string dump(const Module& module);

// Superinstructions, in place: the commonest pairs of the shipped genomes become one
// instruction each (LOAD a; DEFINED -> LOAD_DEFINED a; PUSH_SMALL a; EQ -> EQ_SMALL a;
// CURRENT 0; NFIELD a -> NFIELD_CURRENT a), and NOT before a conditional jump becomes the
// opposite jump; only where no label falls between the two.
void fuse_instructions(Function& function);

// Jump threading, in place: a jump whose target is another jump (or, for JUMP, a return) goes
// straight to where that one leads, when the value on the stack decides the second jump the
// same way every time it arrives from the first (KEEP_IF_FALSE keeps a zero, so a
// JUMP_IF_FALSE there always jumps). The stack depth at every label is unchanged.
void thread_jumps(Function& function);

// Compare-and-branch, in place, after jump threading (which reasons about JUMP_IF_* alone):
// EQ_SMALL b; JUMP_IF_FALSE a -> JUMP_IF_NE_SMALL a b, and with JUMP_IF_TRUE -> JUMP_IF_EQ_SMALL.
void fuse_compare_jumps(Function& function);

} // namespace devo::ir
