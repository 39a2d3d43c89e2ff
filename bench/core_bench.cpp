// Agent steps per second on each engine (the VM and the generated C++): one whole core step (sense,
// fields, handlers, rules, links, motion, broadcast) of a grown structure, each agent seeing 6 or
// 12 neighbours.
#include "harness/static_world.h"

#include <benchmark/benchmark.h>

namespace {

using devo::testing::CompiledGenome;
using devo::testing::Engine;
using devo::testing::StaticWorld;

// A clique of neighbours + 1 agents on a circle (so each sees `neighbours` others), grown for
// 150 steps from one seed so that the benchmark times steady-state work. On a static clique a
// grown structure is at rest, so unless `replay`, every step runs (the host's step memo off):
// that times the engine; with `replay` it times the replay of steps at rest.
struct Setup {
    CompiledGenome genome;
    std::unique_ptr<devo::testing::WithoutMemo> without;
    std::unique_ptr<StaticWorld> world;

    Setup(const std::string& file, Engine engine, int neighbours,
          const std::vector<std::string>& roles, bool replay) {
        genome =
            devo::testing::compile_file(std::string(DEVO_SOURCE_DIR) + "/genomes/" + file, engine);
        if (!replay) {
            without = std::make_unique<devo::testing::WithoutMemo>(
                *genome.code, devo::testing::WithoutMemo::Steps);
            genome.code = without.get();
        }
        int agents = neighbours + 1;
        std::vector<StaticWorld::Position> positions;
        std::vector<std::pair<int, int>> edges;
        std::vector<int> role_of;
        for (int i = 0; i < agents; ++i) {
            double angle = 2 * M_PI * i / agents;
            positions.push_back({1.5 * std::cos(angle), 1.5 * std::sin(angle)});
            role_of.push_back(genome.role(roles[static_cast<std::size_t>(i) % roles.size()]));
            for (int j = i + 1; j < agents; ++j) {
                edges.emplace_back(i, j);
            }
        }
        world = std::make_unique<StaticWorld>(genome, positions, edges, role_of);
        world->run(150);
    }
};

void agent_steps(benchmark::State& state, const std::string& file, Engine engine,
                 const std::vector<std::string>& roles, int phase, bool replay) {
    Setup setup(file, engine, static_cast<int>(state.range(0)), roles, replay);
    if (phase > 0) {
        setup.world->set_phase(static_cast<std::uint8_t>(phase));
        setup.world->run(50);
    }
    // Time the core alone: each agent keeps the neighbour table and inbox of its last round.
    std::vector<devo::core::Agent> agents;
    for (int a = 0; a < setup.world->size(); ++a) {
        agents.push_back(setup.world->agent(a));
    }
    std::vector<std::vector<devo::core::Neighbour>> tables(agents.size());
    for (std::size_t a = 0; a < agents.size(); ++a) {
        for (int n = 0; n < agents[a].neighbour_count(); ++n) {
            const devo::core::NeighbourEntry& entry = agents[a].neighbour(n);
            devo::core::Neighbour& kept = tables[a].emplace_back();
            kept = {entry.id, entry.neighbour_class, entry.angle, entry.distance, {}};
            devo::core::copy_record(kept.record, agents[a].neighbour_record(n),
                                    agents[a].program().broadcast_bytes());
        }
    }
    std::int64_t steps = 0;
    for (auto _ : state) {
        for (std::size_t a = 0; a < agents.size(); ++a) {
            agents[a].set_neighbours(tables[a].data(), static_cast<int>(tables[a].size()));
            agents[a].step();
            benchmark::DoNotOptimize(agents[a].motion());
        }
        steps += static_cast<std::int64_t>(agents.size());
    }
    state.SetItemsProcessed(steps);
    state.counters["agent_steps_per_s"] =
        benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

const std::vector<std::string> branched_roles = {"seed", "free", "free", "free", "free",
                                                 "free", "free", "free", "free", "free",
                                                 "free", "free", "free"};
// Four sources, nine body agents and three limb agents on the circle.
const std::vector<std::string> body_limbs_roles = {
    "north_source", "south_source", "east_source", "west_source", "body_bot",
    "body_bot",     "limb_bot",     "body_bot",    "body_bot",    "limb_bot",
    "body_bot",     "body_bot",     "limb_bot"};

// Names: Branched/ENGINE/NEIGHBOURS, BodyLimbsPhaseBody/..., BodyLimbsPhaseLimbs/...; ENGINE is
// vm or cpp (every step runs), or vm_at_rest, cpp_at_rest (steps at rest replay).
void register_all() {
    struct Case {
        const char* name;
        const char* file;
        const std::vector<std::string>* roles;
        int phase;
    };
    const Case cases[] = {{"Branched", "branched.genome", &branched_roles, 0},
                          {"BodyLimbsPhaseBody", "body_limbs.genome", &body_limbs_roles, 0},
                          {"BodyLimbsPhaseLimbs", "body_limbs.genome", &body_limbs_roles, 1}};
    for (const Case& c : cases) {
        for (bool replay : {false, true}) {
            for (auto [engine, engine_name] : {std::pair{Engine::Vm, "vm"}, {Engine::Cpp, "cpp"}}) {
                std::string name =
                    std::string(c.name) + "/" + engine_name + (replay ? "_at_rest" : "");
                benchmark::RegisterBenchmark(name.c_str(),
                                             [c, engine = engine, replay](benchmark::State& state) {
                                                 agent_steps(state, c.file, engine, *c.roles,
                                                             c.phase, replay);
                                             })
                    ->Arg(6)
                    ->Arg(12);
            }
        }
    }
}

// Registered before main runs, so BENCHMARK_MAIN sees them.
const bool registered = (register_all(), true);

} // namespace

BENCHMARK_MAIN();
