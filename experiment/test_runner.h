// `devo test`'s runner: every seed an experiment's expectation blocks name, run once each on a
// pool of threads, and each block's tally (seeds passed against its share, settle steps).
#pragma once

#include "experiment/run.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace devo::experiment {

// One expectation block over its seeds.
struct BlockTally {
    std::size_t seeds = 0;                   // the block's seeds
    std::size_t passed = 0;                  // seeds whose run met every check of the block
    std::size_t needed = 0;                  // the block's share of its seeds, rounded up
    std::vector<std::int64_t> settled;       // settle steps of the seeds that settled, sorted
    std::vector<std::uint64_t> failed_seeds; // in the block's order (unplaced seeds included)
    bool ok() const { return passed >= needed; }
};

struct TestRun {
    std::vector<BlockTally> blocks;    // per expectation block, in the file's order
    std::string first_placement_error; // of the first seed that could not be placed, or empty
};

// Replaces every block's seeds (and the experiment's) with 1 .. `count`.
void use_first_seeds(PreparedExperiment& prepared, std::int64_t count);

// Runs every seed any block of `prepared` names once, on `jobs` threads (the tallies do not
// depend on which thread ran what), and tallies each block.
TestRun run_seeds(const PreparedExperiment& prepared, int jobs);

// The line `devo test` prints for block `block`: "ok   NAME: P of S seeds passed (need N); settle
// step median M (...); failed seeds ...".
std::string describe_block(const PreparedExperiment& prepared, const BlockTally& block);

} // namespace devo::experiment
