// Integer geometry for the agent core: angles as 1/65536 turn, vectors in thousandths, sine,
// cosine and atan2 by CORDIC. No floating point, so every platform computes the same motion.
#pragma once

#include <stdint.h>

namespace devo::fixed {

// 65536 binary angle units (bau) per turn; int32 so sums do not wrap early.
inline constexpr int32_t full_turn = 65536;
inline constexpr int32_t half_turn = 32768;

// Wraps an angle into [-half_turn, half_turn).
constexpr int32_t wrap_angle(int32_t angle) {
    int32_t a = angle & (full_turn - 1);
    return a >= half_turn ? a - full_turn : a;
}

constexpr int32_t degrees_to_bau(int32_t degrees) {
    return degrees * full_turn / 360;
}

// Rounded to the nearest whole degree, in -180..180.
constexpr int32_t bau_to_degrees(int32_t angle) {
    int32_t a = wrap_angle(angle);
    return a >= 0 ? (a * 360 + half_turn) / full_turn : -((-a * 360 + half_turn) / full_turn);
}

namespace detail {
// atan(2^-i) in bau.
inline constexpr int32_t cordic_angles[16] = {8192, 4836, 2555, 1297, 651, 326, 163, 81,
                                              41,   20,   10,   5,    3,   1,   1,   0};
inline constexpr int32_t cordic_gain_q16 = 39797; // prod 1/sqrt(1 + 2^-2i), Q16
} // namespace detail

struct Vector {
    int32_t x;
    int32_t y;
};

// The unit vector at `angle`, scaled by `length` (|length| < 2^24).
constexpr Vector polar(int32_t angle, int32_t length) {
    int32_t a = wrap_angle(angle);
    bool flip = false;
    if (a > half_turn / 2) { // rotate into [-90, 90] degrees
        a -= half_turn;
        flip = true;
    } else if (a < -half_turn / 2) {
        a += half_turn;
        flip = true;
    }
    // 16 extra fraction bits keep the shifts of small vectors exact enough.
    int64_t x = static_cast<int64_t>(length) * detail::cordic_gain_q16;
    int64_t y = 0;
    for (int i = 0; i < 15; ++i) {
        int64_t dx = y >> i;
        int64_t dy = x >> i;
        if (a >= 0) {
            x -= dx;
            y += dy;
            a -= detail::cordic_angles[i];
        } else {
            x += dx;
            y -= dy;
            a += detail::cordic_angles[i];
        }
    }
    if (flip) {
        x = -x;
        y = -y;
    }
    return {static_cast<int32_t>((x + (1 << 15)) >> 16),
            static_cast<int32_t>((y + (1 << 15)) >> 16)};
}

namespace detail {
// sin over a quarter turn in 256 steps, Q15, computed at compile time by the CORDIC above:
// a table lookup per spring instead of 15 iterations, and the same numbers everywhere. Entry
// 257 repeats entry 256, so that interpolating at the quarter turn itself needs no test.
struct SineTable {
    int16_t q15[258];
};
constexpr SineTable make_sine_table() {
    SineTable table{};
    for (int i = 0; i <= 256; ++i) {
        Vector v = polar(i * (full_turn / 4) / 256, 32767);
        table.q15[i] = static_cast<int16_t>(v.y);
    }
    table.q15[257] = table.q15[256];
    return table;
}
inline constexpr SineTable sine_table = make_sine_table();
constexpr bool never_falls(const SineTable& table) {
    for (int i = 0; i + 1 < 258; ++i) {
        if (table.q15[i + 1] < table.q15[i]) {
            return false;
        }
    }
    return true;
}
// So the interpolation below never scales a negative step, and a shift divides exactly as / 64.
static_assert(never_falls(sine_table), "sin rises through the quarter turn");

// sin over the first quarter turn (`within` in 0..0x4000), Q15, linearly interpolated.
constexpr int32_t quarter_sine_q15(int32_t within) {
    int32_t index = within >> 6;
    int32_t fraction = within & 63;
    int32_t low = sine_table.q15[index];
    int32_t high = sine_table.q15[index + 1];
    return low + (((high - low) * fraction + 32) >> 6);
}

struct SineCosine {
    int32_t sine;
    int32_t cosine;
};

// sin(angle) and cos(angle) = sin(angle + quarter turn) in Q15. Both come from the quarter
// turn: within a quadrant one reads the table at `within` and the other at its complement.
constexpr SineCosine sine_cosine_q15(int32_t angle) {
    int32_t a = angle & (full_turn - 1);
    int32_t quadrant = a >> 14;
    int32_t within = a & 0x3FFF;
    int32_t up = quarter_sine_q15(within);            // rising through the quadrant
    int32_t down = quarter_sine_q15(0x4000 - within); // falling
    // Swapped in odd quadrants by a mask, not a branch: the quadrant is data (a neighbour's
    // bearing), and a mispredicted branch per spring costs more than the select.
    int32_t odd = -(quadrant & 1);
    int32_t swap = (up ^ down) & odd;
    int32_t sine = up ^ swap;
    int32_t cosine = down ^ swap;
    return {quadrant >= 2 ? -sine : sine, quadrant == 1 || quadrant == 2 ? -cosine : cosine};
}
} // namespace detail

// The vector of `length` at `angle` by table (|length| < 2^16 keeps it exact in 32 bits).
constexpr Vector polar_fast(int32_t angle, int32_t length) {
    detail::SineCosine sc = detail::sine_cosine_q15(angle);
    int64_t x = static_cast<int64_t>(length) * sc.cosine;
    int64_t y = static_cast<int64_t>(length) * sc.sine;
    return {static_cast<int32_t>((x + (1 << 14)) >> 15),
            static_cast<int32_t>((y + (1 << 14)) >> 15)};
}

struct Polar {
    int32_t angle;  // bau
    int32_t length; // same unit as the vector
};

// The angle and length of (x, y) (|x|, |y| < 2^28).
constexpr Polar to_polar(int32_t vx, int32_t vy) {
    if (vx == 0 && vy == 0) {
        return {0, 0};
    }
    int64_t x = static_cast<int64_t>(vx) << 16; // extra fraction bits, as in polar()
    int64_t y = static_cast<int64_t>(vy) << 16;
    int32_t angle = 0;
    if (x < 0) { // rotate by 180 degrees into the right half-plane
        x = -x;
        y = -y;
        angle = half_turn;
    }
    // Unrolled on the host (constant shifts and angles); the robot keeps the loop for flash.
#ifndef DEVO_TARGET_PSISWARM
#pragma GCC unroll 15
#endif
    for (int i = 0; i < 15; ++i) {
        // Rotate toward y = 0: clockwise while y > 0. Branch-free, since the direction is data
        // and a mispredicted branch per round costs more than the round: a mask m (-1 when
        // y <= 0; |y| < 2^62, so y - 1 cannot wrap) negates the steps, (d ^ m) - m being -d
        // where m is -1 and d where it is 0.
        int64_t m = (y - 1) >> 63;
        int32_t m32 = static_cast<int32_t>(m);
        int64_t dx = ((y >> i) ^ m) - m;
        int64_t dy = ((x >> i) ^ m) - m;
        x += dx;
        y -= dy;
        angle += (detail::cordic_angles[i] ^ m32) - m32;
    }
    int64_t length = ((x >> 16) * detail::cordic_gain_q16 + (int64_t{1} << 15)) >> 16;
    return {wrap_angle(angle), static_cast<int32_t>(length)};
}

#ifndef DEVO_TARGET_PSISWARM
// to_polar of `count` vectors at once: out[k] = to_polar(in[k].x, in[k].y), the same numbers. The
// rounds of one conversion wait on each other (each turns by the sign the last one left), so a
// world that converts thousands of springs' pulls does them side by side, sixteen to a group
// (two AVX-512 registers of 64-bit lanes where the processor has them, whose rounds overlap).
// Host only.
inline void to_polar_each(const Vector* in, Polar* out, int count) {
    constexpr int group = 16;
    typedef int64_t Lanes __attribute__((vector_size(group * sizeof(int64_t))));
    int k = 0;
    for (; k + group <= count; k += group) {
        Lanes vx, vy;
        for (int lane = 0; lane < group; ++lane) {
            vx[lane] = in[k + lane].x;
            vy[lane] = in[k + lane].y;
        }
        const Lanes zero = (vx == 0) & (vy == 0); // -1 where the vector is (0, 0)
        Lanes px = vx << 16;
        Lanes py = vy << 16;
        const Lanes left = px >> 63; // -1 where x < 0: rotated by half a turn
        px = (px ^ left) - left;
        py = (py ^ left) - left;
        Lanes angle = left & half_turn;
#pragma GCC unroll 15
        for (int i = 0; i < 15; ++i) {
            const Lanes m = (py - 1) >> 63;
            const Lanes dx = ((py >> i) ^ m) - m;
            const Lanes dy = ((px >> i) ^ m) - m;
            px += dx;
            py -= dy;
            angle += (int64_t{detail::cordic_angles[i]} ^ m) - m;
        }
        const Lanes length = ((px >> 16) * detail::cordic_gain_q16 + (int64_t{1} << 15)) >> 16;
        angle = ~zero & ((((angle & (full_turn - 1)) ^ half_turn) - half_turn)); // wrap_angle
        for (int lane = 0; lane < group; ++lane) {
            out[k + lane] = {static_cast<int32_t>(angle[lane]), static_cast<int32_t>(length[lane])};
        }
    }
    for (; k < count; ++k) {
        out[k] = to_polar(in[k].x, in[k].y);
    }
}
#endif

// n / d, truncated toward zero, for |n| < 2^31 and d in 1..small_divisors. On the host a multiply
// and a shift, since an integer division is the slowest instruction of an agent's step there:
// with 2^l >= d, S = 31 + l and m = ceil(2^S / d), floor(|n| * m / 2^S) = floor(|n| / d)
// (Granlund and Montgomery 1994, theorem 4.2), and |n| * m < 2^31 * (2^32 + 1) fits in 64
// bits. The robot divides (the Cortex-M3 has a hardware divider) and carries no table.
inline constexpr int small_divisors = 64;
#ifndef DEVO_TARGET_PSISWARM
namespace detail {
struct Reciprocals {
    uint64_t multiplier[small_divisors + 1];
    uint8_t shift[small_divisors + 1];
};
constexpr Reciprocals make_reciprocals() {
    Reciprocals r{};
    for (int d = 1; d <= small_divisors; ++d) {
        int l = 0;
        while ((1 << l) < d) {
            ++l;
        }
        r.shift[d] = static_cast<uint8_t>(31 + l);
        r.multiplier[d] =
            ((uint64_t{1} << (31 + l)) + static_cast<uint64_t>(d) - 1) / static_cast<uint64_t>(d);
    }
    return r;
}
inline constexpr Reciprocals reciprocals = make_reciprocals();
} // namespace detail

constexpr int32_t divide_small(int32_t n, int32_t d) {
    uint64_t magnitude =
        n < 0 ? uint64_t{0} - static_cast<uint64_t>(int64_t{n}) : static_cast<uint64_t>(n);
    auto q = static_cast<int32_t>(magnitude * detail::reciprocals.multiplier[d] >>
                                  detail::reciprocals.shift[d]);
    return n < 0 ? -q : q;
}
#else
constexpr int32_t divide_small(int32_t n, int32_t d) {
    return n / d;
}
#endif

} // namespace devo::fixed
