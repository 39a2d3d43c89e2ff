// libFuzzer target: any bytes as a genome image through load + verify, and, when the verifier
// accepts them, run by the bytecode interpreter on four agents with a fixed neighbour graph
// (records, messages, a phase change). Under ASan/UBSan this checks the core's promise that a
// verified image never makes the interpreter read or write outside the image and the agent;
// the bounds checks below (slot ranges, outbox, links, records) trap on anything else an
// accepted image could break. Set DEVO_FUZZ_IMAGE_MEMORY_ONLY=1 to skip those bounds checks
// and look for memory errors only.
//
//   cmake --preset fuzz && cmake --build --preset fuzz
//   UBSAN_OPTIONS=halt_on_error=1 build-fuzz/tests/fuzz_image -max_len=8192 CORPUS SEEDS
// with SEEDS = tests/fuzz/corpus/image, as CI runs it for 30 s
// (the fuzz preset's UBSan only reports and goes on unless halt_on_error is set).
//
// The checksum fix-up: an image carries its size (header offset 8) and an FNV-1a checksum of
// every byte but the checksum itself (offset 16). Almost every mutation libFuzzer makes
// would be refused at that check, and the fuzzer would never get past it to the tables and the
// code. So, for inputs of at least 20 bytes, the target rewrites both fields to match the input
// before loading: the mutations then reach every other check. The size and checksum checks
// themselves are covered by tests/core/image_mutation_test.cpp, which mutates images without
// the fix-up too.
#include "runtime/core/agent.h"
#include "runtime/core/program.h"
#include "runtime/core/vm.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

