// spring_sum_lanes (spring_lanes.h): the springs' sum in AVX-512 lanes, on hosts that have them.
#include "runtime/core/spring_lanes.h"

#if DEVO_SPRING_LANES
#include <immintrin.h>
#include <stddef.h>

namespace devo::core {

namespace {
// Word i of the sine table in each 16-bit lane of `index` (0..257), from registers: four
// two-register permutations cover entries 0..255, and 256 and 257 are the same value.
struct SineRegisters {
    __m512i words[8]; // entries 32 r .. 32 r + 31 in words[r]
    __m512i last;     // entry 256 in every lane
};
SineRegisters sine_registers(int offset) {
    SineRegisters r;
    const int16_t* table = fixed::detail::sine_table.q15 + offset;
    for (int k = 0; k < 8; ++k) {
        r.words[k] = _mm512_loadu_si512(table + 32 * k);
    }
    r.last = _mm512_set1_epi16(fixed::detail::sine_table.q15[256]);
    return r;
}
__m512i sine_words(const SineRegisters& r, __m512i index) {
    const __m512i from0 = _mm512_permutex2var_epi16(r.words[0], index, r.words[1]);
    const __m512i from1 = _mm512_permutex2var_epi16(r.words[2], index, r.words[3]);
    const __m512i from2 = _mm512_permutex2var_epi16(r.words[4], index, r.words[5]);
    const __m512i from3 = _mm512_permutex2var_epi16(r.words[6], index, r.words[7]);
    const __mmask32 odd_block = _mm512_test_epi16_mask(index, _mm512_set1_epi16(64));
    const __mmask32 high_half = _mm512_test_epi16_mask(index, _mm512_set1_epi16(128));
    const __mmask32 past = _mm512_cmpge_epu16_mask(index, _mm512_set1_epi16(256));
    const __m512i low = _mm512_mask_blend_epi16(odd_block, from0, from1);
    const __m512i high = _mm512_mask_blend_epi16(odd_block, from2, from3);
    return _mm512_mask_blend_epi16(past, _mm512_mask_blend_epi16(high_half, low, high), r.last);
}
} // namespace

// Per lane the operations of spring_sum and polar_fast, a mask for each branch. The table's
// entries come from three registers by permutations, the classes' springs from two, and the
// sine table's (and the next entry's, for the interpolation) from eight each (sine_words).
// k * stretch / 1000 is taken in doubles: |k * stretch| < 2^40 is exact in one, and the
// quotient, below 2^30, rounds to within 2^-23 of itself, while a quotient that is not a whole
// number lies at least 1/1000 from one: truncating the double truncates the quotient.
// (GCC 12's intrinsics leave the unused merge operand of their masked forms undefined, and
// warn that it is: GCC bug 105593.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
SpringSum spring_sum_lanes(const NeighbourEntry* table, int count, const SpringConstants* springs,
                           uint32_t classes) {
    static_assert(sizeof(NeighbourEntry) == 12 && offsetof(NeighbourEntry, neighbour_class) == 2 &&
                      offsetof(NeighbourEntry, angle) == 4 &&
                      offsetof(NeighbourEntry, distance) == 8,
                  "an entry is three 32-bit words: id and class, bearing, distance");
    static_assert(CoreLimits::neighbours <= 16 && ProgramLimits::classes == 16 &&
                      sizeof(SpringConstants) == 8,
                  "one register of 32-bit lanes holds a table's field, two the springs");
    const __m512i zero = _mm512_setzero_si512();
    // The table's words 0..47, as far as it goes.
    const int words = 3 * count;
    const auto* base = reinterpret_cast<const int32_t*>(table);
    auto first = [](int n) {
        return static_cast<__mmask16>(n <= 0 ? 0 : n >= 16 ? 0xFFFF : (1u << n) - 1);
    };
    const __m512i w0 = _mm512_maskz_loadu_epi32(first(words), base);
    const __m512i w1 = _mm512_maskz_loadu_epi32(first(words - 16), base + 16);
    const __m512i w2 = _mm512_maskz_loadu_epi32(first(words - 32), base + 32);
    const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512i third = _mm512_mullo_epi32(lane, _mm512_set1_epi32(3));
    // Word 3 n + k of the table in lane n (the words past 31 from the third register).
    auto field = [&](int k) {
        const __m512i at = _mm512_add_epi32(third, _mm512_set1_epi32(k));
        const __m512i low = _mm512_permutex2var_epi32(w0, at, w1);
        const __m512i high = _mm512_permutexvar_epi32(at, w2); // at - 32, modulo 16
        return _mm512_mask_blend_epi32(_mm512_cmpge_epi32_mask(at, _mm512_set1_epi32(32)), low,
                                       high);
    };
    const __mmask16 present = first(count);
    const __m512i head = field(0);
    const __m512i angle = field(1);
    const __m512i distance = field(2);
    const __m512i cls = _mm512_and_si512(_mm512_srli_epi32(head, 16), _mm512_set1_epi32(0xFF));
    const __mmask16 spring =
        present & _mm512_cmplt_epu32_mask(cls, _mm512_set1_epi32(ProgramLimits::classes)) &
        _mm512_test_epi32_mask(_mm512_srlv_epi32(_mm512_set1_epi32(static_cast<int>(classes)), cls),
                               _mm512_set1_epi32(1));
    const __m512i low_springs = _mm512_loadu_si512(springs);
    const __m512i high_springs = _mm512_loadu_si512(springs + 8);
    const __m512i constant = _mm512_slli_epi32(cls, 1); // class c's stiffness at word 2c
    const __m512i k = _mm512_permutex2var_epi32(low_springs, constant, high_springs);
    const __m512i length = _mm512_permutex2var_epi32(
        low_springs, _mm512_add_epi32(constant, _mm512_set1_epi32(1)), high_springs);
    // The force, in two halves of 64-bit lanes.
    const __m512i limit = _mm512_set1_epi64(largest_spring_force);
    const __m512i minus_limit = _mm512_set1_epi64(-largest_spring_force);
    auto force_of = [&](__m256i k32, __m256i length32, __m256i distance32) {
        const __m512i raw =
            _mm512_sub_epi64(_mm512_cvtepi32_epi64(distance32), _mm512_cvtepi32_epi64(length32));
        const __m512i stretch = _mm512_max_epi64(_mm512_min_epi64(raw, limit), minus_limit);
        const __m512i product = _mm512_mullo_epi64(stretch, _mm512_cvtepi32_epi64(k32));
        const __m512i quotient =
            _mm512_cvttpd_epi64(_mm512_div_pd(_mm512_cvtepi64_pd(product), _mm512_set1_pd(1000.0)));
        return _mm512_max_epi64(_mm512_min_epi64(quotient, limit), minus_limit);
    };
    const __m512i force_low = force_of(_mm512_castsi512_si256(k), _mm512_castsi512_si256(length),
                                       _mm512_castsi512_si256(distance));
    const __m512i force_high =
        force_of(_mm512_extracti64x4_epi64(k, 1), _mm512_extracti64x4_epi64(length, 1),
                 _mm512_extracti64x4_epi64(distance, 1));
    // fixed::detail::sine_cosine_q15: the entries at `within` (up) and at its complement
    // (down), and the next ones, in the 16-bit lanes of one register each (up in the low half).
    const __m512i a = _mm512_and_si512(angle, _mm512_set1_epi32(fixed::full_turn - 1));
    const __m512i quadrant = _mm512_srli_epi32(a, 14);
    const __m512i within = _mm512_and_si512(a, _mm512_set1_epi32(0x3FFF));
    const __m512i complement = _mm512_sub_epi32(_mm512_set1_epi32(0x4000), within);
    const __m512i index = _mm512_inserti64x4(
        _mm512_castsi256_si512(_mm512_cvtepi32_epi16(_mm512_srli_epi32(within, 6))),
        _mm512_cvtepi32_epi16(_mm512_srli_epi32(complement, 6)), 1);
    static const SineRegisters entries = sine_registers(0);
    static const SineRegisters next = sine_registers(1);
    const __m512i lows = sine_words(entries, index);
    const __m512i highs = sine_words(next, index);
    // An entry and the next (one half of `lows` and `highs`), interpolated at `at`.
    auto interpolate = [&](__m256i low16, __m256i high16, __m512i at) {
        const __m512i low = _mm512_cvtepi16_epi32(low16);
        const __m512i high = _mm512_cvtepi16_epi32(high16);
        const __m512i step = _mm512_mullo_epi32(_mm512_sub_epi32(high, low),
                                                _mm512_and_si512(at, _mm512_set1_epi32(63)));
        return _mm512_add_epi32(
            low, _mm512_srai_epi32(_mm512_add_epi32(step, _mm512_set1_epi32(32)), 6));
    };
    const __m512i up =
        interpolate(_mm512_castsi512_si256(lows), _mm512_castsi512_si256(highs), within);
    const __m512i down = interpolate(_mm512_extracti64x4_epi64(lows, 1),
                                     _mm512_extracti64x4_epi64(highs, 1), complement);
    const __mmask16 odd = _mm512_test_epi32_mask(quadrant, _mm512_set1_epi32(1));
    __m512i sine = _mm512_mask_blend_epi32(odd, up, down);
    __m512i cosine = _mm512_mask_blend_epi32(odd, down, up);
    const __mmask16 sine_negative = _mm512_cmpge_epu32_mask(quadrant, _mm512_set1_epi32(2));
    const __mmask16 cosine_negative = _mm512_cmpeq_epi32_mask(quadrant, _mm512_set1_epi32(1)) |
                                      _mm512_cmpeq_epi32_mask(quadrant, _mm512_set1_epi32(2));
    sine = _mm512_mask_sub_epi32(sine, sine_negative, zero, sine);
    cosine = _mm512_mask_sub_epi32(cosine, cosine_negative, zero, cosine);
    // fixed::polar_fast, summed over the lanes with a spring.
    const __m512i half = _mm512_set1_epi64(1 << 14);
    auto component = [&](__m512i force, __m256i unit, __mmask8 with_spring) {
        const __m512i product = _mm512_mul_epi32(force, _mm512_cvtepi32_epi64(unit));
        return _mm512_maskz_srai_epi64(with_spring, _mm512_add_epi64(product, half), 15);
    };
    const auto spring_low = static_cast<__mmask8>(spring);
    const auto spring_high = static_cast<__mmask8>(spring >> 8);
    const __m512i x =
        _mm512_add_epi64(component(force_low, _mm512_castsi512_si256(cosine), spring_low),
                         component(force_high, _mm512_extracti64x4_epi64(cosine, 1), spring_high));
    const __m512i y =
        _mm512_add_epi64(component(force_low, _mm512_castsi512_si256(sine), spring_low),
                         component(force_high, _mm512_extracti64x4_epi64(sine, 1), spring_high));
    return {static_cast<int32_t>(_mm512_reduce_add_epi64(x)),
            static_cast<int32_t>(_mm512_reduce_add_epi64(y)), __builtin_popcount(spring)};
}
#pragma GCC diagnostic pop

} // namespace devo::core
#endif
