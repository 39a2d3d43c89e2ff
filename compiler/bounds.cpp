// Static bounds of a compiled genome, computed from its verified image.
#include "compiler/bounds.h"

#include "runtime/core/agent.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

namespace devo {

namespace {

using Limits = core::ProgramLimits;

const TargetProfile host = {"host",
                            64,
                            64,
                            100'000'000,
                            Limits::stack,
                            4 * Limits::slots,
                            Limits::broadcast_bytes,
                            64,
                            1 << 20,
                            Limits::params,
                            Limits::slots,
                            Limits::classes,
                            Limits::gradients,
                            Limits::relays,
                            Limits::messages,
                            Limits::fields,
                            Limits::rules,
                            Limits::handlers,
                            Limits::functions,
                            Limits::locals};

// Worst-case instructions of one call of `f`: every instruction of the function (jumps only go
// forward, so no path runs one twice) plus, per query, its sub-functions once per neighbour.
std::uint64_t function_steps(const core::Program& p, std::uint16_t f, int neighbours, int& nesting,
                             int depth = 0) {
    nesting = std::max(nesting, depth);
    const core::FunctionInfo& info = p.functions[f];
    const std::uint8_t* code = p.code + info.code_offset;
    std::uint64_t steps = 0;
    for (std::uint32_t pc = 0; pc < info.code_bytes;) {
        auto op = static_cast<isa::Opcode>(code[pc]);
        ++steps;
        if (op == isa::Opcode::QUERY) {
            const std::uint8_t* a = code + pc + 1;
            for (int offset : {6, 8}) {
                auto sub = static_cast<std::uint16_t>(a[offset] | a[offset + 1] << 8);
                if (sub != isa::no_function) {
                    steps += static_cast<std::uint64_t>(neighbours) *
                             function_steps(p, sub, neighbours, nesting, depth + 1);
                }
            }
        }
        pc += 1 + static_cast<std::uint32_t>(isa::operand_bytes(isa::info(op).format));
    }
    return steps;
}

} // namespace

const TargetProfile& host_profile() {
    return host;
}

StaticBounds compute_bounds(const core::Program& p, const TargetProfile& profile) {
    StaticBounds b{};
    int nesting = 0;
    auto steps = [&](std::uint16_t f) -> std::uint64_t {
        return f == isa::no_function ? 0 : function_steps(p, f, profile.neighbours, nesting);
    };
    std::uint64_t total = 0;
    for (int c = 0; c < p.class_count; ++c) { // sense: every class tried for every neighbour
        total += static_cast<std::uint64_t>(profile.neighbours) * steps(p.classes[c].condition);
    }
    for (int g = 0; g < p.gradient_count; ++g) { // fields
        total +=
            static_cast<std::uint64_t>(profile.neighbours) * (1 + steps(p.gradients[g].filter));
    }
    std::uint64_t enter = 0;
    for (int i = 0; i < p.phase_count; ++i) {
        enter = std::max(enter, steps(p.enter_phase[i]));
    }
    std::uint64_t handler = 0;
    for (int h = 0; h < p.handler_count; ++h) {
        handler = std::max(handler, steps(p.handlers[h].function));
    }
    total += enter + static_cast<std::uint64_t>(profile.inbox) * handler;
    for (int r = 0; r < p.rule_count; ++r) {
        total += steps(p.rules[r].function);
    }
    b.instructions_per_step = total;
    for (int f = 0; f < p.function_count; ++f) {
        b.stack = std::max<int>(b.stack, p.functions[f].max_stack);
    }
    b.query_nesting = nesting;
    b.state_bytes = 4 * p.slot_count;
    b.broadcast_bytes = p.broadcast_bytes();
    // On the wire a message is sender and receiver ids (2 + 2 bytes), kind and code (1 byte),
    // and its fields packed to their ranges.
    for (int m = 0; m < p.message_count; ++m) {
        int bits = 0;
        for (int f = 0; f < p.messages[m].field_count; ++f) {
            auto values =
                static_cast<std::uint64_t>(static_cast<std::int64_t>(p.messages[m].high[f]) -
                                           p.messages[m].low[f]) +
                1;
            int field_bits = 0;
            while ((std::uint64_t{1} << field_bits) < values && field_bits < 32) {
                ++field_bits;
            }
            bits += field_bits;
        }
        b.message_bytes = std::max(b.message_bytes, 5 + (bits + 7) / 8);
    }
    b.image_bytes = static_cast<int>(p.image_bytes);
    b.params = p.param_count;
    b.slots = p.slot_count;
    b.classes = p.class_count;
    b.gradients = p.gradient_count;
    b.relays = p.relay_count;
    b.message_kinds = p.message_count;
    for (int m = 0; m < p.message_count; ++m) {
        b.fields = std::max<int>(b.fields, p.messages[m].field_count);
    }
    b.rules = p.rule_count;
    b.handlers = p.handler_count;
    b.functions = p.function_count;
    b.locals = p.locals;
    return b;
}

namespace {

struct Row {
    const char* what;
    std::uint64_t value;
    std::uint64_t limit;
};

std::uint64_t u(int value) {
    return static_cast<std::uint64_t>(value);
}

std::vector<Row> rows(const StaticBounds& b, const TargetProfile& t) {
    return {{"instructions per step", b.instructions_per_step, t.instructions_per_step},
            {"stack entries", u(b.stack), u(t.stack)},
            {"state bytes", u(b.state_bytes), u(t.state_bytes)},
            {"broadcast bytes", u(b.broadcast_bytes), u(t.broadcast_bytes)},
            {"message bytes", u(b.message_bytes), u(t.message_bytes)},
            {"image bytes", u(b.image_bytes), u(t.image_bytes)},
            {"parameters", u(b.params), u(t.params)},
            {"slots", u(b.slots), u(t.slots)},
            {"neighbour classes", u(b.classes), u(t.classes)},
            {"gradients", u(b.gradients), u(t.gradients)},
            {"relays", u(b.relays), u(t.relays)},
            {"message kinds", u(b.message_kinds), u(t.message_kinds)},
            {"message fields", u(b.fields), u(t.fields)},
            {"rules", u(b.rules), u(t.rules)},
            {"handlers", u(b.handlers), u(t.handlers)},
            {"functions", u(b.functions), u(t.functions)},
            {"locals", u(b.locals), u(t.locals)}};
}

} // namespace

std::string describe_bounds(const StaticBounds& b, const TargetProfile& t) {
    std::string out =
        fmt::format("static bounds for profile {} ({} neighbours, {} messages per step):\n", t.name,
                    t.neighbours, t.inbox);
    for (const Row& r : rows(b, t)) {
        out += fmt::format("  {:<22} {:>10}   limit {:>10}{}\n", r.what, r.value, r.limit,
                           r.value > r.limit ? "   OVER" : "");
    }
    out += fmt::format("  {:<22} {:>10}\n", "query nesting", b.query_nesting);
    return out;
}

std::vector<std::string> over_limits(const StaticBounds& b, const TargetProfile& t) {
    std::vector<std::string> out;
    for (const Row& r : rows(b, t)) {
        if (r.value > r.limit) {
            out.push_back(fmt::format("{} {} exceed the {} limit {} by {}", r.what, r.value, t.name,
                                      r.limit, r.value - r.limit));
        }
    }
    return out;
}

} // namespace devo
