// Numbers drawn from a generator's raw 64-bit words, so that a seed gives the same run with any
// standard library: std::mt19937_64's words are fixed by the standard, but the algorithms of
// std::uniform_real_distribution and the other distributions are not.
#pragma once

#include <random>

namespace devo::sim {

// A double in [0, 1) from the top 53 bits of one word: exact, a multiple of 2^-53.
inline double unit_interval(std::mt19937_64& words) {
    return static_cast<double>(words() >> 11) * 0x1.0p-53;
}

} // namespace devo::sim