namespace {

using namespace devo::core;
namespace isa = devo::isa;

constexpr int agent_count = 4;
constexpr int step_count = 6;

// The neighbour graph: a square 0-1-2-3-0 with the diagonal 0-2.
constexpr bool adjacent[agent_count][agent_count] = {
    {false, true, true, true},
    {true, false, true, false},
    {true, true, false, true},
    {true, false, true, false},
};

void put_u32(std::uint8_t* at, std::uint32_t value) {
    for (int i = 0; i < 4; ++i) {
        at[i] = static_cast<std::uint8_t>(value >> (8 * i));
    }
}

bool bounds_checked() {
    static const bool checked = std::getenv("DEVO_FUZZ_IMAGE_MEMORY_ONLY") == nullptr;
    return checked;
}

// Everything an accepted image must keep within its declared bounds after a step.
bool within_bounds(const Program& p, const Agent& a) {
    for (int s = 0; s < p.slot_count; ++s) {
        const SlotInfo& info = p.slots[s];
        std::int32_t v = a.slot(s);
        if (info.kind == SlotKind::GradientValue && v == isa::undefined_value) {
            continue;
        }
        if (v < info.low || v > info.high) {
            return false;
        }
        if (info.broadcast && read_record(p, a.record(), static_cast<std::uint16_t>(s)) != v) {
            return false; // the published record does not carry the value
        }
    }
    if (p.phase_count > 0 ? a.phase() >= p.phase_count : a.phase() != 0) {
        return false;
    }
    if (a.outbox_size() < 0 || a.outbox_size() > CoreLimits::outbox) {
        return false;
    }
    for (int i = 0; i < a.outbox_size(); ++i) {
        const Message& m = a.outbox(i);
        if (m.from != a.id()) {
            return false;
        }
        switch (m.kind) {
        case MessageKind::User: {
            if (m.code >= p.message_count) {
                return false;
            }
            const MessageInfo& info = p.messages[m.code];
            for (int f = 0; f < info.field_count; ++f) {
                if (m.fields[f] < info.low[f] || m.fields[f] > info.high[f]) {
                    return false;
                }
            }
            break;
        }
        case MessageKind::LinkRequest:
        case MessageKind::LinkAccept:
        case MessageKind::LinkBreak:
            if (m.code >= p.port_count) {
                return false;
            }
            break;
        case MessageKind::Handover:
            if (m.code >= p.gradient_count) {
                return false;
            }
            break;
        default:
            return false;
        }
    }
    if (a.link_count() < 0 || a.link_count() > CoreLimits::links) {
        return false;
    }
    for (int l = 0; l < a.link_count(); ++l) {
        if (a.link(l).port >= p.port_count || a.link(l).end > 1) {
            return false;
        }
    }
    return static_cast<std::uint8_t>(a.motion().motion) <=
           static_cast<std::uint8_t>(isa::Motion::Halt);
}

void check(bool ok) {
    if (!ok && bounds_checked()) {
        __builtin_trap();
    }
}

void run(const Program& program) {
    Interpreter vm(program);
    // Each agent on its own allocation, so that a read past one (a neighbour record, a table)
    // meets AddressSanitizer's redzone instead of the next agent.
    std::vector<std::unique_ptr<Agent>> agents;
    for (int i = 0; i < agent_count; ++i) {
        agents.push_back(std::make_unique<Agent>());
    }
    // Agents 0 and 1 run with the defaults, 2 with every parameter at its low end, 3 at its
    // high end; roles 0..3 (a role the genome does not have starts with `init` only).
    std::int32_t low[ProgramLimits::params];
    std::int32_t high[ProgramLimits::params];
    for (int i = 0; i < program.param_count; ++i) {
        low[i] = program.params[i].low;
        high[i] = program.params[i].high;
    }
    const std::int32_t* params[agent_count] = {nullptr, nullptr, low, high};
    for (int i = 0; i < agent_count; ++i) {
        agents[i]->start(program, vm, static_cast<AgentId>(i), static_cast<std::uint8_t>(i),
                         program.source_hash, params[i]);
        check(within_bounds(program, *agents[i]));
    }
    std::vector<Neighbour> table;
    std::vector<Message> mail;
    for (int step = 0; step < step_count; ++step) {
        if (step == 2) {
            for (auto& owned : agents) {
                Agent& a = *owned;
                a.set_phase(1);
            }
        } else if (step == 4) {
            for (auto& owned : agents) {
                Agent& a = *owned;
                a.set_phase(static_cast<std::uint8_t>(program.phase_count - 1));
            }
        }
        mail.clear();
        for (const auto& owned : agents) {
            const Agent& a = *owned;
            for (int m = 0; m < a.outbox_size(); ++m) {
                mail.push_back(a.outbox(m));
            }
        }
        for (int i = 0; i < agent_count; ++i) {
            table.clear();
            for (int j = 0; j < agent_count; ++j) { // in id order, as the core requires
                if (!adjacent[i][j]) {
                    continue;
                }
                Neighbour n{};
                n.id = static_cast<AgentId>(j);
                n.angle = (j - i) * 16384 + 1000;
                n.distance = 800 + 350 * (j > i ? j - i : i - j);
                std::memcpy(n.record, agents[j]->record(), sizeof n.record);
                n.neighbour_class = 0xFF;
                table.push_back(n);
            }
            agents[i]->set_neighbours(table.data(), static_cast<int>(table.size()));
        }
        // Mail goes to its addressee whether in contact or not (its sender is then NOBODY).
        for (const Message& m : mail) {
            if (m.to < agent_count) {
                agents[m.to]->deliver(m);
            }
        }
        for (auto& owned : agents) {
            Agent& a = *owned;
            a.step();
            check(within_bounds(program, a));
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 20)) {
        return 0; // larger than any image a target could hold
    }
    // The program points into the image, so the bytes live as long as it does.
    std::vector<std::uint8_t> image(data, data + size);
    auto bytes = static_cast<std::uint32_t>(size);
    if (size >= static_cast<std::size_t>(image_fixed_header)) {
        put_u32(image.data() + 8, bytes);
        put_u32(image.data() + 16, image_checksum(image.data(), bytes));
    }
    auto program = std::make_unique<Program>();
    VerifyError error = load_program(image.data(), bytes, *program);
    if (!error.ok()) {
        if (error.reason[0] == '\0') {
            __builtin_trap(); // a refusal must say why
        }
        return 0;
    }
    run(*program);
    return 0;
}
