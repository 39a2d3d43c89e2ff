// The engines agree: every shipped experiment, run on the VM and on the generated C++, gives
// the same world (positions, headings, every slot of every agent, links) step after step; and
// the robots' placement is pinned.
#include "experiment/placement.h"
#include "experiment/run.h"
#include "harness/files.h"
#include "harness/static_world.h"
#include "runtime/sim/portable_random.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <optional>
#include <random>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> shipped_experiments() {
    return devo::testing::file_stems(fs::path(DEVO_SOURCE_DIR) / "genomes", ".experiment");
}

// Shipped experiment `name`, prepared, with its run cut to `steps` (0: as the file says);
// nothing and a reason if it does not load.
std::optional<devo::experiment::PreparedExperiment>
prepare_shipped(const std::string& name, std::int64_t steps, std::string& error) {
    auto load = devo::experiment::load_experiment_file(
        (fs::path(DEVO_SOURCE_DIR) / "genomes" / (name + ".experiment")).string());
    if (!load.ok()) {
        error = devo::render(*load.diagnostics);
        return std::nullopt;
    }
    if (steps > 0) {
        load.experiment->steps = steps;
    }
    std::string report;
    auto prepared =
        devo::experiment::prepare_experiment(*load.experiment, {}, *load.diagnostics, report);
    if (!prepared) {
        error = devo::render(*load.diagnostics) + report;
    }
    return prepared;
}

// Runs seed `seed` of `prepared`, hashing the world every `every` steps.
std::vector<std::uint64_t> hashes_of_run(const devo::experiment::PreparedExperiment& prepared,
                                         std::uint64_t seed, std::int64_t every,
                                         devo::experiment::RunResult* result = nullptr,
                                         std::uint64_t* replayed = nullptr,
                                         std::uint64_t* unchanged = nullptr) {
    std::vector<std::uint64_t> hashes;
    devo::experiment::RunObserver observer;
    observer.every = every;
    observer.observe = [&](const devo::sim::World& world, std::int64_t) {
        hashes.push_back(world.hash());
    };
    std::unique_ptr<devo::sim::World> world;
    devo::experiment::RunResult run =
        devo::experiment::run_experiment(prepared, seed, world, observer);
    if (result != nullptr) {
        *result = run;
    }
    if (unchanged != nullptr) {
        *unchanged = world->unchanged_steps();
    }
    for (int i = 0; replayed != nullptr && i < world->size(); ++i) {
#if DEVO_STEP_MEMO
        *replayed += world->agent(i).replayed_steps();
#endif
    }
    return hashes;
}

class EnginesAgree : public testing::TestWithParam<std::string> {};

TEST_P(EnginesAgree, SameWorldEveryFiftySteps) {
    std::string error;
    // 600 steps: past the growth of the chapter 5 shapes, and into body_limbs' first phase.
    auto prepared = prepare_shipped(GetParam(), 600, error);
    ASSERT_TRUE(prepared) << error;
    for (std::uint64_t seed : {1, 2}) {
        std::vector<std::uint64_t> hashes[2];
        for (int engine = 0; engine < 2; ++engine) {
            ASSERT_TRUE(devo::experiment::use_engine(
                *prepared,
                engine == 0 ? devo::experiment::Engine::Vm : devo::experiment::Engine::Cpp, error))
                << error;
            hashes[engine] = hashes_of_run(*prepared, seed, 50);
        }
        ASSERT_EQ(hashes[0].size(), 13u) << "as placed, and every 50 steps";
        EXPECT_EQ(hashes[0], hashes[1]) << GetParam() << " seed " << seed;
    }
}

// Switches `prepared` to the engine the tests run on (DEVO_TEST_ENGINE).
bool use_test_engine(devo::experiment::PreparedExperiment& prepared, std::string& error) {
    return devo::experiment::use_engine(prepared,
                                        devo::testing::test_engine() == devo::testing::Engine::Cpp
                                            ? devo::experiment::Engine::Cpp
                                            : devo::experiment::Engine::Vm,
                                        error);
}

// prepare_shipped on the engine the tests run on.
std::optional<devo::experiment::PreparedExperiment>
prepare_on_test_engine(const std::string& name, std::int64_t steps, std::string& error) {
    auto prepared = prepare_shipped(name, steps, error);
    if (prepared && !use_test_engine(*prepared, error)) {
        return std::nullopt;
    }
    return prepared;
}

// The host's memos (remembered classes, replayed steps at rest) change no run: every shipped
// experiment gives the same world with them as without them, while robots move.
class MemosAgree : public testing::TestWithParam<std::string> {};

