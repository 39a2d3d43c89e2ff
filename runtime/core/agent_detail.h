// What the agent core's step (agent.cpp) shares with the host's memos (agent_memo.cpp): the
// unclassified mark, a walk over a program's instructions, prefetching and slot copies.
#pragma once

#include "runtime/core/agent.h"

namespace devo::core::detail {

// The class of a neighbour that no class's condition holds for (or that is not yet classified).
constexpr uint8_t no_class = 0xFF;

// Calls visit(op, code + pc) for each instruction of each function of a verified program.
template <typename Visit>
inline void for_each_instruction(const Program& p, Visit&& visit) {
    for (int f = 0; f < p.function_count; ++f) {
        const FunctionInfo& info = p.functions[f];
        const uint8_t* code = p.code + info.code_offset;
        for (uint32_t pc = 0; pc < info.code_bytes;) {
            auto op = static_cast<isa::Opcode>(code[pc]);
            visit(op, code + pc);
            pc += 1 + static_cast<uint32_t>(isa::operand_bytes(isa::info(op).format));
        }
    }
}

// Asks the cache for every 64-byte line that [start, start + bytes) touches.
inline void prefetch_lines(const void* start, int bytes) {
    const char* first = static_cast<const char*>(start);
    const char* last = first + bytes - 1;
    for (const char* at = first; at <= last; at += 64) {
        __builtin_prefetch(at);
    }
    if (bytes > 0) {
        __builtin_prefetch(last);
    }
}

// Slots compared and copied (the publish cache, a step at rest's state) (a few dozen bytes: inline
// loops, two slots at a time, not library calls).
inline bool same_slots(const int32_t* a, const int32_t* b, int count) {
    uint64_t diff = count % 2 == 0 ? 0 : static_cast<uint32_t>(a[count - 1] ^ b[count - 1]);
    for (int s = 0; s + 1 < count; s += 2) {
        uint64_t x;
        uint64_t y;
        __builtin_memcpy(&x, a + s, 8);
        __builtin_memcpy(&y, b + s, 8);
        diff |= x ^ y;
    }
    return diff == 0;
}
inline void copy_slots(int32_t* to, const int32_t* from, int count) {
    for (int s = 0; s + 1 < count; s += 2) {
        uint64_t x;
        __builtin_memcpy(&x, from + s, 8);
        __builtin_memcpy(to + s, &x, 8);
    }
    if (count % 2 != 0) {
        to[count - 1] = from[count - 1];
    }
}

} // namespace devo::core::detail
