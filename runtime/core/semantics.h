// Genome operator semantics, defined once: the VM, the generated C++ and the JIT use these.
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

} // namespace devo::semantics
