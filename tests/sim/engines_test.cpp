// The engines agree: every shipped experiment, run on the VM and on the generated C++, gives
// the same world (positions, headings, every slot of every agent, links) step after step.
#include "runtime/sim/run.h"
#include "tests/core/static_world.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> shipped_experiments() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(fs::path(DEVO_SOURCE_DIR) / "genomes")) {
        if (entry.path().extension() == ".experiment") {
            names.push_back(entry.path().stem().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

class EnginesAgree : public testing::TestWithParam<std::string> {};

TEST_P(EnginesAgree, SameWorldEveryFiftySteps) {
    auto load = devo::sim::load_experiment_file(
        (fs::path(DEVO_SOURCE_DIR) / "genomes" / (GetParam() + ".experiment")).string());
    ASSERT_TRUE(load.ok()) << devo::render(*load.diagnostics);
    // 600 steps: past the growth of the chapter 5 shapes, and into body_limbs' first phase.
    load.experiment->steps = 600;
    std::string report;
    auto prepared = devo::sim::prepare_experiment(*load.experiment, {}, *load.diagnostics, report);
    ASSERT_TRUE(prepared) << devo::render(*load.diagnostics) << report;
    for (std::uint64_t seed : {1, 2}) {
        std::vector<std::uint64_t> hashes[2];
        for (int engine = 0; engine < 2; ++engine) {
            std::string why;
            ASSERT_TRUE(devo::sim::use_engine(
                *prepared, engine == 0 ? devo::sim::Engine::Vm : devo::sim::Engine::Cpp, why))
                << why;
            devo::sim::RunObserver observer{50, [&](const devo::sim::World& world, std::int64_t) {
                                                hashes[engine].push_back(world.hash());
                                            }};
            std::unique_ptr<devo::sim::World> world;
            devo::sim::run_experiment(*prepared, seed, world, observer);
        }
        ASSERT_EQ(hashes[0].size(), 12u);
        EXPECT_EQ(hashes[0], hashes[1]) << GetParam() << " seed " << seed;
    }
}

// The host's memos (remembered classes, replayed steps at rest) change no run: every shipped
// experiment gives the same world with them as without them, while robots move.
class MemosAgree : public testing::TestWithParam<std::string> {};

TEST_P(MemosAgree, SameWorldEveryFiftySteps) {
    auto load = devo::sim::load_experiment_file(
        (fs::path(DEVO_SOURCE_DIR) / "genomes" / (GetParam() + ".experiment")).string());
    ASSERT_TRUE(load.ok()) << devo::render(*load.diagnostics);
    load.experiment->steps = 600;
    std::string report;
    auto prepared = devo::sim::prepare_experiment(*load.experiment, {}, *load.diagnostics, report);
    ASSERT_TRUE(prepared) << devo::render(*load.diagnostics) << report;
    const devo::core::GenomeCode* engine = prepared->code;
    devo::testing::WithoutMemo without(*engine);
    std::vector<std::uint64_t> hashes[2];
    std::uint64_t replayed = 0;
    for (int memo = 0; memo < 2; ++memo) {
        prepared->code = memo == 0 ? &without : engine;
        devo::sim::RunObserver observer{50, [&](const devo::sim::World& world, std::int64_t) {
                                            hashes[memo].push_back(world.hash());
                                        }};
        std::unique_ptr<devo::sim::World> world;
        devo::sim::run_experiment(*prepared, 1, world, observer);
        for (int i = 0; memo == 1 && i < world->size(); ++i) {
#if DEVO_STEP_MEMO
            replayed += world->agent(i).replayed_steps();
#endif
        }
    }
    ASSERT_EQ(hashes[0].size(), 12u);
    EXPECT_EQ(hashes[0], hashes[1]) << GetParam();
#if DEVO_STEP_MEMO
    EXPECT_GT(replayed, 0u) << "some steps were at rest";
#endif
    std::printf("%s: %llu steps replayed\n", GetParam().c_str(),
                static_cast<unsigned long long>(replayed));
}

// The whole body-and-limbs run, through the overseer's phase change (which wakes every agent at
// rest) to its end timer: the same steps, phase change, world and phenotype with the memos as
// without them.
TEST(MemosAgreeWholeRun, BodyLimbsThroughItsPhaseChange) {
    auto load = devo::sim::load_experiment_file(
        (fs::path(DEVO_SOURCE_DIR) / "genomes" / "body_limbs.experiment").string());
    ASSERT_TRUE(load.ok()) << devo::render(*load.diagnostics);
    std::string report;
    auto prepared = devo::sim::prepare_experiment(*load.experiment, {}, *load.diagnostics, report);
    ASSERT_TRUE(prepared) << devo::render(*load.diagnostics) << report;
    std::string why;
    ASSERT_TRUE(devo::sim::use_engine(*prepared,
                                      devo::testing::test_engine() == devo::testing::Engine::Cpp
                                          ? devo::sim::Engine::Cpp
                                          : devo::sim::Engine::Vm,
                                      why))
        << why;
    const devo::core::GenomeCode* engine = prepared->code;
    devo::testing::WithoutMemo without(*engine);
    std::vector<std::uint64_t> hashes[2];
    devo::sim::RunResult results[2];
    for (int memo = 0; memo < 2; ++memo) {
        prepared->code = memo == 0 ? &without : engine;
        devo::sim::RunObserver observer{1000, [&](const devo::sim::World& world, std::int64_t) {
                                            hashes[memo].push_back(world.hash());
                                        }};
        std::unique_ptr<devo::sim::World> world;
        results[memo] = devo::sim::run_experiment(*prepared, 1, world, observer);
    }
    EXPECT_EQ(results[0].steps, results[1].steps);
    ASSERT_EQ(results[0].overseer.phase_changes.size(), 1u) << "the run enters phase limbs";
    EXPECT_EQ(results[0].overseer.phase_changes, results[1].overseer.phase_changes);
    EXPECT_EQ(results[0].passed, results[1].passed);
    EXPECT_EQ(hashes[0], hashes[1]);
    EXPECT_GT(results[0].steps, results[0].overseer.phase_changes[0].second + 1000);
}

INSTANTIATE_TEST_SUITE_P(Shipped, MemosAgree, testing::ValuesIn(shipped_experiments()),
                         [](const auto& param_info) { return param_info.param; });

INSTANTIATE_TEST_SUITE_P(Shipped, EnginesAgree, testing::ValuesIn(shipped_experiments()),
                         [](const auto& param_info) { return param_info.param; });

} // namespace
