// FNV-1a, devo's one hash function: image checksums, genome source hashes, the agent's layout
// signature, world hashes, the emulated robot's trace digest and the C++ engine's cache keys.
// Freestanding and constexpr.
#pragma once

#include <stdint.h>

namespace devo::core {

template <typename Word, Word offset_basis, Word prime>
class Fnv1a {
  public:
    constexpr Fnv1a() = default;
    constexpr explicit Fnv1a(Word start) : value_(start) {}

    constexpr void add_byte(uint8_t byte) { value_ = (value_ ^ byte) * prime; }
    constexpr void add_bytes(const uint8_t* bytes, uint32_t size) {
        for (uint32_t i = 0; i < size; ++i) {
            add_byte(bytes[i]);
        }
    }
    // The `count` low bytes of `value`, least significant first (the same on every processor).
    constexpr void add_little_endian(uint64_t value, int count) {
        for (int i = 0; i < count; ++i) {
            add_byte(static_cast<uint8_t>(value >> (8 * i)));
        }
    }
    constexpr Word value() const { return value_; }

  private:
    Word value_ = offset_basis;
};

using Fnv1a32 = Fnv1a<uint32_t, 2166136261u, 16777619u>;
using Fnv1a64 = Fnv1a<uint64_t, 1469598103934665603ull, 1099511628211ull>;

} // namespace devo::core
