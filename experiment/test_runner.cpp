// `devo test`'s runner: the seeds of an experiment on a pool of threads, tallied per block.
#include "experiment/test_runner.h"

#include "runtime/sim/workers.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <memory>
#include <numeric>

namespace devo::experiment {

namespace {

// A seed's run takes milliseconds to seconds, and seeds differ: the seeds are cut this finely
// (about one a part for a hundred seeds on two threads), so the threads end together.
constexpr int seed_parts_per_thread = 32;

// Every seed any block names, once each, sorted.
std::vector<std::uint64_t> every_seed(const Experiment& experiment) {
    std::vector<std::uint64_t> seeds(experiment.seeds.begin(), experiment.seeds.end());
    for (const Expectation& expectation : experiment.expectations) {
        seeds.insert(seeds.end(), expectation.seeds.begin(), expectation.seeds.end());
    }
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
    return seeds;
}

// Block `e` over its seeds, from the runs of `seeds` (a seed that could not be placed fails).
BlockTally tally(const Experiment& experiment, std::size_t e,
                 const std::vector<std::uint64_t>& seeds, const std::vector<RunResult>& runs,
                 const std::vector<std::string>& unplaced) {
    const Expectation& expectation = experiment.expectations[e];
    const auto& block_seeds = expectation.seeds.empty() ? experiment.seeds : expectation.seeds;
    BlockTally out;
    out.seeds = block_seeds.size();
    out.needed = expectation.required_passes();
    for (std::uint64_t seed : block_seeds) {
        auto at = static_cast<std::size_t>(std::lower_bound(seeds.begin(), seeds.end(), seed) -
                                           seeds.begin());
        const RunResult& run = runs[at];
        if (!unplaced[at].empty() || !run.expectations_passed[e]) {
            out.failed_seeds.push_back(seed);
        } else {
            ++out.passed;
        }
        if (unplaced[at].empty() && run.settled_at_block[e]) {
            out.settled.push_back(*run.settled_at_block[e]);
        }
    }
    std::sort(out.settled.begin(), out.settled.end());
    return out;
}

} // namespace

void use_first_seeds(PreparedExperiment& prepared, std::int64_t count) {
    std::vector<std::uint64_t> first(static_cast<std::size_t>(count));
    std::iota(first.begin(), first.end(), std::uint64_t{1});
    prepared.experiment.seeds = first;
    for (Expectation& expectation : prepared.experiment.expectations) {
        expectation.seeds = first;
    }
}

TestRun run_seeds(const PreparedExperiment& prepared, int jobs) {
    const Experiment& experiment = prepared.experiment;
    std::vector<std::uint64_t> seeds = every_seed(experiment);
    std::vector<RunResult> runs(seeds.size());
    std::vector<std::string> unplaced(seeds.size()); // a seed's PlacementError
    const int threads = std::clamp(static_cast<int>(seeds.size()), 1, std::max(jobs, 1));
    sim::Workers pool(threads, seed_parts_per_thread);
    pool.run(seeds.size(), [&](int, std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            std::unique_ptr<World> world;
            try {
                runs[i] = run_experiment(prepared, seeds[i], world);
            } catch (const PlacementError& error) {
                unplaced[i] = error.what();
            }
        }
    });
    TestRun out;
    auto first = std::find_if(unplaced.begin(), unplaced.end(),
                              [](const std::string& error) { return !error.empty(); });
    out.first_placement_error = first == unplaced.end() ? "" : *first;
    for (std::size_t e = 0; e < experiment.expectations.size(); ++e) {
        out.blocks.push_back(tally(experiment, e, seeds, runs, unplaced));
    }
    return out;
}

std::string describe_block(const PreparedExperiment& prepared, const BlockTally& block) {
    // The settle steps of the seeds that settled: median, and min / quartiles / max.
    const auto& settled = block.settled;
    auto at = [&](double q) {
        return settled[static_cast<std::size_t>(q * static_cast<double>(settled.size() - 1))];
    };
    std::string distribution =
        settled.empty()
            ? "-"
            : fmt::format("{} ({} settled; min {}, quartiles {} {}, max {})", at(0.5),
                          settled.size(), settled.front(), at(0.25), at(0.75), settled.back());
    // The seeds that failed, for `devo sim EXPERIMENT --seed N` to show one.
    constexpr std::size_t named = 10;
    std::string failures;
    if (!block.failed_seeds.empty()) {
        std::size_t shown = std::min(named, block.failed_seeds.size());
        std::vector<std::uint64_t> first(block.failed_seeds.begin(),
                                         block.failed_seeds.begin() +
                                             static_cast<std::ptrdiff_t>(shown));
        failures = fmt::format("; failed seeds {}", fmt::join(first, ", "));
        if (block.failed_seeds.size() > named) {
            failures += fmt::format(" and {} more", block.failed_seeds.size() - named);
        }
    }
    return fmt::format("{} {}: {} of {} seeds passed (need {}); settle step median {}{}",
                       block.ok() ? "ok  " : "FAIL", prepared.experiment.name, block.passed,
                       block.seeds, block.needed, distribution, failures);
}

} // namespace devo::experiment
