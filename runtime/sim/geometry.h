// The simulator's geometry in doubles: angles, their wrapping and rounding to the agent
// core's units (bau, thousandths), and the direction and length of an edge between two robots,
// one at a time or two at a time. Header-only, so that the world's loops inline it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace devo::sim::geometry {

inline constexpr double two_pi = 6.283185307179586;

// An angle in radians brought to [-pi, pi).
inline double wrap(double angle) {
    if (angle >= -two_pi / 2 && angle < two_pi / 2) {
        return angle; // the common case: no division
    }
    angle = std::fmod(angle, two_pi);
    if (angle >= two_pi / 2) {
        angle -= two_pi;
    } else if (angle < -two_pi / 2) {
        angle += two_pi;
    }
    return angle;
}

// atan2 to about 2e-8 radians (a bau is 9.6e-5), several times faster than libm's: the octant
// reduction brings the argument to |t| <= tan(pi/8), where atan's series to t^15 suffices.
inline double fast_atan2(double y, double x) {
    double ax = std::abs(x), ay = std::abs(y);
    double big = ax > ay ? ax : ay;
    double small = ax > ay ? ay : ax;
    if (big == 0) {
        return 0;
    }
    // atan(small / big) in 0..pi/4; above tan(pi/8) as pi/4 + atan((small - big) / (small + big)).
    constexpr double tan_pi_8 = 0.41421356237309503;
    bool upper = small > tan_pi_8 * big;
    double z = upper ? (small - big) / (small + big) : small / big;
    double z2 = z * z;
    double series =
        z * (1 + z2 * (-1.0 / 3 +
                       z2 * (1.0 / 5 +
                             z2 * (-1.0 / 7 +
                                   z2 * (1.0 / 9 +
                                         z2 * (-1.0 / 11 + z2 * (1.0 / 13 + z2 * (-1.0 / 15))))))));
    double angle = (upper ? two_pi / 8 : 0) + series;
    if (ay > ax) {
        angle = two_pi / 4 - angle;
    }
    if (x < 0) {
        angle = two_pi / 2 - angle;
    }
    return y < 0 ? -angle : angle;
}

// sin and cos of a turn of at most half a radian (a robot's turn in one step) by their series,
// to t^13 and t^14: the first term left out is below half an ulp of the result. Larger turns
// (a robot model that turns faster) take libm's.
struct SineCosine {
    double sin;
    double cos;
};
// The two series, for a double or for several (geometry::Doubles, below): Horner's rule in
// t^2, with the factorials' reciprocals folded at compile time.
template <typename T>
inline T sine_series(T t) {
    const T t2 = t * t;
    return t +
           t * t2 *
               (-1.0 / 6 +
                t2 * (1.0 / 120 +
                      t2 * (-1.0 / 5040 + t2 * (1.0 / 362880 + t2 * (-1.0 / 39916800 +
                                                                     t2 * (1.0 / 6227020800.0))))));
}
template <typename T>
inline T cosine_series(T t) {
    const T t2 = t * t;
    return 1 + t2 * (-1.0 / 2 +
                     t2 * (1.0 / 24 +
                           t2 * (-1.0 / 720 +
                                 t2 * (1.0 / 40320 + t2 * (-1.0 / 3628800 +
                                                           t2 * (1.0 / 479001600 +
                                                                 t2 * (-1.0 / 87178291200.0)))))));
}
inline SineCosine turn_sin_cos(double t) {
    if (!(std::abs(t) <= 0.5)) {
        return {std::sin(t), std::cos(t)};
    }
    return {sine_series(t), cosine_series(t)};
}

// Rounds to the nearest integer, halves away from zero (as std::lround), without the libm call,
// and without a branch: a heading's or a bearing's sign is data, and a mispredicted branch per
// robot costs more than the rounding. (value + -0.5 is value - 0.5, bit for bit; -0.0 and
// +0.0 both round to 0.)
inline std::int32_t round_to_int(double value) {
    return static_cast<std::int32_t>(value + std::copysign(0.5, value));
}

// Radians to bau (1/65536 turn), and back.
inline std::int32_t to_bau(double radians) {
    return round_to_int(wrap(radians) / two_pi * 65536.0);
}

inline double from_bau(std::int32_t bau) {
    return bau / 65536.0 * two_pi;
}

struct Point {
    double x;
    double y;
};

