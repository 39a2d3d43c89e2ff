// The binary operators of the genome language, defined once: how each is spelled, what kind
// of operator it is and the instruction it lowers to. The parser, the AST dump, the checker
// and the lowering all read this table.
#pragma once

#include "runtime/core/isa.h"

namespace devo::ast {

// X(NAME, SYMBOL, KIND, OPCODE, HOPS_OPCODE). OPCODE is the instruction on ints, reals and
// other values (for `and` and `or`, the jump that short-circuits them, keeping the deciding
// value); HOPS_OPCODE the instruction when either operand is a gradient value (hops).
#define DEVO_BINARY_OPERATORS(X)                                                                   \
    X(Or, "or", Logical, KEEP_IF_TRUE, KEEP_IF_TRUE)                                               \
    X(And, "and", Logical, KEEP_IF_FALSE, KEEP_IF_FALSE)                                           \
    X(Equal, "==", Equality, EQ, EQ)                                                               \
    X(NotEqual, "!=", Equality, NE, NE)                                                            \
    X(Less, "<", Ordering, LT, HLT)                                                                \
    X(LessEqual, "<=", Ordering, LE, HLE)                                                          \
    X(Greater, ">", Ordering, GT, HGT)                                                             \
    X(GreaterEqual, ">=", Ordering, GE, HGE)                                                       \
    X(Add, "+", Arithmetic, ADD, HADD)                                                             \
    X(Subtract, "-", Arithmetic, SUB, HSUB)                                                        \
    X(Multiply, "*", Arithmetic, MUL, HMUL)                                                        \
    X(Divide, "/", Arithmetic, DIV, HDIV)                                                          \
    X(Remainder, "%", Arithmetic, MOD, HMOD)

enum class BinaryOp {
#define DEVO_BINARY_ENUM(name, symbol, kind, opcode, hops_opcode) name,
    DEVO_BINARY_OPERATORS(DEVO_BINARY_ENUM)
#undef DEVO_BINARY_ENUM
};

// Logical operators take bools and short-circuit; equality compares any two values of one
// type; ordering compares numbers; arithmetic computes on numbers.
enum class OperatorKind { Logical, Equality, Ordering, Arithmetic };

struct BinaryOperator {
    const char* symbol;
    OperatorKind kind;
    isa::Opcode opcode;
    isa::Opcode hops_opcode;
};

inline constexpr BinaryOperator binary_operators[] = {
#define DEVO_BINARY_INFO(name, symbol, kind, opcode, hops_opcode)                                  \
    {symbol, OperatorKind::kind, isa::Opcode::opcode, isa::Opcode::hops_opcode},
    DEVO_BINARY_OPERATORS(DEVO_BINARY_INFO)
#undef DEVO_BINARY_INFO
};

constexpr const BinaryOperator& binary_operator(BinaryOp op) {
    return binary_operators[static_cast<int>(op)];
}

} // namespace devo::ast
