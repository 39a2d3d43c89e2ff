// What the compiler may call in a -nostdlib link of the freestanding core: the memory
// functions GCC emits for struct copies and zeroing, and the pure-virtual trap. Our own code,
// kept simple (byte loops): the core copies small records, not bulk data. This file is built
// with -fno-builtin -fno-tree-loop-distribute-patterns so that GCC cannot turn these loops
// back into calls to themselves.
#include <stddef.h>
#include <stdint.h>

namespace {
// Word copies through a type that may alias anything the caller copies.
typedef uint32_t __attribute__((may_alias)) Word;
} // namespace

extern "C" {

void* memcpy(void* destination, const void* source, size_t n) {
    auto* d = static_cast<unsigned char*>(destination);
    const auto* s = static_cast<const unsigned char*>(source);
    if (((reinterpret_cast<uintptr_t>(d) | reinterpret_cast<uintptr_t>(s)) & 3u) == 0) {
        for (; n >= 4; n -= 4, d += 4, s += 4) {
            *reinterpret_cast<Word*>(d) = *reinterpret_cast<const Word*>(s);
        }
    }
    while (n-- != 0) {
        *d++ = *s++;
    }
    return destination;
}

void* memmove(void* destination, const void* source, size_t n) {
    auto* d = static_cast<unsigned char*>(destination);
    const auto* s = static_cast<const unsigned char*>(source);
    if (d <= s || d >= s + n) {
        while (n-- != 0) {
            *d++ = *s++;
        }
    } else {
        while (n-- != 0) {
            d[n] = s[n];
        }
    }
    return destination;
}

void* memset(void* destination, int value, size_t n) {
    auto* d = static_cast<unsigned char*>(destination);
    const auto byte = static_cast<unsigned char>(value);
    if ((reinterpret_cast<uintptr_t>(d) & 3u) == 0) {
        const uint32_t word = byte * 0x01010101u;
        for (; n >= 4; n -= 4, d += 4) {
            *reinterpret_cast<Word*>(d) = word;
        }
    }
    while (n-- != 0) {
        *d++ = byte;
    }
    return destination;
}

// A call through a vtable slot of an abstract class (GenomeCode::call): cannot happen in a
// correct program; stop here rather than jump to nowhere.
void __cxa_pure_virtual() {
    for (;;) {
    }
}

} // extern "C"
