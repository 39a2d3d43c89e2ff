// Genome operator semantics, defined once: the VM and the generated C++ both use these.
// Integer arithmetic wraps (two's complement); x / 0 = x % 0 = 0; gradient values carry
// UNDEFINED (INT32_MIN) through arithmetic, and ordering comparisons with it are false.
#pragma once

#include "runtime/core/isa.h"

#include <stdint.h>

namespace devo::semantics {

using isa::undefined_value;

constexpr int32_t wrap(uint32_t bits) {
    return static_cast<int32_t>(bits);
}

constexpr int32_t add(int32_t a, int32_t b) {
    return wrap(static_cast<uint32_t>(a) + static_cast<uint32_t>(b));
}
constexpr int32_t sub(int32_t a, int32_t b) {
    return wrap(static_cast<uint32_t>(a) - static_cast<uint32_t>(b));
}
constexpr int32_t mul(int32_t a, int32_t b) {
    return wrap(static_cast<uint32_t>(a) * static_cast<uint32_t>(b));
}
constexpr int32_t neg(int32_t a) {
    return wrap(0u - static_cast<uint32_t>(a));
}
constexpr int32_t div(int32_t a, int32_t b) {
    if (b == 0) {
        return 0;
    }
    if (b == -1) {
        return neg(a); // INT32_MIN / -1 wraps to INT32_MIN
    }
    return a / b;
}
constexpr int32_t mod(int32_t a, int32_t b) {
    if (b == 0 || b == -1) {
        return 0;
    }
    return a % b;
}
constexpr int32_t abs(int32_t a) {
    return a < 0 ? neg(a) : a;
}
constexpr int32_t min(int32_t a, int32_t b) {
    return a < b ? a : b;
}
constexpr int32_t max(int32_t a, int32_t b) {
    return a > b ? a : b;
}

constexpr bool defined(int32_t a) {
    return a != undefined_value;
}

// Gradient-value arithmetic: UNDEFINED in, UNDEFINED out.
constexpr int32_t hops_add(int32_t a, int32_t b) {
    return defined(a) && defined(b) ? add(a, b) : undefined_value;
}
constexpr int32_t hops_sub(int32_t a, int32_t b) {
    return defined(a) && defined(b) ? sub(a, b) : undefined_value;
}
constexpr int32_t hops_mul(int32_t a, int32_t b) {
    return defined(a) && defined(b) ? mul(a, b) : undefined_value;
}
constexpr int32_t hops_div(int32_t a, int32_t b) {
    return defined(a) && defined(b) ? div(a, b) : undefined_value;
}
constexpr int32_t hops_mod(int32_t a, int32_t b) {
    return defined(a) && defined(b) ? mod(a, b) : undefined_value;
}
constexpr int32_t hops_neg(int32_t a) {
    return defined(a) ? neg(a) : undefined_value;
}
constexpr int32_t hops_abs(int32_t a) {
    return defined(a) ? abs(a) : undefined_value;
}
constexpr int32_t hops_min(int32_t a, int32_t b) {
    return defined(a) && defined(b) ? min(a, b) : undefined_value;
}
constexpr int32_t hops_max(int32_t a, int32_t b) {
    return defined(a) && defined(b) ? max(a, b) : undefined_value;
}

// Ordering with gradient values: false when either side is UNDEFINED.
constexpr bool hops_lt(int32_t a, int32_t b) {
    return defined(a) && defined(b) && a < b;
}
constexpr bool hops_le(int32_t a, int32_t b) {
    return defined(a) && defined(b) && a <= b;
}
constexpr bool hops_gt(int32_t a, int32_t b) {
    return defined(a) && defined(b) && a > b;
}
constexpr bool hops_ge(int32_t a, int32_t b) {
    return defined(a) && defined(b) && a >= b;
}

constexpr int32_t defined_or(int32_t a, int32_t fallback) {
    return defined(a) ? a : fallback;
}

// Storing into a slot clamps to its declared range; UNDEFINED stays UNDEFINED in gradients.
constexpr int32_t clamp(int32_t value, int32_t low, int32_t high) {
    return value < low ? low : value > high ? high : value;
}

// The operators as instructions: the one map from an arithmetic, comparison or test opcode to
// its meaning. The VM calls these with a constant opcode; the C++ back end emits calls to them.
constexpr int32_t binary(isa::Opcode op, int32_t a, int32_t b) {
    using O = isa::Opcode;
    switch (op) {
    case O::ADD:
        return add(a, b);
    case O::SUB:
        return sub(a, b);
    case O::MUL:
        return mul(a, b);
    case O::DIV:
        return div(a, b);
    case O::MOD:
        return mod(a, b);
    case O::MIN:
        return min(a, b);
    case O::MAX:
        return max(a, b);
    case O::HADD:
        return hops_add(a, b);
    case O::HSUB:
        return hops_sub(a, b);
    case O::HMUL:
        return hops_mul(a, b);
    case O::HDIV:
        return hops_div(a, b);
    case O::HMOD:
        return hops_mod(a, b);
    case O::HMIN:
        return hops_min(a, b);
    case O::HMAX:
        return hops_max(a, b);
    case O::EQ:
        return a == b;
    case O::NE:
        return a != b;
    case O::LT:
        return a < b;
    case O::LE:
        return a <= b;
    case O::GT:
        return a > b;
    case O::GE:
        return a >= b;
    case O::HLT:
        return hops_lt(a, b);
    case O::HLE:
        return hops_le(a, b);
    case O::HGT:
        return hops_gt(a, b);
    case O::HGE:
        return hops_ge(a, b);
    case O::DEFINED_OR:
        return defined_or(a, b);
    default:
        return 0;
    }
}

constexpr int32_t unary(isa::Opcode op, int32_t a) {
    using O = isa::Opcode;
    switch (op) {
    case O::NEG:
        return neg(a);
    case O::ABS:
        return abs(a);
    case O::HNEG:
        return hops_neg(a);
    case O::HABS:
        return hops_abs(a);
    case O::NOT:
        return a == 0;
    case O::DEFINED:
        return defined(a);
    default:
        return 0;
    }
}

} // namespace devo::semantics
