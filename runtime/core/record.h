// Broadcast records: each broadcast slot is a bit field, LOW-relative, little-endian within the
// record (a gradient value stores 0 for UNDEFINED and value - LOW + 1 otherwise). Header-only
// so that the generated C++ reads a field with its layout folded to constants. Freestanding.
#pragma once

#include "runtime/core/isa.h"
#include "runtime/core/program.h"

#include <stdint.h>

namespace devo::core {

// Every record (a neighbour's, the agent's own) is ProgramLimits::broadcast_bytes long, so a
// field that starts at least 8 bytes before the end is read and written with one 8-byte
// little-endian access; the few others byte by byte.
namespace detail {
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "records are little-endian");
inline uint64_t load_le64(const uint8_t* p) {
    uint64_t v;
    __builtin_memcpy(&v, p, 8);
    return v;
}
inline void store_le64(uint8_t* p, uint64_t v) {
    __builtin_memcpy(p, &v, 8);
}
inline bool wide_access(uint16_t bit_offset) {
    return (bit_offset >> 3) + 8 <= ProgramLimits::broadcast_bytes;
}
} // namespace detail

// Copies the first `bytes` bytes of a record, rounded up to whole 8-byte words (both records
// are ProgramLimits::broadcast_bytes long, a multiple of 8).
inline void copy_record(uint8_t* to, const uint8_t* from, int bytes) {
    static_assert(ProgramLimits::broadcast_bytes % 8 == 0, "records are whole 8-byte words");
    for (int i = 0; i < bytes; i += 8) {
        detail::store_le64(to + i, detail::load_le64(from + i));
    }
}

// A field's layout decoded once, so that a loop over many records (a gradient read from every
// neighbour) does not decode it again per record. A field spans at most 5 bytes (a 32-bit field
// at a shift of up to 7).
struct FieldReader {
    uint16_t byte; // first byte of the field
    uint8_t shift; // bit within that byte
    uint8_t bytes; // bytes the field touches
    bool wide;     // read with one 8-byte access
    bool gradient; // raw 0 is UNDEFINED, raw r is r - 1 + low
    uint32_t mask; // of the field's width
    int32_t low;

    // Always inlined: the generated C++ calls read_field with constant layouts, which fold
    // to a load, a shift and a mask only when the whole of it is inlined.
    [[gnu::always_inline]] int32_t read(const uint8_t* record) const {
        const uint8_t* at = record + byte;
        uint64_t word = 0;
        if (wide) {
            word = detail::load_le64(at);
        } else {
            for (int i = 0; i < bytes; ++i) {
                word |= static_cast<uint64_t>(at[i]) << (8 * i);
            }
        }
        uint32_t raw = static_cast<uint32_t>(word >> shift) & mask;
        if (gradient) {
            return raw == 0 ? isa::undefined_value : static_cast<int32_t>(raw - 1) + low;
        }
        return static_cast<int32_t>(raw + static_cast<uint32_t>(low));
    }
};

[[gnu::always_inline]] inline FieldReader field_reader(uint16_t bit_offset, uint8_t bit_width,
                                                       int32_t low, bool gradient) {
    int shift = bit_offset & 7;
    return {static_cast<uint16_t>(bit_offset >> 3),
            static_cast<uint8_t>(shift),
            static_cast<uint8_t>((shift + bit_width + 7) >> 3),
            detail::wide_access(bit_offset),
            gradient,
            bit_width == 32 ? 0xFFFFFFFFu : (1u << bit_width) - 1,
            low};
}

[[gnu::always_inline]] inline int32_t read_field(const uint8_t* record, uint16_t bit_offset,
                                                 uint8_t bit_width, int32_t low, bool gradient) {
    return field_reader(bit_offset, bit_width, low, gradient).read(record);
}

inline void write_field(uint8_t* record, uint16_t bit_offset, uint8_t bit_width, int32_t low,
                        bool gradient, int32_t value) {
    uint32_t raw;
    if (gradient) {
        raw = value == isa::undefined_value ? 0 : static_cast<uint32_t>(value - low) + 1;
    } else {
        raw = static_cast<uint32_t>(value) - static_cast<uint32_t>(low);
    }
    int shift = bit_offset & 7;
    uint8_t* at = record + (bit_offset >> 3);
    int bytes = (shift + bit_width + 7) >> 3;
    uint64_t mask = (bit_width == 32 ? 0xFFFFFFFFull : (1ull << bit_width) - 1) << shift;
    uint64_t bits = (static_cast<uint64_t>(raw) << shift) & mask;
    if (detail::wide_access(bit_offset)) {
        detail::store_le64(at, (detail::load_le64(at) & ~mask) | bits);
        return;
    }
    for (int i = 0; i < bytes; ++i) {
        uint8_t byte_mask = static_cast<uint8_t>(mask >> (8 * i));
        at[i] = static_cast<uint8_t>((at[i] & ~byte_mask) | static_cast<uint8_t>(bits >> (8 * i)));
    }
}

} // namespace devo::core
