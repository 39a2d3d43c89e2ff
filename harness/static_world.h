// Test and benchmark support: compiles a genome and runs agent cores on a fixed neighbour graph in
// synchronous rounds (no motion), the way the thesis's static-agent figures are drawn.
#pragma once

#include "compiler/bytecode.h"
#include "compiler/cpp_engine.h"
#include "compiler/pipeline.h"
#include "harness/files.h"
#include "runtime/core/agent.h"
#include "runtime/core/vm.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace devo::testing {

// The engine genome tests run on: DEVO_TEST_ENGINE=vm (the default) or cpp. ctest runs every
// genome test once per engine.
enum class Engine { Vm, Cpp };
inline Engine test_engine() {
    const char* name = std::getenv("DEVO_TEST_ENGINE");
    if (name == nullptr || std::string(name) == "vm") {
        return Engine::Vm;
    }
    if (std::string(name) == "cpp") {
        return Engine::Cpp;
    }
    throw std::runtime_error(std::string("DEVO_TEST_ENGINE: unknown engine ") + name);
}

// A genome compiled to a verified program, with its interpreter and, when the tests run on
// the generated C++, that engine; `code` is the engine the tests use.
// An engine as `code`, but without the host's memos (the class memo, the replay of steps at
// rest, or both): every condition and every step runs, as on the robot. Tests compare runs
// with and without them.
class WithoutMemo final : public core::GenomeCode {
  public:
    enum Off { Classes = 1, Steps = 2, Both = 3 };
    explicit WithoutMemo(const core::GenomeCode& code, Off off = Both) : code_(code), off_(off) {}
    std::int32_t call(core::Agent& agent, std::uint16_t function) const override {
        return code_.call(agent, function);
    }
    bool memoise_classes() const override {
        return (off_ & Classes) == 0 && code_.memoise_classes();
    }
    bool memoise_steps() const override { return (off_ & Steps) == 0 && code_.memoise_steps(); }

  private:
    const core::GenomeCode& code_;
    Off off_;
};

struct CompiledGenome {
    std::vector<std::uint8_t> image;
    std::unique_ptr<core::Program> program;
    std::unique_ptr<core::Interpreter> vm;
    std::unique_ptr<CppEngine> cpp;
    const core::GenomeCode* code = nullptr;
    ir::Module module;

    int slot(const std::string& name) const {
        for (std::size_t i = 0; i < module.slots.size(); ++i) {
            if (module.slots[i].name == name) {
                return static_cast<int>(i);
            }
        }
        throw std::runtime_error("no slot " + name);
    }
    int param(const std::string& name) const {
        for (std::size_t i = 0; i < module.params.size(); ++i) {
            if (module.params[i].name == name) {
                return static_cast<int>(i);
            }
        }
        throw std::runtime_error("no param " + name);
    }
    // The genome's default parameters with some set by name (ints as written).
    std::vector<std::int32_t>
    params(std::initializer_list<std::pair<const char*, std::int32_t>> set) const {
        std::vector<std::int32_t> out;
        for (const auto& p : module.params) {
            out.push_back(p.value);
        }
        for (const auto& [name, value] : set) {
            out[static_cast<std::size_t>(param(name))] = value;
        }
        return out;
    }
    int role(const std::string& name) const {
        for (std::size_t i = 0; i < module.roles.size(); ++i) {
            if (module.roles[i] == name) {
                return static_cast<int>(i);
            }
        }
        throw std::runtime_error("no role " + name);
    }
};

inline CompiledGenome compile_text(const std::string& name, const std::string& text,
                                   Engine engine = test_engine()) {
    devo::CompiledGenome compiled = devo::compile_text(name, text);
    if (!compiled.complete()) {
        throw std::runtime_error(render(*compiled.diagnostics));
    }
    CompiledGenome out;
    out.module = std::move(compiled.module);
    out.image = std::move(compiled.image);
    out.program = std::move(compiled.program);
    out.vm = std::make_unique<core::Interpreter>(*out.program);
    out.code = out.vm.get();
    if (engine == Engine::Cpp) {
        std::string reason;
        out.cpp = CppEngine::load(*out.program, {}, reason);
        if (!out.cpp) {
            throw std::runtime_error("generated C++ engine: " + reason);
        }
        out.code = &out.cpp->code();
    }
    return out;
}

inline CompiledGenome compile_file(const std::string& path, Engine engine = test_engine()) {
    std::string error;
    auto source = read_source(path, error);
    if (!source) {
        throw std::runtime_error(path + ": " + error);
    }
    return compile_text(path, source->text(), engine);
}

