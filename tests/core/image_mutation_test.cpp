// Image robustness (issue 3): the images of every shipped genome, mutated (every single-bit
// flip, every truncation, splices of two genomes, random multi-byte corruptions), are each
// either refused by the verifier with a reason or, if accepted, run within their bounds on a
// small world: no memory error (run this under the debug preset's ASan/UBSan), every slot in
// its declared range (or UNDEFINED for gradient values), the published record carrying the
// slots, outboxes and links within capacity and naming existing ports, messages and gradients.
//
// Every variant is tried twice: as is, where the size and the checksum must refuse it, and
// with the size and checksum fixed up to match, so that the mutation reaches the tables and
// the code. Hand-made corruptions of known instructions and table entries check that the
// verifier names the precise reason, function and offset.
#include "harness/static_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <new>
#include <optional>

namespace {

using namespace devo;
using core::Program;
using core::VerifyError;
using isa::Opcode;

constexpr int world_agents = 4;
constexpr int world_steps = 6;

void put_u16(std::vector<std::uint8_t>& v, std::size_t at, std::uint32_t value) {
    v.at(at) = static_cast<std::uint8_t>(value);
    v.at(at + 1) = static_cast<std::uint8_t>(value >> 8);
}

void put_u32(std::vector<std::uint8_t>& v, std::size_t at, std::uint32_t value) {
    put_u16(v, at, value & 0xFFFF);
    put_u16(v, at + 2, value >> 16);
}

std::uint32_t get_u32(const std::vector<std::uint8_t>& v, std::size_t at) {
    return static_cast<std::uint32_t>(v.at(at)) | static_cast<std::uint32_t>(v.at(at + 1)) << 8 |
           static_cast<std::uint32_t>(v.at(at + 2)) << 16 |
           static_cast<std::uint32_t>(v.at(at + 3)) << 24;
}

// Makes the header's size and checksum match the bytes (what a corruption in transit would
// not do, and what a mutation must do to reach the tables and the code).
void fix_up(std::vector<std::uint8_t>& v) {
    if (v.size() < static_cast<std::size_t>(core::image_fixed_header)) {
        return;
    }
    auto size = static_cast<std::uint32_t>(v.size());
    put_u32(v, 8, size);
    put_u32(v, 16, core::image_checksum(v.data(), size));
}

VerifyError load(const std::vector<std::uint8_t>& v, Program& program) {
    return core::load_program(v.data(), static_cast<std::uint32_t>(v.size()), program);
}

// ---------------------------------------------------------------- the shipped genomes

// Where each table of an image starts, found by walking the format (program.h) the way the
// loader does; used to aim hand-made corruptions.
struct Layout {
    std::size_t params = 0, slots = 0, broadcast_bits = 0, ports = 0, classes = 0, gradients = 0,
                relays = 0, messages = 0, phases = 0, rules = 0, handlers = 0, locals = 0,
                functions = 0, code = 0, lines = 0;
};

Layout walk(const std::vector<std::uint8_t>& v) {
    Layout l;
    std::size_t at = core::image_fixed_header;
    at += 1 + v.at(at);
    l.params = at;
    at += 1 + 13u * v.at(at);
    l.slots = at;
    at += 1 + 17u * v.at(at);
    l.broadcast_bits = at;
    at += 2;
    l.ports = at;
    at += 1 + 3u * v.at(at);
    l.classes = at;
    at += 1 + 13u * v.at(at);
    l.gradients = at;
    at += 1 + 14u * v.at(at);
    l.relays = at;
    at += 1 + 6u * v.at(at);
    l.messages = at;
    for (int n = v.at(at++); n > 0; --n) {
        at += 1 + 8u * v.at(at);
    }
    l.phases = at;
    std::size_t phases = v.at(at);
    std::size_t roles = v.at(at + 1);
    at += 4 + 2 * roles + 2 * phases;
    l.rules = at;
    at += 1 + 3u * v.at(at);
    l.handlers = at;
    at += 1 + 4u * v.at(at);
    l.locals = at;
    at += 1;
    l.functions = at;
    at += 2 + 9u * (v.at(at) | v.at(at + 1) << 8);
    l.code = at + 4;
    at += 4 + get_u32(v, at);
    l.lines = at;
    return l;
}

struct Shipped {
    std::string name;
    std::vector<std::uint8_t> image;
    std::unique_ptr<Program> program; // loaded from `image`
    Layout layout;
};

const std::vector<Shipped>& shipped() {
    static const std::vector<Shipped> genomes = [] {
        // The shipped genomes, and tests/core/genomes for instructions they do not use.
        std::vector<std::filesystem::path> paths =
            devo::testing::test_genome_files(DEVO_SOURCE_DIR);
        std::vector<Shipped> out;
        for (const auto& path : paths) {
            devo::testing::CompiledGenome g = devo::testing::compile_file(path.string());
            Shipped s{path.stem().string(), g.image, std::make_unique<Program>(), {}};
            VerifyError error = load(s.image, *s.program);
            if (!error.ok()) {
                throw std::runtime_error(s.name + ": " + error.reason);
            }
            s.layout = walk(s.image);
            out.push_back(std::move(s));
        }
        return out;
    }();
    return genomes;
}

const Shipped& genome(const std::string& name) {
    for (const Shipped& s : shipped()) {
        if (s.name == name) {
            return s;
        }
    }
    throw std::runtime_error("no shipped genome " + name);
}

const char* slot_kind_name(core::SlotKind kind) {
    switch (kind) {
    case core::SlotKind::State:
        return "state";
    case core::SlotKind::Relay:
        return "relay";
    case core::SlotKind::GradientValue:
        return "gradient value";
    case core::SlotKind::SourceFlag:
        return "source flag";
    case core::SlotKind::PortEnd:
        return "port end";
    }
    return "?";
}

// Which field of `s`'s image byte `at` belongs to, e.g. "slot low (gradient value)"; the
// index of the entry goes to `index`.
std::string describe_offset(const Shipped& s, std::size_t at, int& index) {
    const Layout& l = s.layout;
    const Program& p = *s.program;
    index = -1;
    struct Table {
        std::size_t start;
        std::size_t entry;
        int count;
        const char* name;
        std::vector<std::pair<std::size_t, const char*>> fields;
    };
    const std::vector<Table> tables = {
        {l.params + 1,
         13,
         p.param_count,
         "param",
         {{0, "kind"}, {1, "value"}, {5, "low"}, {9, "high"}}},
        {l.slots + 1,
         17,
         p.slot_count,
         "slot",
         {{0, "kind"},
          {1, "broadcast"},
          {2, "low"},
          {6, "high"},
          {10, "init"},
          {14, "bit_offset"},
          {16, "bit_width"}}},
        {l.ports + 1, 3, p.port_count, "port", {{0, "capacity"}, {1, "in_slot"}, {2, "out_slot"}}},
        {l.classes + 1,
         13,
         p.class_count,
         "class",
         {{0, "condition"},
          {2, "flags"},
          {3, "k_is_param"},
          {4, "k"},
          {8, "L_is_param"},
          {9, "L"}}},
        {l.gradients + 1,
         14,
         p.gradient_count,
         "gradient",
         {{0, "value_slot"},
          {1, "source_slot"},
          {2, "over_link"},
          {3, "port"},
          {4, "classes"},
          {8, "filter"},
          {10, "limit"}}},
        {l.relays + 1, 6, p.relay_count, "relay", {{0, "slot"}, {1, "classes"}, {5, "by_max"}}},
        {l.functions + 2,
         9,
         p.function_count,
         "function",
         {{0, "code_offset"}, {4, "code_bytes"}, {8, "kind"}}},
    };
    for (const Table& t : tables) {
        if (at >= t.start && at < t.start + t.entry * static_cast<std::size_t>(t.count)) {
            index = static_cast<int>((at - t.start) / t.entry);
            std::size_t in = (at - t.start) % t.entry;
            const char* field = "?";
            for (const auto& [offset, name] : t.fields) {
                field = in >= offset ? name : field;
            }
            std::string out = std::string(t.name) + " " + field;
            if (std::string(t.name) == "slot") {
                out += std::string(" (") + slot_kind_name(p.slots[index].kind) + ")";
            }
            return out;
        }
    }
    if (at >= l.code && at < l.lines) {
        std::size_t pc = at - l.code;
        for (std::uint16_t f = 0; f < p.function_count; ++f) {
            const core::FunctionInfo& info = p.functions[f];
            if (pc >= info.code_offset && pc < info.code_offset + info.code_bytes) {
                index = f;
                const std::uint8_t* code = p.code + info.code_offset;
                for (std::uint32_t i = 0; i < info.code_bytes;) {
                    auto op = static_cast<Opcode>(code[i]);
                    auto size =
                        1 + static_cast<std::uint32_t>(isa::operand_bytes(isa::info(op).format));
                    if (pc - info.code_offset < i + size) {
                        return std::string("code ") + isa::name(op) +
                               (pc - info.code_offset == i ? " opcode" : " operand");
                    }
                    i += size;
                }
            }
        }
        return "code";
    }
    const std::vector<std::pair<std::size_t, const char*>> regions = {
        {0, "magic"},
        {4, "version"},
        {6, "reserved"},
        {8, "size"},
        {12, "source hash"},
        {16, "checksum"},
        {20, "name"},
        {l.params, "params"},
        {l.slots, "slots"},
        {l.broadcast_bits, "broadcast bits"},
        {l.ports, "ports"},
        {l.classes, "classes"},
        {l.gradients, "gradients"},
        {l.relays, "relays"},
        {l.messages, "messages"},
        {l.phases, "phases, roles, init and enter functions"},
        {l.rules, "rules"},
        {l.handlers, "handlers"},
        {l.locals, "locals"},
        {l.functions, "functions"},
        {l.code - 4, "code bytes"},
        {l.lines, "line table"}};
    const char* name = "?";
    for (const auto& [start, region] : regions) {
        name = at >= start ? region : name;
    }
    return name;
}

// ---------------------------------------------------------------- running an accepted image

// What an accepted program must keep: nullptr, or the first thing it broke.
const char* table_violation(const Program& p) {
    const std::uint8_t* begin = p.image;
    const std::uint8_t* end = p.image + p.image_bytes;
    if (p.name < begin || p.name + p.name_length > end) {
        return "name outside the image";
    }
    if (p.code < begin + core::image_fixed_header || p.code + p.code_bytes > end) {
        return "code section outside the image";
    }
    for (int f = 0; f < p.function_count; ++f) {
        const core::FunctionInfo& info = p.functions[f];
        if (info.code_offset > p.code_bytes || info.code_bytes > p.code_bytes - info.code_offset) {
            return "function outside the code section";
        }
        if (info.line_offset + 4ull * info.line_entries > p.image_bytes) {
            return "line entries outside the image";
        }
        if (info.max_stack > core::ProgramLimits::stack) {
            return "function stack deeper than the target's";
        }
    }
    return nullptr;
}

// Details of the last violation found (which slot, which value), for the failure message.
std::string violation_detail;

std::string describe_slot(const Program& p, int s, std::int32_t value) {
    const core::SlotInfo& info = p.slots[s];
    return "slot " + std::to_string(s) + " (" + slot_kind_name(info.kind) + ", " +
           std::to_string(info.low) + ".." + std::to_string(info.high) + ", bits " +
           std::to_string(info.bit_offset) + "+" + std::to_string(info.bit_width) +
           (info.broadcast ? "" : ", private") + ") = " + std::to_string(value);
}

const char* agent_violation(const Program& p, const core::Agent& a) {
    for (int s = 0; s < p.slot_count; ++s) {
        const core::SlotInfo& info = p.slots[s];
        std::int32_t v = a.slot(s);
        if (info.kind == core::SlotKind::GradientValue && v == isa::undefined_value) {
            continue;
        }
        if (v < info.low || v > info.high) {
            violation_detail = describe_slot(p, s, v);
            return "slot value outside its declared range";
        }
        if (!info.broadcast) {
            continue; // (its bits are not in the record: reading them could be out of bounds)
        }
        std::int32_t published = core::read_record(p, a.record(), static_cast<std::uint16_t>(s));
        if (published != v) {
            violation_detail =
                describe_slot(p, s, v) + ", published as " + std::to_string(published);
            return "broadcast record does not carry the slot's value";
        }
    }
    if (p.phase_count > 0 ? a.phase() >= p.phase_count : a.phase() != 0) {
        return "phase out of range";
    }
    if (a.outbox_size() < 0 || a.outbox_size() > core::CoreLimits::outbox) {
        return "outbox over capacity";
    }
    for (int i = 0; i < a.outbox_size(); ++i) {
        const core::Message& m = a.outbox(i);
        if (m.from != a.id()) {
            return "outbox message from another agent";
        }
        switch (m.kind) {
        case core::MessageKind::User: {
            if (m.code >= p.message_count) {
                return "message of an unknown kind";
            }
            const core::MessageInfo& info = p.messages[m.code];
            for (int f = 0; f < info.field_count; ++f) {
                if (m.fields[f] < info.low[f] || m.fields[f] > info.high[f]) {
                    return "message field outside its range";
                }
            }
            break;
        }
        case core::MessageKind::LinkRequest:
        case core::MessageKind::LinkAccept:
        case core::MessageKind::LinkBreak:
            if (m.code >= p.port_count) {
                return "link message for an unknown port";
            }
            break;
        case core::MessageKind::Handover:
            if (m.code >= p.gradient_count) {
                return "handover of an unknown gradient";
            }
            break;
        default:
            return "message of an unknown core kind";
        }
    }
    if (a.link_count() < 0 || a.link_count() > core::CoreLimits::links) {
        return "links over capacity";
    }
    for (int l = 0; l < a.link_count(); ++l) {
        if (a.link(l).port >= p.port_count || a.link(l).end > 1) {
            return "link on an unknown port";
        }
    }
    if (a.neighbour_count() > core::CoreLimits::neighbours) {
        return "neighbour table over capacity";
    }
    if (static_cast<std::uint8_t>(a.motion().motion) >
        static_cast<std::uint8_t>(isa::Motion::Halt)) {
        return "unknown motion";
    }
    return nullptr;
}

// Four agents on a square with one diagonal (0-1-2-3-0, 0-2), run in synchronous rounds like
// StaticWorld, with a phase change, mail delivered to whoever it names (sender NOBODY when out
// of contact), and parameters at their defaults, low and high ends.
const char* run_world(const Program& p, int steps) {
    if (const char* v = table_violation(p)) {
        return v;
    }
    static constexpr bool adjacent[world_agents][world_agents] = {
        {false, true, true, true},
        {true, false, true, false},
        {true, true, false, true},
        {true, false, true, false},
    };
    core::Interpreter vm(p);
    // Each agent on its own allocation, so that a read past one (a neighbour record, a table)
    // meets AddressSanitizer's redzone instead of the next agent.
    std::vector<std::unique_ptr<core::Agent>> agents;
    for (int i = 0; i < world_agents; ++i) {
        agents.push_back(std::make_unique<core::Agent>());
    }
    std::int32_t low[core::ProgramLimits::params];
    std::int32_t high[core::ProgramLimits::params];
    for (int i = 0; i < p.param_count; ++i) {
        low[i] = p.params[i].low;
        high[i] = p.params[i].high;
    }
    const std::int32_t* params[world_agents] = {nullptr, nullptr, low, high};
    for (int i = 0; i < world_agents; ++i) {
        agents[i]->start(p, vm, static_cast<core::AgentId>(i), static_cast<std::uint8_t>(i),
                         p.source_hash, params[i]);
        if (const char* v = agent_violation(p, *agents[i])) {
            violation_detail += ", agent " + std::to_string(i) + " after start";
            return v;
        }
    }
    std::vector<core::Neighbour> table;
    std::vector<core::Message> mail;
    for (int step = 0; step < steps; ++step) {
        if (step == 2) {
            for (auto& owned : agents) {
                core::Agent& a = *owned;
                a.set_phase(1);
            }
        } else if (step == 4) {
            for (auto& owned : agents) {
                core::Agent& a = *owned;
                a.set_phase(static_cast<std::uint8_t>(p.phase_count - 1));
            }
        }
        mail.clear();
        for (const auto& owned : agents) {
            const core::Agent& a = *owned;
            for (int m = 0; m < a.outbox_size(); ++m) {
                mail.push_back(a.outbox(m));
            }
        }
        for (int i = 0; i < world_agents; ++i) {
            table.clear();
            for (int j = 0; j < world_agents; ++j) {
                if (!adjacent[i][j]) {
                    continue;
                }
                core::Neighbour n{};
                n.id = static_cast<core::AgentId>(j);
                n.angle = (j - i) * 16384 + 1000;
                n.distance = 800 + 350 * std::abs(j - i);
                std::memcpy(n.record, agents[j]->record(), sizeof n.record);
                n.neighbour_class = 0xFF;
                table.push_back(n);
            }
            agents[i]->set_neighbours(table.data(), static_cast<int>(table.size()));
        }
        for (const auto& m : mail) {
            if (m.to < world_agents) {
                agents[m.to]->deliver(m);
            }
        }
        for (auto& owned : agents) {
            core::Agent& a = *owned;
            a.step();
            if (const char* v = agent_violation(p, a)) {
                violation_detail +=
                    ", agent " + std::to_string(a.id()) + " after step " + std::to_string(step + 1);
                return v;
            }
        }
    }
    return nullptr;
}

// ---------------------------------------------------------------- checking variants

bool reason_is_transport(const char* reason) {
    for (const char* word : {"checksum", "size", "truncated", "magic", "version"}) {
        if (std::strstr(reason, word) != nullptr) {
            return true;
        }
    }
    return false;
}

// Counts, and the first few examples of whatever went wrong, by kind.
class Findings {
  public:
    // `where` groups the examples: up to 12 distinct places per kind are listed.
    void add(const std::string& kind, const std::string& example, const std::string& where = "") {
        Entry& e = found_[kind];
        ++e.count;
        if (e.examples.size() < 12 && e.places.insert(where).second) {
            e.examples.push_back(example);
        }
    }
    bool empty() const { return found_.empty(); }
    std::string report() const {
        std::string out;
        for (const auto& [kind, e] : found_) {
            out += kind + ": " + std::to_string(e.count) + " variant(s), e.g.\n";
            for (const auto& example : e.examples) {
                out += "    " + example + "\n";
            }
        }
        return out;
    }