// An edge's direction in bau, from its first end, and its length in thousandths, from the
// vector (dx, dy) between its ends.
struct Edge {
    std::int32_t angle;
    std::int32_t distance;
};
inline Edge edge(double dx, double dy) {
    return {to_bau(fast_atan2(dy, dx)), round_to_int(std::sqrt(dx * dx + dy * dy) * 1000.0)};
}

// ---- Several at a time (one SSE2 register of two, or one AVX register of four where the
// build has AVX), with GCC's vector extensions: per lane these are the very IEEE operations of
// the scalar code above (the same operands in the same order, and a selection for each branch),
// so every bit is the scalar code's, whatever the width.
#if defined(__AVX512F__)
constexpr int lanes = 8;
#elif defined(__AVX__)
constexpr int lanes = 4;
#else
constexpr int lanes = 2;
#endif
using Doubles = double __attribute__((vector_size(8 * lanes)));
using Masks = long long __attribute__((vector_size(8 * lanes)));
using Ints = std::int32_t __attribute__((vector_size(4 * lanes)));

// A vector (of doubles, or masks) built whole from f(0), f(1), ..: in registers, not lane by
// lane through memory (a vector loaded right after its lanes were stored one at a time waits
// for every store).
template <typename Vector, typename F, std::size_t... Lane>
inline Vector build(F&& f, std::index_sequence<Lane...>) {
    return Vector{f(Lane)...};
}
template <typename Vector = Doubles, typename F>
inline Vector build(F&& f) {
    return build<Vector>(f, std::make_index_sequence<lanes>{});
}

inline Doubles splat(double v) {
    return build([v](std::size_t) { return v; });
}

// Whether any lane of a mask is set.
inline bool any(Masks m) {
    long long all = 0;
    for (int k = 0; k < lanes; ++k) {
        all |= m[k];
    }
    return all != 0;
}

inline Doubles absolute(Doubles v) {
    return reinterpret_cast<Doubles>(reinterpret_cast<Masks>(v) &
                                     ~reinterpret_cast<Masks>(splat(-0.0)));
}

inline Doubles fast_atan2(Doubles y, Doubles x) {
    const Doubles ax = absolute(x), ay = absolute(y);
    const Masks x_larger = ax > ay;
    const Doubles big = x_larger ? ax : ay;
    const Doubles small = x_larger ? ay : ax;
    constexpr double tan_pi_8 = 0.41421356237309503;
    const Masks upper = small > splat(tan_pi_8) * big;
    const Doubles z = (upper ? small - big : small) / (upper ? small + big : big);
    const Doubles z2 = z * z;
    const Doubles series =
        z * (1 + z2 * (-1.0 / 3 +
                       z2 * (1.0 / 5 +
                             z2 * (-1.0 / 7 +
                                   z2 * (1.0 / 9 +
                                         z2 * (-1.0 / 11 + z2 * (1.0 / 13 + z2 * (-1.0 / 15))))))));
    Doubles angle = (upper ? splat(two_pi / 8) : splat(0)) + series;
    angle = ay > ax ? splat(two_pi / 4) - angle : angle;
    angle = x < 0 ? splat(two_pi / 2) - angle : angle;
    angle = y < 0 ? -angle : angle;
    return big == 0 ? splat(0) : angle;
}

inline Ints round_to_int(Doubles value) {
    return __builtin_convertvector(value < 0 ? value - 0.5 : value + 0.5, Ints);
}

struct SinesCosines {
    Doubles sin;
    Doubles cos;
};
// turn_sin_cos of turns of at most half a radian, bit for bit.
inline SinesCosines turn_sin_cos(Doubles t) {
    return {sine_series(t), cosine_series(t)};
}

// edge() of two vectors at once: out[k] = edge(dx[k], dy[k]), bit for bit.
inline void edges(Doubles dx, Doubles dy, Edge out[lanes]) {
    const Doubles angle = fast_atan2(dy, dx);
    const Masks within = (angle >= -two_pi / 2) & (angle < two_pi / 2);
    const Doubles squared = dx * dx + dy * dy;
    const Doubles length = build([&](std::size_t k) { return std::sqrt(squared[k]); });
    const Ints bau = round_to_int(angle / two_pi * 65536.0);
    const Ints thousandths = round_to_int(length * 1000.0);
    for (int k = 0; k < lanes; ++k) {
        // An angle that needs wrapping (only +pi: dy zero, dx negative) takes the scalar code.
        out[k] = within[k] != 0 ? Edge{bau[k], thousandths[k]} : edge(dx[k], dy[k]);
    }
}

} // namespace devo::sim::geometry