TEST_P(MemosAgree, SameWorldEveryFiftySteps) {
    std::string error;
    auto prepared = prepare_on_test_engine(GetParam(), 600, error);
    ASSERT_TRUE(prepared) << error;
    const devo::core::GenomeCode* engine = prepared->code;
    devo::testing::WithoutMemo without(*engine);
    prepared->code = &without;
    std::vector<std::uint64_t> plain = hashes_of_run(*prepared, 1, 50);
    prepared->code = engine;
    std::uint64_t replayed = 0;
    std::vector<std::uint64_t> memoised = hashes_of_run(*prepared, 1, 50, nullptr, &replayed);
    ASSERT_EQ(plain.size(), 13u) << "as placed, and every 50 steps";
    EXPECT_EQ(plain, memoised) << GetParam();
#if DEVO_STEP_MEMO
    EXPECT_GT(replayed, 0u) << "some steps were at rest";
#endif
}

// The same with the neighbourhood refreshed every 10 steps, as a lab's camera: between refreshes
// the world replays the agents it knows to be unchanged (World::unchanged_steps) without their
// inputs compared, and that too must be the run without any memo.
TEST_P(MemosAgree, SameWorldWithASlowRefresh) {
    std::string error;
    auto prepared = prepare_on_test_engine(GetParam(), 600, error);
    ASSERT_TRUE(prepared) << error;
    prepared->world.refresh_period = 10;
    const devo::core::GenomeCode* engine = prepared->code;
    devo::testing::WithoutMemo without(*engine);
    prepared->code = &without;
    std::uint64_t unchanged = 0;
    std::vector<std::uint64_t> plain =
        hashes_of_run(*prepared, 1, 50, nullptr, nullptr, &unchanged);
    EXPECT_EQ(unchanged, 0u) << "nothing is at rest without the memo";
    prepared->code = engine;
    std::uint64_t replayed = 0;
    std::vector<std::uint64_t> memoised =
        hashes_of_run(*prepared, 1, 50, nullptr, &replayed, &unchanged);
    ASSERT_EQ(plain.size(), 13u) << "as placed, and every 50 steps";
    EXPECT_EQ(plain, memoised) << GetParam();
#if DEVO_STEP_MEMO
    if (devo::core::reads_neighbour_geometry(*prepared->program)) {
        EXPECT_EQ(unchanged, 0u) << "its distances and bearings are inputs, compared every step";
    } else {
        EXPECT_GT(unchanged, 0u) << "some agents were known unchanged";
    }
    EXPECT_LE(unchanged, replayed);
#endif
}

// The whole body-and-limbs run, through the overseer's phase change (which wakes every agent at
// rest) to its end timer: the same steps, phase change, world and phenotype with the memos as
// without them.
TEST(MemosAgreeWholeRun, BodyLimbsThroughItsPhaseChange) {
    std::string error;
    auto prepared = prepare_on_test_engine("body_limbs", 0, error);
    ASSERT_TRUE(prepared) << error;
    const devo::core::GenomeCode* engine = prepared->code;
    devo::testing::WithoutMemo without(*engine);
    devo::experiment::RunResult results[2];
    prepared->code = &without;
    std::vector<std::uint64_t> plain = hashes_of_run(*prepared, 1, 1000, &results[0]);
    prepared->code = engine;
    std::vector<std::uint64_t> memoised = hashes_of_run(*prepared, 1, 1000, &results[1]);
    EXPECT_EQ(results[0].steps, results[1].steps);
    ASSERT_EQ(results[0].overseer.phase_changes.size(), 1u) << "the run enters phase limbs";
    EXPECT_EQ(results[0].overseer.phase_changes, results[1].overseer.phase_changes);
    EXPECT_EQ(results[0].passed, results[1].passed);
    EXPECT_EQ(plain, memoised);
    EXPECT_GT(results[0].steps, results[0].overseer.phase_changes[0].second + 1000);
}

// Threads change no run: the sense and genome stages cut into parts (WorldConfig::threads),
// with the neighbourhood refreshed every step and every 10 steps, give the world of one thread,
// and the same mail (every message in sender order, or the next step's differs).
class ThreadsAgree : public testing::TestWithParam<std::string> {};

TEST_P(ThreadsAgree, SameWorldEveryFiftySteps) {
    std::string error;
    auto prepared = prepare_on_test_engine(GetParam(), 600, error);
    ASSERT_TRUE(prepared) << error;
    for (int refresh : {1, 10}) {
        prepared->world.refresh_period = refresh;
        prepared->world.threads = 1;
        std::uint64_t replayed[2] = {}, unchanged[2] = {};
        std::vector<std::uint64_t> one =
            hashes_of_run(*prepared, 1, 50, nullptr, &replayed[0], &unchanged[0]);
        ASSERT_EQ(one.size(), 13u) << "as placed, and every 50 steps";
        for (int threads : {2, 3}) {
            prepared->world.threads = threads;
            replayed[1] = 0;
            std::vector<std::uint64_t> several =
                hashes_of_run(*prepared, 1, 50, nullptr, &replayed[1], &unchanged[1]);
            EXPECT_EQ(one, several)
                << GetParam() << ", refresh " << refresh << ", " << threads << " threads";
            EXPECT_EQ(replayed[0], replayed[1]) << threads << " threads";
            EXPECT_EQ(unchanged[0], unchanged[1]) << threads << " threads";
        }
    }
}