  private:
    struct Entry {
        int count = 0;
        std::set<std::string> places;
        std::vector<std::string> examples;
    };
    std::map<std::string, Entry> found_;
};

struct Tally {
    int variants = 0;
    int refused_raw = 0;
    int refused_fixed = 0;
    int accepted_fixed = 0;
    int disassembled = 0;
};

// Whether `v` is byte for byte a shipped image: the checksum covers every other byte, so only
// such a variant may be accepted without a fix-up.
bool is_shipped_image(const std::vector<std::uint8_t>& v) {
    for (const Shipped& s : shipped()) {
        if (s.image == v) {
            return true;
        }
    }
    return false;
}

// Tries `v` as is and fixed up; records anything that breaks the rules.
void try_variant(std::vector<std::uint8_t> v, const std::string& what, Tally& tally,
                 Findings& findings, const std::string& where = "") {
    ++tally.variants;
    auto program = std::make_unique<Program>();
    VerifyError raw = load(v, *program);
    if (raw.ok()) {
        if (!is_shipped_image(v)) {
            findings.add("accepted without a size/checksum fix-up", what);
        }
    } else {
        ++tally.refused_raw;
        if (!reason_is_transport(raw.reason)) {
            findings.add(std::string("refused without fix-up for a non-transport reason '") +
                             raw.reason + "'",
                         what);
        }
    }
    fix_up(v);
    VerifyError fixed = load(v, *program);
    if (!fixed.ok()) {
        ++tally.refused_fixed;
        if (fixed.reason[0] == '\0') {
            findings.add("refused without a reason", what);
        }
        return;
    }
    ++tally.accepted_fixed;
    violation_detail.clear();
    if (const char* violation = run_world(*program, world_steps)) {
        findings.add(std::string("accepted, then: ") + violation, what + ": " + violation_detail,
                     where.empty() ? what : where);
    }
    // The disassembler walks every accepted image too (a sample: it formats a lot).
    if (tally.accepted_fixed % 16 == 1) {
        ++tally.disassembled;
        EXPECT_FALSE(disassemble(*program).empty()) << what;
    }
}

class Timer {
  public:
    explicit Timer(std::string name) : name_(std::move(name)) {}
    ~Timer() {
        auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::steady_clock::now() - start_)
                      .count();
        std::printf("[ timing   ] %s: %lld ms\n", name_.c_str(), static_cast<long long>(ms));
    }

