// The engines agree: every shipped experiment, run on the VM and on the generated C++, gives
// the same world (positions, headings, every slot of every agent, links) step after step.
#include "runtime/sim/run.h"

#include <gtest/gtest.h>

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

INSTANTIATE_TEST_SUITE_P(Shipped, EnginesAgree, testing::ValuesIn(shipped_experiments()),
                         [](const auto& param_info) { return param_info.param; });

} // namespace