// Agents at fixed positions; `edges` is the neighbour graph (undirected).
class StaticWorld {
  public:
    struct Position {
        double x;
        double y;
    };

    StaticWorld(const CompiledGenome& genome, std::vector<Position> positions,
                std::vector<std::pair<int, int>> edges, std::vector<int> roles,
                std::vector<std::int32_t> params = {}, std::uint32_t seed = 1)
        : genome_(genome), positions_(std::move(positions)), agents_(positions_.size()) {
        for (auto [a, b] : edges) {
            adjacent_[a].insert(b);
            adjacent_[b].insert(a);
        }
        if (params.empty()) {
            for (const auto& p : genome.module.params) {
                params.push_back(p.value);
            }
        }
        params_ = params;
        for (std::size_t i = 0; i < agents_.size(); ++i) {
            agents_[i].start(*genome.program, *genome.code, static_cast<core::AgentId>(i),
                             static_cast<std::uint8_t>(roles[i]), seed, params_.data());
        }
    }

    void cut(int a, int b) {
        adjacent_[a].erase(b);
        adjacent_[b].erase(a);
    }
    void join(int a, int b) {
        adjacent_[a].insert(b);
        adjacent_[b].insert(a);
    }

    // One synchronous round: everyone senses the previous round's broadcasts and messages.
    void step() {
        std::vector<std::vector<std::uint8_t>> records;
        for (auto& agent : agents_) {
            const std::uint8_t* r = agent.record();
            records.emplace_back(r, r + core::ProgramLimits::broadcast_bytes);
        }
        std::vector<core::Message> mail;
        for (auto& agent : agents_) {
            for (int i = 0; i < agent.outbox_size(); ++i) {
                mail.push_back(agent.outbox(i));
            }
        }
        std::stable_sort(mail.begin(), mail.end(),
                         [](const auto& a, const auto& b) { return a.from < b.from; });
        for (std::size_t i = 0; i < agents_.size(); ++i) {
            std::vector<core::Neighbour> table;
            for (int j : adjacent_[static_cast<int>(i)]) {
                core::Neighbour n{};
                n.id = static_cast<core::AgentId>(j);
                double dx = positions_[j].x - positions_[i].x;
                double dy = positions_[j].y - positions_[i].y;
                n.angle = static_cast<std::int32_t>(
                    std::lround(std::atan2(dy, dx) / (2 * M_PI) * 65536.0));
                n.distance = static_cast<std::int32_t>(std::lround(std::hypot(dx, dy) * 1000.0));
                std::copy(records[j].begin(), records[j].end(), n.record);
                table.push_back(n);
            }
            agents_[i].set_neighbours(table.data(), static_cast<int>(table.size()));
        }
        for (const auto& m : mail) {
            // As in the simulator: link answers and handovers reach their addressee wherever
            // it is.
            bool relayed = core::delivered_out_of_contact(m.kind);
            bool in_contact = adjacent_[m.from].count(m.to) != 0;
            if (m.to < agents_.size() && (in_contact || relayed)) {
                agents_[m.to].deliver(m);
            }
        }
        for (auto& agent : agents_) {
            agent.step();
        }
    }
    void run(int steps) {
        for (int i = 0; i < steps; ++i) {
            step();
        }
    }
    void set_phase(std::uint8_t phase) {
        for (auto& agent : agents_) {
            agent.set_phase(phase);
        }
    }

    core::Agent& agent(int i) { return agents_[static_cast<std::size_t>(i)]; }
    int size() const { return static_cast<int>(agents_.size()); }
    std::int32_t value(int agent, const std::string& slot) {
        return agents_[static_cast<std::size_t>(agent)].slot(genome_.slot(slot));
    }

    // The peer linked to `agent` on port `port`'s end (0 in, 1 out), or -1.
    std::vector<int> linked(int agent, int port, int end) {
        std::vector<int> out;
        const core::Agent& a = agents_[static_cast<std::size_t>(agent)];
        for (int l = 0; l < a.link_count(); ++l) {
            if (a.link(l).port == port && a.link(l).end == end) {
                out.push_back(a.link(l).peer);
            }
        }
        return out;
    }

  private:
    const CompiledGenome& genome_;
    std::vector<Position> positions_;
    std::vector<core::Agent> agents_;
    std::map<int, std::set<int>> adjacent_;
    std::vector<std::int32_t> params_;
};

} // namespace devo::testing