// The mail crosses the threads' parts in sender order: every agent broadcasts a random number
// each step and keeps the last one it received, so a message delivered out of order changes the
// world. 200 random walkers on 1, 2 and 3 threads.
TEST(ThreadsAgreeOnMail, TheLastMessageReceivedIsTheSame) {
    const std::string genome = R"(genome mail_order;
message tick(v: int in 0..1000000);
class everyone(n) when true { spring off; messages; }
broadcast state last : int in -1..1000000 = -1;
state heard : int in 0..1000000 = 0;
role walker;
on tick(v) { last = v; heard = heard + 1; }
rule talk { broadcast tick(random(0, 1000000)); move random_walk; }
)";
    auto compiled = devo::testing::compile_text("mail_order", genome);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> coordinate(-6, 6), angle(-3.14, 3.14);
    std::vector<devo::sim::AgentSetup> agents;
    for (int i = 0; i < 200; ++i) {
        agents.push_back({0, coordinate(random), coordinate(random), angle(random)});
    }
    std::vector<std::uint64_t> hashes[3];
    std::int64_t heard = 0;
    for (int threads = 1; threads <= 3; ++threads) {
        devo::sim::WorldConfig config;
        config.robot = *devo::sim::find_robot_model("thesis");
        config.cutoff = 1.5;
        config.threads = threads;
        devo::sim::World world(*compiled.program, *compiled.code, config, agents);
        for (int step = 0; step < 100; ++step) {
            world.step();
            hashes[threads - 1].push_back(world.hash());
        }
        for (int i = 0; threads == 1 && i < world.size(); ++i) {
            heard += world.agent(i).slot(compiled.slot("heard"));
        }
    }
    EXPECT_GT(heard, 200 * 100) << "agents hear several neighbours a step";
    EXPECT_EQ(hashes[0], hashes[1]) << "2 threads";
    EXPECT_EQ(hashes[0], hashes[2]) << "3 threads";
}

// Placement's draws bit for bit: a draw is its word's top 53 bits over 2^53, the low bits
// dropped (not rounded, as a distribution may). The words of a default-seeded std::mt19937_64
// are the standard's: the first 14514284786278117030 (low bits 1702 of 2048: rounding would
// give ...ed6p-1), the 10,000th 9981545732273789042.
TEST(Placement, DrawsAreTheTopBitsOfTheGeneratorsWords) {
    std::mt19937_64 words;
    EXPECT_EQ(devo::sim::unit_interval(words), 0x1.92da3239eded5p-1);
    words.discard(9998);
    EXPECT_EQ(devo::sim::unit_interval(words), 0x1.150b25eb02fdbp-1);
}

// The world as placed (positions to a micrometre) for seeds 1 and 2 of a periphery (chain_9), a
// central disc (t_shape), a uniform square (branched_13) and mixed groups (body_limbs), pinned:
// placement draws from the generator's words (sim::unit_interval), so these hold with any standard
// library, and a change to how robots are placed changes them.
TEST(Placement, PinnedForEachKindOfRegion) {
    const std::pair<const char*, std::array<std::uint64_t, 2>> pinned[] = {
        {"chain_9", {0xa5ec6c534517e611ull, 0xf23882226342c24full}},
        {"t_shape", {0x6c6b50678f13af8eull, 0x6b45ddfd92989df5ull}},
        {"branched_13", {0xf78bffd274800b5full, 0x96e283689bd3de3dull}},
        {"body_limbs", {0x71315456f242898cull, 0x646516f2552430bdull}},
    };
    for (const auto& [name, hashes] : pinned) {
        std::string error;
        auto prepared = prepare_on_test_engine(name, 1, error);
        ASSERT_TRUE(prepared) << error;
        for (std::uint64_t seed : {1, 2}) {
            const std::uint64_t placed = hashes_of_run(*prepared, seed, 1).front();
            EXPECT_EQ(placed, hashes[seed - 1])
                << name << " seed " << seed << ": 0x" << std::hex << placed;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ThreadsAgree, testing::ValuesIn(shipped_experiments()),
                         [](const auto& param_info) { return param_info.param; });

INSTANTIATE_TEST_SUITE_P(Shipped, MemosAgree, testing::ValuesIn(shipped_experiments()),
                         [](const auto& param_info) { return param_info.param; });

INSTANTIATE_TEST_SUITE_P(Shipped, EnginesAgree, testing::ValuesIn(shipped_experiments()),
                         [](const auto& param_info) { return param_info.param; });

} // namespace