  private:
    std::string name_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void summarize(const char* test, const Tally& t) {
    std::printf("[ variants ] %s: %d variants; as is %d refused; fixed up %d refused, %d accepted "
                "and run %d steps on %d agents (%d disassembled)\n",
                test, t.variants, t.refused_raw, t.refused_fixed, t.accepted_fixed, world_steps,
                world_agents, t.disassembled);
}

// A deterministic generator (splitmix64), so that the random corruptions are the same on
// every platform and standard library.
class Random {
  public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

  private:
    std::uint64_t state_;
};

// ---------------------------------------------------------------- the mutation tests

TEST(ImageMutation, ShippedImagesRunWithinBounds) {
    ASSERT_EQ(shipped().size(), 6u); // the four of genomes/, every_opcode and nested_queries
    for (const Shipped& s : shipped()) {
        EXPECT_EQ(run_world(*s.program, 40), nullptr) << s.name;
        EXPECT_EQ(s.layout.code, static_cast<std::size_t>(s.program->code - s.image.data()))
            << s.name;
    }
}

TEST(ImageMutation, EverySingleBitFlip) {
    Timer timer("EverySingleBitFlip");
    Tally tally;
    Findings findings;
    for (const Shipped& s : shipped()) {
        for (std::size_t byte = 0; byte < s.image.size(); ++byte) {
            for (int bit = 0; bit < 8; ++bit) {
                std::vector<std::uint8_t> v = s.image;
                v[byte] = static_cast<std::uint8_t>(v[byte] ^ (1u << bit));
                int index = -1;
                std::string field = describe_offset(s, byte, index);
                try_variant(std::move(v),
                            s.name + ": flip bit " + std::to_string(bit) + " of byte " +
                                std::to_string(byte) + " (" + field + " " + std::to_string(index) +
                                ")",
                            tally, findings, s.name + field);
            }
        }
    }
    summarize("EverySingleBitFlip", tally);
    EXPECT_TRUE(findings.empty()) << findings.report();
}

TEST(ImageMutation, EveryTruncation) {
    Timer timer("EveryTruncation");
    Tally tally;
    Findings findings;
    for (const Shipped& s : shipped()) {
        for (std::size_t length = 0; length < s.image.size(); ++length) {
            std::vector<std::uint8_t> v(s.image.begin(),
                                        s.image.begin() + static_cast<std::ptrdiff_t>(length));
            try_variant(std::move(v), s.name + ": first " + std::to_string(length) + " bytes",
                        tally, findings);
        }
        // One byte too many, and a whole second copy appended.
        std::vector<std::uint8_t> longer = s.image;
        longer.push_back(0);
        try_variant(longer, s.name + ": one zero byte appended", tally, findings);
        longer = s.image;
        longer.insert(longer.end(), s.image.begin(), s.image.end());
        try_variant(longer, s.name + ": appended to itself", tally, findings);
    }
    summarize("EveryTruncation", tally);
    EXPECT_TRUE(findings.empty()) << findings.report();
}

TEST(ImageMutation, Splices) {
    Timer timer("Splices");
    Tally tally;
    Findings findings;
    const auto& all = shipped();
    for (const Shipped& a : all) {
        for (const Shipped& b : all) {
            // Cut points: in the header, in the tables, in the code, in the line table.
            std::set<std::size_t> cuts = {0, 1, 4, 8, 12, 16, 20, 21, 22, 24, 32, 48, 64, 96, 128};
            for (std::size_t at : {a.layout.slots, a.layout.classes, a.layout.functions,
                                   a.layout.code, a.layout.lines}) {
                cuts.insert(at);
                cuts.insert(at + 1);
            }
            for (int quarter = 1; quarter < 4; ++quarter) {
                cuts.insert(a.image.size() * static_cast<std::size_t>(quarter) / 4);
            }
            cuts.insert(a.image.size() - 1);
            for (std::size_t k : cuts) {
                if (k > a.image.size()) {
                    continue;
                }
                // A's first k bytes, then B from k (aligned), and from a few other places.
                for (std::size_t from : {k, k + 1, k / 2, b.layout.code, b.layout.lines}) {
                    if (from > b.image.size() || (&a == &b && from == k)) {
                        continue;
                    }
                    std::vector<std::uint8_t> v(a.image.begin(),
                                                a.image.begin() + static_cast<std::ptrdiff_t>(k));
                    v.insert(v.end(), b.image.begin() + static_cast<std::ptrdiff_t>(from),
                             b.image.end());
                    try_variant(std::move(v),
                                a.name + "[0," + std::to_string(k) + ") + " + b.name + "[" +
                                    std::to_string(from) + ",end)",
                                tally, findings);
                }
            }
        }
    }
    summarize("Splices", tally);
    EXPECT_TRUE(findings.empty()) << findings.report();
}

TEST(ImageMutation, RandomCorruptions) {
    Timer timer("RandomCorruptions");
    Tally tally;
    Findings findings;
    Random random(0xDEC0DE5EEDull);
    constexpr int per_genome = 4000;
    for (const Shipped& s : shipped()) {
        for (int n = 0; n < per_genome; ++n) {
            std::vector<std::uint8_t> v = s.image;
            std::string what = s.name + ": variant " + std::to_string(n) + ":";
            int edits = 1 + static_cast<int>(random.below(8));
            for (int e = 0; e < edits && !v.empty(); ++e) {
                std::size_t at = random.below(v.size());
                switch (random.below(6)) {
                case 0: // a random byte
                    v[at] = static_cast<std::uint8_t>(random.next());
                    what += " set " + std::to_string(at);
                    break;
                case 1: // an interesting byte
                    v[at] =
                        std::array<std::uint8_t, 6>{0, 1, 0x7F, 0x80, 0xFE, 0xFF}[random.below(6)];
                    what += " edge " + std::to_string(at);
                    break;
                case 2: { // a run of random bytes
                    std::size_t run = 1 + random.below(16);
                    for (std::size_t i = at; i < v.size() && i < at + run; ++i) {
                        v[i] = static_cast<std::uint8_t>(random.next());
                    }
                    what += " run " + std::to_string(at) + "+" + std::to_string(run);
                    break;
                }
                case 3: // a byte inserted
                    v.insert(v.begin() + static_cast<std::ptrdiff_t>(at),
                             static_cast<std::uint8_t>(random.next()));
                    what += " insert " + std::to_string(at);
                    break;
                case 4: // a byte deleted
                    v.erase(v.begin() + static_cast<std::ptrdiff_t>(at));
                    what += " delete " + std::to_string(at);
                    break;
                default: { // a copy of other bytes of the image (an instruction elsewhere)
                    std::size_t from = random.below(v.size());
                    std::size_t run = 1 + random.below(12);
                    for (std::size_t i = 0; i < run && at + i < v.size() && from + i < v.size();
                         ++i) {
                        v[at + i] = v[from + i];
                    }
                    what += " copy " + std::to_string(from) + "->" + std::to_string(at) + "+" +
                            std::to_string(run);
                    break;
                }
                }
            }
            try_variant(std::move(v), what, tally, findings);
        }
    }
    summarize("RandomCorruptions", tally);
    EXPECT_TRUE(findings.empty()) << findings.report();
}

TEST(ImageMutation, FuzzCorpusRunsWithinBounds) {
    // The fuzz target's corpus (tests/fuzz/corpus/image, kept by libFuzzer for coverage), with
    // the reasons the target only traps on. Its crash-* reproducers are left to the corpus
    // runner: they are memory errors that would take this whole test program down.
    Timer timer("FuzzCorpusRunsWithinBounds");
    Tally tally;
    Findings findings;
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(DEVO_SOURCE_DIR) +
                                                                 "/tests/fuzz/corpus/image")) {
        if (entry.is_regular_file() && entry.path().filename().string().rfind("crash-", 0) != 0) {
            paths.push_back(entry.path());
        }
    }
    std::sort(paths.begin(), paths.end());
    for (const auto& path : paths) {
        std::ifstream in(path, std::ios::binary);
        std::vector<std::uint8_t> v((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
        ++tally.variants;
        fix_up(v); // as the fuzz target does
        auto program = std::make_unique<Program>();
        VerifyError error = load(v, *program);
        if (!error.ok()) {
            ++tally.refused_fixed;
            continue;
        }
        ++tally.accepted_fixed;
        violation_detail.clear();
        if (const char* violation = run_world(*program, world_steps)) {
            findings.add(std::string("accepted, then: ") + violation,
                         path.filename().string() + ": " + violation_detail,
                         path.filename().string());
        }
    }
    EXPECT_GE(tally.variants, 4);
    summarize("FuzzCorpusRunsWithinBounds", tally);
    EXPECT_TRUE(findings.empty()) << findings.report();
}

// ---------------------------------------------------------------- precise refusals

struct Instruction {
    std::uint16_t function;
    std::uint32_t pc;
    Opcode op;
    std::uint32_t size;
};

std::vector<Instruction> decode(const Shipped& s, std::uint16_t f) {
    const core::FunctionInfo& info = s.program->functions[f];
    const std::uint8_t* code = s.program->code + info.code_offset;
    std::vector<Instruction> out;
    for (std::uint32_t pc = 0; pc < info.code_bytes;) {
        auto op = static_cast<Opcode>(code[pc]);
        auto size = 1 + static_cast<std::uint32_t>(isa::operand_bytes(isa::info(op).format));
        out.push_back({f, pc, op, size});
        pc += size;
    }
    return out;
}

// The first instruction (over every shipped genome, in order) that `match` accepts.
struct Found {
    const Shipped* genome;
    Instruction instr;
    std::vector<Instruction> function; // the whole function it is in
};

std::optional<Found> find(const std::function<bool(const Shipped&, const Instruction&,
                                                   const std::vector<Instruction>&)>& match) {
    for (const Shipped& s : shipped()) {
        for (std::uint16_t f = 0; f < s.program->function_count; ++f) {
            std::vector<Instruction> code = decode(s, f);
            for (const Instruction& i : code) {
                if (match(s, i, code)) {
                    return Found{&s, i, code};
                }
            }
        }
    }
    return std::nullopt;
}

std::optional<Found> find_op(Opcode op) {
    return find([op](const Shipped&, const Instruction& i, const auto&) { return i.op == op; });
}

std::size_t code_at(const Shipped& s, std::uint16_t f, std::uint32_t pc) {
    return s.layout.code + s.program->functions[f].code_offset + pc;
}

struct Refusal {
    std::string reason; // empty: accepted
    std::uint32_t offset;
    std::int32_t function;
};

// Loads `v` (fixed up) and says why it was refused.
Refusal refusal(std::vector<std::uint8_t> v, bool fix = true) {
    if (fix) {
        fix_up(v);
    }
    Program program;
    VerifyError error = load(v, program);
    return {error.ok() ? "" : error.reason, error.offset, error.function};
}

// `g`'s image with `bytes` written over the code of function `f` at `pc`.
std::vector<std::uint8_t> patch_code(const Shipped& g, std::uint16_t f, std::uint32_t pc,
                                     std::initializer_list<std::uint8_t> bytes) {
    std::vector<std::uint8_t> v = g.image;
    std::size_t at = code_at(g, f, pc);
    for (std::uint8_t b : bytes) {
        v.at(at++) = b;
    }
    return v;
}

std::uint8_t lo(std::uint32_t v) {
    return static_cast<std::uint8_t>(v & 0xFF);
}
std::uint8_t hi(std::uint32_t v) {
    return static_cast<std::uint8_t>(v >> 8 & 0xFF);
}
std::uint8_t op_byte(Opcode op) {
    return static_cast<std::uint8_t>(op);
}

std::int32_t jump_offset(const Found& at) {
    std::size_t b = code_at(*at.genome, at.instr.function, at.instr.pc);
    return static_cast<std::int16_t>(at.genome->image[b + 1] | at.genome->image[b + 2] << 8);
}

// Expects `r` to be the refusal `reason` found in function `f` at code offset `offset`.
#define EXPECT_REFUSED_AT(got, text, fn, at, ...)                                                  \
    do {                                                                                           \
        SCOPED_TRACE(::testing::Message() << "" __VA_ARGS__);                                      \
        const Refusal& refusal_ = (got);                                                           \
        EXPECT_EQ(refusal_.reason, (text));                                                        \
        EXPECT_EQ(refusal_.function, static_cast<std::int32_t>(fn));                               \
        EXPECT_EQ(refusal_.offset, static_cast<std::uint32_t>(at));                                \
    } while (false)

TEST(ImageVerifier, RefusesBackwardJump) {
    auto at = find_op(Opcode::JUMP);
    ASSERT_TRUE(at);
    std::uint32_t back = static_cast<std::uint16_t>(-3); // to the jump itself
    auto v = patch_code(*at->genome, at->instr.function, at->instr.pc + 1, {lo(back), hi(back)});
    EXPECT_REFUSED_AT(refusal(v), "backward jump (genome code has no loops)", at->instr.function,
                      at->instr.pc);
    auto cond = find_op(Opcode::KEEP_IF_TRUE);
    ASSERT_TRUE(cond);
    back = static_cast<std::uint16_t>(-100);
    v = patch_code(*cond->genome, cond->instr.function, cond->instr.pc + 1, {lo(back), hi(back)});
    EXPECT_REFUSED_AT(refusal(v), "backward jump (genome code has no loops)", cond->instr.function,
                      cond->instr.pc);
    // The compare-and-branch jumps carry their offset first, as every jump does.
    for (Opcode op : {Opcode::JUMP_IF_NE_SMALL, Opcode::JUMP_IF_EQ_SMALL}) {
        auto compare = find_op(op);
        ASSERT_TRUE(compare) << isa::name(op);
        v = patch_code(*compare->genome, compare->instr.function, compare->instr.pc + 1,
                       {lo(back), hi(back)});
        EXPECT_REFUSED_AT(refusal(v), "backward jump (genome code has no loops)",
                          compare->instr.function, compare->instr.pc, << isa::name(op));
    }
}

TEST(ImageVerifier, RefusesJumpIntoTheMiddleOfAnInstruction) {
    // A forward jump whose target follows a multi-byte instruction after the jump: one byte
    // short of the target lands on that instruction's last operand byte.
    bool tried = false;
    for (const Shipped& s : shipped()) {
        for (std::uint16_t f = 0; f < s.program->function_count && !tried; ++f) {
            std::vector<Instruction> code = decode(s, f);
            for (std::size_t j = 0; j < code.size() && !tried; ++j) {
                const Instruction& jump = code[j];
                if (!isa::is_jump(jump.op)) {
                    continue;
                }
                Found found{&s, jump, code};
                std::uint32_t target =
                    jump.pc + jump.size + static_cast<std::uint32_t>(jump_offset(found));
                for (std::size_t k = j + 1; k + 1 < code.size(); ++k) {
                    if (code[k + 1].pc == target && code[k].size > 1) {
                        std::uint32_t off = static_cast<std::uint32_t>(jump_offset(found) - 1);
                        auto v = patch_code(s, f, jump.pc + 1, {lo(off), hi(off)});
                        EXPECT_REFUSED_AT(refusal(v), "jump into the middle of an instruction", f,
                                          target - 1);
                        tried = true;
                        break;
                    }
                }
            }
        }
    }
    EXPECT_TRUE(tried);
}

TEST(ImageVerifier, RefusesJumpOutsideTheFunction) {
    auto at = find_op(Opcode::JUMP_IF_FALSE);
    ASSERT_TRUE(at);
    std::uint32_t length = at->genome->program->functions[at->instr.function].code_bytes;
    // Exactly to the end of the function (one past its last instruction), and far beyond.
    std::uint32_t to_end = length - (at->instr.pc + 3);
    auto v =
        patch_code(*at->genome, at->instr.function, at->instr.pc + 1, {lo(to_end), hi(to_end)});
    EXPECT_REFUSED_AT(refusal(v), "jump target outside the function", at->instr.function,
                      at->instr.pc);
    v = patch_code(*at->genome, at->instr.function, at->instr.pc + 1, {0xFF, 0x7F});
    EXPECT_REFUSED_AT(refusal(v), "jump target outside the function", at->instr.function,
                      at->instr.pc);
    for (Opcode op : {Opcode::JUMP_IF_NE_SMALL, Opcode::JUMP_IF_EQ_SMALL}) {
        auto compare = find_op(op);
        ASSERT_TRUE(compare) << isa::name(op);
        std::uint32_t bytes =
            compare->genome->program->functions[compare->instr.function].code_bytes;
        std::uint32_t past = bytes - (compare->instr.pc + 4); // one past the last instruction
        v = patch_code(*compare->genome, compare->instr.function, compare->instr.pc + 1,
                       {lo(past), hi(past)});
        EXPECT_REFUSED_AT(refusal(v), "jump target outside the function", compare->instr.function,
                          compare->instr.pc, << isa::name(op));
    }
}

TEST(ImageVerifier, RefusesStackUnderflow) {
    // Any function's first instruction replaced by ADD (nothing is on the stack yet).
    const Shipped& g = genome("chain");
    for (std::uint16_t f = 0; f < g.program->function_count; ++f) {
        auto v = patch_code(g, f, 0, {op_byte(Opcode::ADD)});
        EXPECT_REFUSED_AT(refusal(v), "stack underflow", f, 0);
    }
    // A conditional jump with nothing to pop: the first instruction of a function that starts
    // with a 3-byte instruction, replaced by JUMP_IF_FALSE +0.
    auto at = find(
        [](const Shipped&, const Instruction& i, const auto&) { return i.pc == 0 && i.size == 3; });
    ASSERT_TRUE(at);
    auto v = patch_code(*at->genome, at->instr.function, 0, {op_byte(Opcode::JUMP_IF_FALSE), 0, 0});
    EXPECT_REFUSED_AT(refusal(v), "stack underflow", at->instr.function, 0);
    // A SEND without its receiver and fields.
    const Shipped& limbs = genome("body_limbs");
    ASSERT_GT(limbs.program->message_count, 0);
    for (std::uint16_t f = 0; f < limbs.program->function_count; ++f) {
        std::vector<Instruction> code = decode(limbs, f);
        if (code[0].size >= 2) {
            v = patch_code(limbs, f, 0, {op_byte(Opcode::SEND), 0});
            EXPECT_REFUSED_AT(refusal(v), "stack underflow", f, 0);
            break;
        }
    }
}

TEST(ImageVerifier, RefusesStackDepthDifferingBetweenPaths) {
    // A KEEP_IF_x turned into JUMP_IF_x: the jump now arrives with one value fewer than the
    // path that falls through to the same target.
    bool tried = false;
    for (const Shipped& s : shipped()) {
        for (std::uint16_t f = 0; f < s.program->function_count && !tried; ++f) {
            std::vector<Instruction> code = decode(s, f);
            for (std::size_t j = 0; j < code.size() && !tried; ++j) {
                const Instruction& keep = code[j];
                if (keep.op != Opcode::KEEP_IF_FALSE && keep.op != Opcode::KEEP_IF_TRUE) {
                    continue;
                }
                Found found{&s, keep, code};
                std::uint32_t target = keep.pc + 3 + static_cast<std::uint32_t>(jump_offset(found));
                for (std::size_t k = j + 1; k < code.size(); ++k) {
                    if (code[k].pc != target) {
                        continue;
                    }
                    Opcode before = code[k - 1].op;
                    if (before == Opcode::JUMP || before == Opcode::RETURN ||
                        before == Opcode::RETURN_VALUE) {
                        break; // nothing falls through to the target
                    }
                    Opcode replaced = keep.op == Opcode::KEEP_IF_FALSE ? Opcode::JUMP_IF_FALSE
                                                                       : Opcode::JUMP_IF_TRUE;
                    auto v = patch_code(s, f, keep.pc, {op_byte(replaced)});
                    EXPECT_REFUSED_AT(refusal(v), "stack depth differs between paths", f, target);
                    tried = true;
                    break;
                }
            }
        }
    }
    EXPECT_TRUE(tried);
}

TEST(ImageVerifier, RefusesUnknownOpcode) {
    const Shipped& g = genome("t_shape");
    for (std::uint8_t byte :
         {static_cast<std::uint8_t>(isa::opcode_count), std::uint8_t{0xC3}, std::uint8_t{0xFF}}) {
        auto v = patch_code(g, 3, 0, {byte});
        EXPECT_REFUSED_AT(refusal(v), "unknown opcode", 3, 0);
    }
    // Also mid-function, right after an instruction.
    std::vector<Instruction> code = decode(g, 4);
    ASSERT_GE(code.size(), 2u);
    auto v = patch_code(g, 4, code[1].pc, {static_cast<std::uint8_t>(isa::opcode_count)});
    EXPECT_REFUSED_AT(refusal(v), "unknown opcode", 4, code[1].pc);
}

TEST(ImageVerifier, RefusesSlotIndexOutOfRange) {
    for (Opcode op : {Opcode::LOAD, Opcode::STORE, Opcode::NFIELD, Opcode::LOAD_DEFINED,
                      Opcode::NFIELD_CURRENT}) {
        auto at = find_op(op);
        ASSERT_TRUE(at) << isa::name(op);
        std::uint32_t slots = at->genome->program->slot_count;
        for (std::uint32_t slot : {slots, slots + 1, 0xFFFFu}) {
            auto v =
                patch_code(*at->genome, at->instr.function, at->instr.pc + 1, {lo(slot), hi(slot)});
            EXPECT_REFUSED_AT(refusal(v), "slot index out of range", at->instr.function,
                              at->instr.pc, << isa::name(op) << " " << slot);
        }
    }
}

TEST(ImageVerifier, RefusesNeighbourFieldOfAPrivateSlot) {
    for (Opcode op : {Opcode::NFIELD, Opcode::NFIELD_CURRENT}) {
        auto private_slot = [](const Shipped& s) {
            int slot = -1;
            for (int i = 0; i < s.program->slot_count && slot < 0; ++i) {
                slot = s.program->slots[i].broadcast ? -1 : i;
            }
            return slot;
        };
        auto at = find([&](const Shipped& s, const Instruction& i, const auto&) {
            return i.op == op && private_slot(s) >= 0;
        });
        ASSERT_TRUE(at) << isa::name(op);
        auto slot = static_cast<std::uint32_t>(private_slot(*at->genome));
        auto v =
            patch_code(*at->genome, at->instr.function, at->instr.pc + 1, {lo(slot), hi(slot)});
        EXPECT_REFUSED_AT(refusal(v), "reads a private slot of a neighbour", at->instr.function,
                          at->instr.pc, << isa::name(op));
    }
}

TEST(ImageVerifier, RefusesStoreIntoACoreSlot) {
    const Shipped& g = genome("body_limbs");
    auto at = find([](const Shipped& s, const Instruction& i, const auto&) {
        return s.name == "body_limbs" && i.op == Opcode::STORE;
    });
    ASSERT_TRUE(at);
    for (int s = 0; s < g.program->slot_count; ++s) {
        core::SlotKind kind = g.program->slots[s].kind;
        if (kind == core::SlotKind::State || kind == core::SlotKind::Relay) {
            continue;
        }
        auto slot = static_cast<std::uint32_t>(s);
        auto v = patch_code(g, at->instr.function, at->instr.pc + 1, {lo(slot), hi(slot)});
        EXPECT_REFUSED_AT(refusal(v), "stores into a slot the core owns", at->instr.function,
                          at->instr.pc, << "slot " << s);
    }
}

TEST(ImageVerifier, RefusesQueryFunctionNotEarlierThanItsCaller) {
    auto at = find([](const Shipped&, const Instruction& i, const auto&) {
        return i.op == Opcode::QUERY && i.function > 0;
    });
    ASSERT_TRUE(at);
    const Shipped& g = *at->genome;
    std::uint16_t f = at->instr.function;
    std::size_t operands = code_at(g, f, at->instr.pc) + 1;
    std::size_t filter = operands + 6;
    auto expect = [&](std::vector<std::uint8_t> v, const char* why) {
        EXPECT_REFUSED_AT(refusal(v), "query function must be an earlier value function", f,
                          at->instr.pc, << why);
    };
    // The filter: the caller itself, a later function, an earlier body function.
    std::vector<std::uint8_t> v = g.image;
    put_u16(v, filter, f);
    expect(v, "filter = the caller");
    if (f + 1 < g.program->function_count) {
        v = g.image;
        put_u16(v, filter, f + 1u);
        expect(v, "filter = a later function");
    }
    v = g.image;
    put_u16(v, filter, g.program->function_count);
    expect(v, "filter = past the last function");
    for (std::uint16_t body = 0; body < f; ++body) {
        if (g.program->functions[body].kind == core::FunctionKind::Body) {
            v = g.image;
            put_u16(v, filter, body);
            expect(v, "filter = an earlier body function");
            break;
        }
    }
    // The value function of a min/max query.
    for (const Shipped& s : shipped()) {
        for (std::uint16_t q = 0; q < s.program->function_count; ++q) {
            for (const Instruction& i : decode(s, q)) {
                std::size_t o = code_at(s, q, i.pc) + 1;
                if (i.op != Opcode::QUERY ||
                    s.image[o] < static_cast<std::uint8_t>(isa::QueryKind::Min)) {
                    continue;
                }
                v = s.image;
                put_u16(v, o + 8, q);
                EXPECT_REFUSED_AT(refusal(v), "query function must be an earlier value function", q,
                                  i.pc, << s.name << " value = the caller");
                // And a count query given a value function, a min query without one.
                v = s.image;
                v[o] = static_cast<std::uint8_t>(isa::QueryKind::Count);
                EXPECT_REFUSED_AT(refusal(v), "query value function missing or unexpected", q,
                                  i.pc);
                v = s.image;
                put_u16(v, o + 8, isa::no_function);
                EXPECT_REFUSED_AT(refusal(v), "query value function missing or unexpected", q,
                                  i.pc);
                return;
            }
        }
    }
    ADD_FAILURE() << "no shipped genome has a min/max query";
}

TEST(ImageVerifier, RefusesBadQueryOperands) {
    auto at = find_op(Opcode::QUERY);
    ASSERT_TRUE(at);
    std::size_t o = code_at(*at->genome, at->instr.function, at->instr.pc) + 1;
    std::vector<std::uint8_t> v = at->genome->image;
    v[o] = 6;
    EXPECT_REFUSED_AT(refusal(v), "unknown query kind", at->instr.function, at->instr.pc);
    v = at->genome->image;
    v[o + 1] = core::ProgramLimits::query_depth;
    EXPECT_REFUSED_AT(refusal(v), "queries nested too deeply", at->instr.function, at->instr.pc);
}

TEST(ImageVerifier, RefusesOperandIndicesOutOfRange) {
    struct Case {
        Opcode op;
        std::function<std::uint32_t(const Program&)> bad;
        const char* reason;
    };
    const std::vector<Case> cases = {
        {Opcode::PARAM, [](const Program& p) { return p.param_count; },
         "parameter index out of range"},
        {Opcode::LOCAL_GET, [](const Program& p) { return p.locals; }, "local index out of range"},
        {Opcode::LOCAL_SET, [](const Program& p) { return p.locals; }, "local index out of range"},
        {Opcode::CURRENT, [](const Program&) { return core::ProgramLimits::query_depth; },
         "query depth out of range"},
        {Opcode::FIELD, [](const Program&) { return core::ProgramLimits::fields; },
         "message field index out of range"},
        {Opcode::LINKED, [](const Program& p) { return 2u * p.port_count; },
         "port index out of range"},
        {Opcode::PORT_OPEN, [](const Program& p) { return 2u * p.port_count; },
         "port end out of range"},
        {Opcode::PORT_CLOSE, [](const Program& p) { return 2u * p.port_count; },
         "port end out of range"},
        {Opcode::SOURCE_BECOME, [](const Program& p) { return p.gradient_count; },
         "gradient index out of range"},
        {Opcode::SOURCE_STOP, [](const Program& p) { return p.gradient_count; },
         "gradient index out of range"},
        {Opcode::HANDOVER, [](const Program& p) { return p.gradient_count; },
         "gradient index out of range"},
        {Opcode::SEND, [](const Program& p) { return p.message_count; },
         "message index out of range"},
        {Opcode::MOVE, [](const Program&) { return 5u; }, "unknown motion"},
    };
    for (const Case& c : cases) {
        auto at = find_op(c.op);
        ASSERT_TRUE(at) << isa::name(c.op);
        std::uint32_t bad = c.bad(*at->genome->program);
        ASSERT_LT(bad, 256u);
        auto v = patch_code(*at->genome, at->instr.function, at->instr.pc + 1, {lo(bad)});
        EXPECT_REFUSED_AT(refusal(v), c.reason, at->instr.function, at->instr.pc,
                          << isa::name(c.op));
    }
    // LINKED on "any end of port P" with P past the last port.
    auto linked = find_op(Opcode::LINKED);
    ASSERT_TRUE(linked);
    std::uint32_t bad = isa::link_any_end_of | linked->genome->program->port_count;
    auto v = patch_code(*linked->genome, linked->instr.function, linked->instr.pc + 1, {lo(bad)});
    EXPECT_REFUSED_AT(refusal(v), "port index out of range", linked->instr.function,
                      linked->instr.pc);
}

// The first value out of range for an operand of `kind` in `p`, and the refusal it must get;
// no reason for kinds that index nothing (every case listed: a new kind needs its own).
std::pair<std::uint32_t, const char*> out_of_range(isa::OperandKind kind, const Program& p) {
    using K = isa::OperandKind;
    switch (kind) {
    case K::None:
    case K::Constant:
    case K::Query: // (RefusesBadQueryOperands)
    case K::Jump:  // (the RefusesJump... tests)
    case K::JumpOnConstant:
        return {0, nullptr};
    case K::Slot:
    case K::WritableSlot:
    case K::BroadcastSlot:
        return {p.slot_count, "slot index out of range"};
    case K::Param:
        return {p.param_count, "parameter index out of range"};
    case K::Local:
        return {p.locals, "local index out of range"};
    case K::QueryDepth:
        return {core::ProgramLimits::query_depth, "query depth out of range"};
    case K::Field:
        return {core::ProgramLimits::fields, "message field index out of range"};
    case K::Class:
        return {p.class_count, "class index out of range"};
    case K::LinkSelector:
        return {2u * p.port_count, "port index out of range"};
    case K::PortEnd:
        return {2u * p.port_count, "port end out of range"};
    case K::Gradient:
        return {p.gradient_count, "gradient index out of range"};
    case K::Message:
    case K::MessageToClasses:
        return {p.message_count, "message index out of range"};
    case K::Motion:
        return {static_cast<std::uint32_t>(isa::Motion::Halt) + 1, "unknown motion"};
    }
    return {0, nullptr};
}

TEST(ImageVerifier, RefusesEveryIndexOperandOutOfRangeByItsKind) {
    // Every opcode whose operand indexes a table (by isa.h's operand kind), found in the test
    // genomes, given the first index past that table.
    int tried = 0;
    for (int byte = 0; byte < isa::opcode_count; ++byte) {
        auto op = static_cast<Opcode>(byte);
        const isa::OpcodeInfo& info = isa::info(op);
        if (out_of_range(info.operands, Program{}).second == nullptr) {
            continue;
        }
        auto at = find_op(op);
        ASSERT_TRUE(at) << isa::name(op) << " is in no test genome";
        auto [bad, reason] = out_of_range(info.operands, *at->genome->program);
        ASSERT_LT(bad, isa::operand_bytes(info.format) == 2 ? 0x10000u : 0x100u);
        std::uint32_t pc = at->instr.pc + 1;
        auto v = isa::operand_bytes(info.format) == 2
                     ? patch_code(*at->genome, at->instr.function, pc, {lo(bad), hi(bad)})
                     : patch_code(*at->genome, at->instr.function, pc, {lo(bad)});
        EXPECT_REFUSED_AT(refusal(v), reason, at->instr.function, at->instr.pc,
                          << isa::name(op) << " " << bad);
        ++tried;
    }
    EXPECT_GE(tried, 20);
}

TEST(ImageVerifier, RefusesReturnsOfTheWrongKindOrMissing) {
    const Shipped& g = genome("chain");
    int left_on_stack = 0;
    for (std::uint16_t f = 0; f < g.program->function_count; ++f) {
        std::vector<Instruction> code = decode(g, f);
        const Instruction& last = code.back();
        bool value = g.program->functions[f].kind == core::FunctionKind::Value;
        ASSERT_EQ(last.op, value ? Opcode::RETURN_VALUE : Opcode::RETURN);
        auto v =
            patch_code(g, f, last.pc, {op_byte(value ? Opcode::RETURN : Opcode::RETURN_VALUE)});
        EXPECT_REFUSED_AT(refusal(v), value ? "return of the wrong kind" : "stack underflow", f,
                          last.pc);
        if (!value) {
            // SENDER instead of the final RETURN: runs off the end.
            v = patch_code(g, f, last.pc, {op_byte(Opcode::SENDER)});
            EXPECT_REFUSED_AT(refusal(v), "function does not end with a return", f,
                              g.program->functions[f].code_bytes);
        } else {
            // Extra values on the stack at the return: `LOAD/PARAM/PUSH x; RETURN_VALUE`
            // with the first instruction's bytes all PHASE (each pushes one value).
            if (code.size() == 2) {
                v = g.image;
                for (std::uint32_t b = 0; b < code[0].size; ++b) {
                    v.at(code_at(g, f, b)) = op_byte(Opcode::PHASE);
                }
                EXPECT_REFUSED_AT(refusal(v), "values left on the stack at return", f, last.pc);
                ++left_on_stack;
            }
        }
    }
    EXPECT_GT(left_on_stack, 0);
}

TEST(ImageVerifier, RefusesBadHeaders) {
    const Shipped& g = genome("branched");
    std::vector<std::uint8_t> v = g.image;
    v[0] = 'X';
    EXPECT_EQ(refusal(v, false).reason, "not a devo image (bad magic)");
    v = g.image;
    put_u16(v, 4, 1);
    EXPECT_EQ(refusal(v, false).reason, "unsupported image format version");
    v = g.image;
    put_u16(v, 6, 1);
    fix_up(v);
    EXPECT_EQ(refusal(v, false).reason, "reserved header bytes are not zero");
    v = g.image;
    v[12] ^= 1; // the source hash is under the checksum too
    EXPECT_EQ(refusal(v, false).reason, "image checksum mismatch (corrupted in transit?)");
    v = g.image;
    put_u32(v, 8, static_cast<std::uint32_t>(v.size() + 1));
    EXPECT_EQ(refusal(v, false).reason, "image size does not match its header");
    v = g.image;
    v[16] ^= 1;
    EXPECT_EQ(refusal(v, false).reason, "image checksum mismatch (corrupted in transit?)");
    v = g.image;
    v.back() ^= 0x40;
    EXPECT_EQ(refusal(v, false).reason, "image checksum mismatch (corrupted in transit?)");
    for (std::size_t length : {0, 3, 4, 19}) {
        v.assign(g.image.begin(), g.image.begin() + static_cast<std::ptrdiff_t>(length));
        Refusal r = refusal(v, false);
        EXPECT_EQ(r.reason, "image truncated") << length;
        EXPECT_EQ(r.offset, 0u);
    }
    v.assign(g.image.begin(), g.image.end() - 1);
    EXPECT_EQ(refusal(v, false).reason, "image size does not match its header");
    EXPECT_EQ(refusal(v).reason, "line table truncated");
    v = g.image;
    v.push_back(0);
    EXPECT_EQ(refusal(v).reason, "trailing bytes after the line table");
    // A name longer than the image.
    v.assign(g.image.begin(), g.image.begin() + 22);
    v[20] = 200;
    EXPECT_EQ(refusal(v).reason, "image truncated");
}

TEST(ImageVerifier, RefusesBadTables) {
    const Shipped& g = genome("body_limbs");
    const Layout& l = g.layout;
    const Program& p = *g.program;
    auto with = [&](std::size_t at, std::initializer_list<std::uint8_t> bytes) {
        std::vector<std::uint8_t> v = g.image;
        for (std::uint8_t b : bytes) {
            v.at(at++) = b;
        }
        return refusal(v).reason;
    };
    EXPECT_EQ(with(l.params, {core::ProgramLimits::params + 1}),
              "too many parameters for this target");
    EXPECT_EQ(with(l.slots, {core::ProgramLimits::slots + 1}), "too many slots for this target");
    // Parameter 0's default one past its high end.
    std::uint32_t past = static_cast<std::uint32_t>(p.params[0].high) + 1;
    EXPECT_EQ(with(l.params + 2, {lo(past), hi(past), lo(past >> 16), hi(past >> 16)}),
              "parameter default outside its range");
    // Slot 0: an unknown kind, low above high, an initial value outside the range, too wide.
    EXPECT_EQ(with(l.slots + 1, {9}), "bad slot");
    EXPECT_EQ(with(l.slots + 1 + 2, {0xFF, 0xFF, 0xFF, 0x7F}), "bad slot");
    const std::size_t slot1 = l.slots + 1 + 17;
    if (p.slots[1].kind == core::SlotKind::State) {
        std::uint32_t above = static_cast<std::uint32_t>(p.slots[1].high) + 1;
        EXPECT_EQ(with(slot1 + 10, {lo(above), hi(above), lo(above >> 16), hi(above >> 16)}),
                  "slot initial value outside its range");
    }
    EXPECT_EQ(with(slot1 + 16, {33}), "slot wider than 32 bits");
    // A broadcast slot one bit too narrow, one bit past the record.
    int broadcast = -1;
    for (int s = 0; s < p.slot_count && broadcast < 0; ++s) {
        broadcast = p.slots[s].broadcast && p.slots[s].bit_width > 1 ? s : -1;
    }
    ASSERT_GE(broadcast, 0);
    const std::size_t bslot = l.slots + 1 + 17u * static_cast<std::size_t>(broadcast);
    EXPECT_EQ(with(bslot + 16, {static_cast<std::uint8_t>(p.slots[broadcast].bit_width - 1)}),
              "broadcast slot too narrow for its range");
    std::uint32_t off = p.broadcast_bits - p.slots[broadcast].bit_width + 1u;
    EXPECT_EQ(with(bslot + 14, {lo(off), hi(off)}), "broadcast slot outside the record");
    EXPECT_EQ(with(l.broadcast_bits, {0x01, 0x02}), "broadcast record too large for this target");
    // Messages, handlers, rules, functions.
    ASSERT_GT(p.message_count, 0);
    EXPECT_EQ(with(l.messages, {core::ProgramLimits::messages + 1}),
              "too many messages for this target");
    EXPECT_EQ(with(l.messages + 1, {core::ProgramLimits::fields + 1}),
              "too many message fields for this target");
    ASSERT_GT(p.handler_count, 0);
    EXPECT_EQ(with(l.handlers + 1, {p.message_count}), "handler for an unknown message");
    EXPECT_EQ(with(l.handlers + 2, {p.phase_count}), "handler in an unknown phase");
    ASSERT_GT(p.rule_count, 0);
    EXPECT_EQ(with(l.rules + 3, {p.phase_count}), "rule in an unknown phase");
    EXPECT_EQ(with(l.rules + 1, {lo(p.function_count), hi(p.function_count)}),
              "function index out of range");
    EXPECT_EQ(with(l.rules + 1, {0xFF, 0xFF}), "required function missing");
    // A rule calling a value function; a class condition calling a body function.
    std::uint16_t value_fn = 0, body_fn = 0;
    while (p.functions[value_fn].kind != core::FunctionKind::Value) {
        ++value_fn;
    }
    while (p.functions[body_fn].kind != core::FunctionKind::Body) {
        ++body_fn;
    }
    EXPECT_EQ(with(l.rules + 1, {lo(value_fn), hi(value_fn)}), "function of the wrong kind");
    EXPECT_EQ(with(l.classes + 1, {lo(body_fn), hi(body_fn)}), "function of the wrong kind");
    EXPECT_EQ(with(l.phases, {core::ProgramLimits::phases + 1}),
              "too many phases or roles for this target");
    EXPECT_EQ(with(l.locals, {core::ProgramLimits::locals + 1}), "too many locals for this target");
    EXPECT_EQ(with(l.functions, {lo(core::ProgramLimits::functions + 1),
                                 hi(core::ProgramLimits::functions + 1)}),
              "too many functions for this target");
    EXPECT_EQ(with(l.functions + 2 + 8, {2}), "bad function kind");
    // Function 0's code one byte longer than the code section holds after it.
    std::uint32_t longer = p.code_bytes - p.functions[0].code_offset + 1;
    EXPECT_EQ(
        with(l.functions + 2 + 4, {lo(longer), hi(longer), lo(longer >> 16), hi(longer >> 16)}),
        "function code outside the code section");
    EXPECT_EQ(with(l.functions + 2 + 4, {0, 0, 0, 0}), "function code outside the code section");
    // Spring parameter and gradient/relay/port cross references.
    EXPECT_EQ(with(l.classes + 1 + 3, {1, p.param_count, 0, 0, 0}),
              "spring parameter index out of range");
    ASSERT_GT(p.gradient_count, 0);
    EXPECT_EQ(with(l.gradients + 1, {p.slot_count}), "slot index out of range");
    EXPECT_EQ(with(l.gradients + 1, {p.gradients[0].source_slot}), "bad gradient");
    EXPECT_EQ(with(l.gradients + 1 + 10, {0, 0, 0, 0}), "bad gradient"); // limit 0
    ASSERT_GT(p.relay_count, 0);
    EXPECT_EQ(with(l.relays + 1, {p.gradients[0].value_slot}), "bad relay");
    const Shipped& chain = genome("chain");
    std::vector<std::uint8_t> v = chain.image;
    v.at(chain.layout.ports + 1) = 0; // capacity 0
    EXPECT_EQ(refusal(v).reason, "bad port");
    v = chain.image;
    v.at(chain.layout.ports + 1 + 1) = chain.program->gradients[0].value_slot; // not a port end
    EXPECT_EQ(refusal(v).reason, "bad port");
}

// ---------------------------------------------------------------- what the core itself keeps
//
// Images the verifier must refuse (or the core must run safely) because of what the agent
// core does with them, not what the code does: the core reads neighbours' records at the bit
// fields of gradient, relay and port slots, writes 0, 1, 2 into slots it owns, and runs
// queries inside queries.

// `g`'s image with slot `slot`'s bytes at `field` (offset in the 17-byte entry) replaced.
std::vector<std::uint8_t> patch_slot(const Shipped& g, int slot, std::size_t field,
                                     std::initializer_list<std::uint8_t> bytes) {
    std::vector<std::uint8_t> v = g.image;
    std::size_t at = g.layout.slots + 1 + 17u * static_cast<std::size_t>(slot) + field;
    for (std::uint8_t b : bytes) {
        v.at(at++) = b;
    }
    return v;
}

constexpr std::size_t slot_broadcast = 1, slot_low = 2, slot_high = 6, slot_bit_offset = 14,
                      slot_bit_width = 16;

std::vector<std::uint8_t> le32(std::int32_t value) {
    auto u = static_cast<std::uint32_t>(value);
    return {lo(u), hi(u), lo(u >> 16), hi(u >> 16)};
}

// Loads `v` fixed up; if the verifier accepts it, runs it and returns the first violation.
std::string accepted_and_then(std::vector<std::uint8_t> v) {
    fix_up(v);
    auto program = std::make_unique<Program>();
    VerifyError error = load(v, *program);
    if (!error.ok()) {
        return "";
    }
    violation_detail.clear();
    const char* violation = run_world(*program, world_steps);
    return std::string("accepted") +
           (violation ? std::string(", then: ") + violation + ": " + violation_detail
                      : std::string(" and ran within bounds"));
}

TEST(ImageCore, RefusesPrivateSlotsTheCoreReadsFromNeighbours) {
    // A gradient value, relay or port end slot that is not broadcast, with its bit field far
    // outside the 64-byte record: the core still reads it from every neighbour's record
    // (update_gradient, update_relay, request_links), 8 KB past the record.
    int tried = 0;
    for (const Shipped& s : shipped()) {
        for (int slot = 0; slot < s.program->slot_count; ++slot) {
            core::SlotKind kind = s.program->slots[slot].kind;
            if (kind != core::SlotKind::GradientValue && kind != core::SlotKind::Relay &&
                kind != core::SlotKind::PortEnd) {
                continue;
            }
            std::vector<std::uint8_t> v = patch_slot(s, slot, slot_broadcast, {0});
            put_u16(v, s.layout.slots + 1 + 17u * static_cast<std::size_t>(slot) + slot_bit_offset,
                    0xFFF0);
            Refusal r = refusal(v);
            if (r.reason.empty()) {
                ADD_FAILURE() << s.name << ": private " << slot_kind_name(kind) << " slot " << slot
                              << " at bit 65520 accepted (the core reads it from neighbours' "
                                 "records: out of bounds)";
            }
            ++tried;
        }
    }
    EXPECT_GT(tried, 0);
}

TEST(ImageCore, RefusesCoreSlotRangesWithoutTheValuesTheCoreWrites) {
    // The core writes 0 into a source's gradient value, 0/1 into source flags and 0/1/2 into
    // port ends: declared ranges without those values are broken by the core itself.
    const Shipped& g = genome("chain");
    const Program& p = *g.program;
    int tried = 0;
    for (int slot = 0; slot < p.slot_count; ++slot) {
        std::vector<std::uint8_t> v;
        std::string what;
        switch (p.slots[slot].kind) {
        case core::SlotKind::GradientValue: {
            auto low = le32(1);
            v = patch_slot(g, slot, slot_low, {low[0], low[1], low[2], low[3]});
            what = "gradient value 1..";
            break;
        }
        case core::SlotKind::SourceFlag:
            v = patch_slot(g, slot, slot_high, {0, 0, 0, 0});
            what = "source flag 0..0";
            break;
        case core::SlotKind::PortEnd:
            v = patch_slot(g, slot, slot_high, {1, 0, 0, 0});
            what = "port end 0..1";
            break;
        default:
            continue;
        }
        ++tried;
        std::string outcome = accepted_and_then(v);
        EXPECT_EQ(outcome, "") << "slot " << slot << " as " << what << ": " << outcome;
    }
    EXPECT_GT(tried, 0);
}

TEST(ImageCore, RefusesOverlappingBroadcastFields) {
    // Two broadcast slots sharing bits: the record cannot carry both, and neighbours decode
    // values outside the declared ranges (relays then take them on).
    const Shipped& g = genome("chain");
    const Program& p = *g.program;
    int first = -1, second = -1;
    for (int s = 0; s < p.slot_count; ++s) {
        if (!p.slots[s].broadcast || p.slots[s].bit_width == 0) {
            continue;
        }
        (first < 0 ? first : second) = s;
        if (second >= 0) {
            break;
        }
    }
    ASSERT_GE(second, 0);
    std::vector<std::uint8_t> v = g.image;
    put_u16(v, g.layout.slots + 1 + 17u * static_cast<std::size_t>(second) + slot_bit_offset,
            p.slots[first].bit_offset);
    if (p.slots[second].bit_width > p.slots[first].bit_width) {
        v.at(g.layout.slots + 1 + 17u * static_cast<std::size_t>(second) + slot_bit_width) =
            p.slots[first].bit_width; // (still wide enough? the verifier says)
    }
    EXPECT_FALSE(refusal(v).reason.empty()) << "slot " << second << " moved onto slot " << first
                                            << "'s bits was accepted: " << accepted_and_then(v);
}

// A program built by hand with `levels` queries nested in one another: a rule counts the
// neighbours for which f(levels-1) holds, which counts those for which f(levels-2) holds, ...
// down to f0 (true). Query i below the rule uses depth i, as the compiler would.
ir::Module nested_queries(int levels) {
    ir::Module m;
    m.name = "nested";
    m.phases = {"main"};
    m.enter_phase = {isa::no_function};
    ir::Function truth{"true", ir::FunctionKind::Value, {}, 0};
    truth.code = {{Opcode::PUSH_SMALL, 1}, {Opcode::RETURN_VALUE}};
    m.functions.push_back(truth);
    m.classes.push_back({"all", 0, false, false, {}, {}});
    for (int i = 1; i <= levels; ++i) {
        bool rule = i == levels;
        ir::Function f{"q" + std::to_string(i),
                       rule ? ir::FunctionKind::Body : ir::FunctionKind::Value,
                       {},
                       0};
        auto depth = static_cast<std::uint8_t>(std::min(levels - i, 2));
        f.code = {{Opcode::QUERY, static_cast<std::int32_t>(isa::QueryKind::Count),
                   isa::all_classes, static_cast<std::uint16_t>(i - 1), isa::no_function, depth,
                   0}};
        if (rule) {
            f.code.push_back({Opcode::POP});
            f.code.push_back({Opcode::RETURN});
        } else {
            f.code.push_back({Opcode::RETURN_VALUE});
        }
        m.functions.push_back(f);
    }
    m.rules.push_back({"outer", static_cast<std::uint16_t>(levels), ir::every_phase});
    return m;
}

TEST(ImageCore, RefusesQueriesNestedBeyondTheLimit) {
    // Each QUERY names its depth (< 3) and calls only earlier functions; the real nesting,
    // along the chain of sub-functions, must be bounded too: 3 levels is what the language
    // makes, 159 would run 16^159 neighbour visits per call and recurse 159 interpreter
    // frames deep on a 1 KB robot stack.
    Program program;
    for (int levels = 1; levels <= core::ProgramLimits::query_depth; ++levels) {
        std::vector<std::uint8_t> image = encode_image(nested_queries(levels));
        VerifyError error = load(image, program);
        ASSERT_TRUE(error.ok()) << levels << " levels: " << error.reason;
        EXPECT_EQ(run_world(program, 2), nullptr);
    }
    for (int levels : {core::ProgramLimits::query_depth + 1, 159}) {
        std::vector<std::uint8_t> image = encode_image(nested_queries(levels));
        VerifyError error = load(image, program);
        EXPECT_FALSE(error.ok()) << levels << " nested queries accepted";
    }
}

TEST(ImageCore, RunsNoEnterFunctionWithoutPhases) {
    // A program without phases: the core must not run an `on enter` for phase 0 (there is
    // none; enter_phase[0] is not part of the image). Function 0 here stores 5 into a slot.
    ir::Module m;
    m.name = "no_phases";
    m.slots.push_back({"s", ir::SlotKind::State, false, 0, 5, 0});
    ir::Function f{"store", ir::FunctionKind::Body, {}, 0};
    f.code = {{Opcode::PUSH_SMALL, 5}, {Opcode::STORE, 0}, {Opcode::RETURN}};
    m.functions.push_back(f);
    std::vector<std::uint8_t> image = encode_image(m);
    Program program;
    VerifyError error = load(image, program);
    ASSERT_TRUE(error.ok()) << error.reason;
    ASSERT_EQ(program.phase_count, 0);
    core::Interpreter vm(program);
    auto agent = std::make_unique<core::Agent>();
    agent->start(program, vm, 0, 0, 1, nullptr);
    agent->step();
    EXPECT_EQ(agent->slot(0), 0) << "function 0 ran as the enter function of a phase that "
                                    "the image does not have";
}

TEST(ImageCore, CurrentOutsideItsQueryIsDeterministic) {
    // CURRENT 1 in a rule, where no query at depth 1 is running: whatever it gives (or the
    // verifier refuses it), it must not be the agent's uninitialised memory. Two agents
    // default-constructed over memory filled with different bytes must agree.
    ir::Module m;
    m.name = "current";
    m.phases = {"main"};
    m.enter_phase = {isa::no_function};
    m.slots.push_back({"s", ir::SlotKind::State, false, INT32_MIN, INT32_MAX, 0});
    ir::Function f{"rule", ir::FunctionKind::Body, {}, 0};
    f.code = {{Opcode::CURRENT, 1}, {Opcode::STORE, 0}, {Opcode::RETURN}};
    m.functions.push_back(f);
    m.rules.push_back({"rule", 0, ir::every_phase});
    std::vector<std::uint8_t> image = encode_image(m);
    Program program;
    VerifyError error = load(image, program);
    if (!error.ok()) {
        SUCCEED() << "refused: " << error.reason;
        return;
    }
    core::Interpreter vm(program);
    std::int32_t seen[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
        auto memory = std::make_unique<std::byte[]>(sizeof(core::Agent));
        std::memset(memory.get(), i == 0 ? 0x00 : 0xAB, sizeof(core::Agent));
        auto* agent = new (memory.get()) core::Agent; // default-initialised, like a local
        agent->start(program, vm, 0, 0, 1, nullptr);
        agent->step();
        seen[i] = agent->slot(0);
        agent->~Agent();
    }
    EXPECT_EQ(seen[0], seen[1]) << "CURRENT 1 outside a query read uninitialised agent memory";
}

// The host's class memo keeps a neighbour's class while its id, the fields of its record that
// the conditions read and this agent are unchanged. The language cannot write a condition that
// reads anything else of the neighbours, but an image can: another neighbour's field (PUSH_SMALL 0;
// NFIELD), or n's place in the table (CURRENT 0 compared as a number). Such a condition must turn
// the memo off, so that every class is that of an agent without the memo (as on the robot), step
// after step.
TEST(ImageCore, ClassMemoNeverKeepsAStaleClass) {
    struct Case {
        const char* what;
        std::vector<ir::Instr> condition;
    };
    const Case cases[] = {
        {"the first neighbour's field",
         {{Opcode::PUSH_SMALL, 0},
          {Opcode::NFIELD, 0},
          {Opcode::EQ_SMALL, 2},
          {Opcode::RETURN_VALUE}}},
        {"n's place in the table",
         {{Opcode::CURRENT, 0}, {Opcode::EQ_SMALL, 1}, {Opcode::RETURN_VALUE}}},
        {"n's own field (memoised, and right)",
         {{Opcode::NFIELD_CURRENT, 0}, {Opcode::EQ_SMALL, 2}, {Opcode::RETURN_VALUE}}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        ir::Module m;
        m.name = "memo";
        m.phases = {"main"};
        m.enter_phase = {isa::no_function};
        m.slots.push_back({"s", ir::SlotKind::State, true, 0, 3, 0, 0, 2});
        m.broadcast_bits = 2;
        ir::Function condition{"condition", ir::FunctionKind::Value, c.condition, 0};
        ir::Function otherwise{"otherwise",
                               ir::FunctionKind::Value,
                               {{Opcode::PUSH_SMALL, 1}, {Opcode::RETURN_VALUE}},
                               0};
        m.functions = {condition, otherwise};
        m.classes.push_back({"picked", 0, true, false, {}, {}});
        m.classes.push_back({"rest", 1, true, false, {}, {}});
        std::vector<std::uint8_t> image = encode_image(m);
        Program program;
        VerifyError error = load(image, program);
        ASSERT_TRUE(error.ok()) << error.reason;
        core::Interpreter vm(program);
        devo::testing::WithoutMemo plain(vm, devo::testing::WithoutMemo::Classes);
        auto memoised = std::make_unique<core::Agent>();
        auto reference = std::make_unique<core::Agent>();
        memoised->start(program, vm, 0, 0, 1, nullptr);
        reference->start(program, plain, 0, 0, 1, nullptr);
        // Neighbours {10: s}, in id order; between steps one record changes, or one joins.
        const std::vector<std::vector<std::pair<core::AgentId, std::int32_t>>> rounds = {
            {{10, 0}, {20, 2}},
            {{10, 2}, {20, 2}},
            {{5, 0}, {10, 2}, {20, 2}},
            {{5, 2}, {10, 2}, {20, 2}},
            {{10, 0}, {20, 2}}};
        for (std::size_t r = 0; r < rounds.size(); ++r) {
            std::vector<core::Neighbour> table;
            for (auto [id, value] : rounds[r]) {
                core::Neighbour n{};
                n.id = id;
                core::write_record(program, n.record, 0, value);
                table.push_back(n);
            }
            for (core::Agent* a : {memoised.get(), reference.get()}) {
                a->set_neighbours(table.data(), static_cast<int>(table.size()));
                a->step();
            }
            for (std::size_t k = 0; k < table.size(); ++k) {
                EXPECT_EQ(memoised->neighbour(static_cast<int>(k)).neighbour_class,
                          reference->neighbour(static_cast<int>(k)).neighbour_class)
                    << "round " << r << ", neighbour " << table[k].id;
            }
        }
    }
}

TEST(ImageCore, ShippedGenomesMemoiseTheirClasses) {
    // The memo's whitelist admits what the compiler emits for every shipped genome's classes.
    for (const char* name : {"branched", "chain", "t_shape", "body_limbs"}) {
        const Shipped& s = genome(name);
        core::Interpreter vm(*s.program);
        auto agent = std::make_unique<core::Agent>();
        agent->start(*s.program, vm, 0, 0, 1, nullptr);
        EXPECT_TRUE(agent->memoises_classes()) << name;
    }
}

TEST(ImageCore, SpringsWithExtremeLengthsAndStiffnesses) {
    // Spring constants are literals or parameters the verifier does not bound: at their
    // extremes the motion stage must still compute without overflow (UBSan, with
    // halt_on_error as ctest sets it, catches a signed overflow here).
    for (std::int32_t extreme : {INT32_MIN, INT32_MAX, -1}) {
        for (bool as_param : {false, true}) {
            ir::Module m;
            m.name = "springs";
            m.phases = {"main"};
            m.enter_phase = {isa::no_function};
            m.params.push_back(
                {"L", ir::ParamKind::Real, 0, std::min(extreme, 0), std::max(extreme, 0)});
            ir::Function truth{"true", ir::FunctionKind::Value, {}, 0};
            truth.code = {{Opcode::PUSH_SMALL, 1}, {Opcode::RETURN_VALUE}};
            m.functions.push_back(truth);
            ir::SpringOperand length{as_param, as_param ? 0 : extreme};
            ir::SpringOperand stiffness{false, extreme};
            m.classes.push_back({"all", 0, true, true, stiffness, length});
            std::vector<std::uint8_t> image = encode_image(m);
            Program program;
            VerifyError error = load(image, program);
            if (!error.ok()) {
                continue; // refusing them is fine too
            }
            EXPECT_EQ(run_world(program, world_steps), nullptr) << extreme << " " << as_param;
        }
    }
}

} // namespace
