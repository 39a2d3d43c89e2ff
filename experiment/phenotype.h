// Phenotype checks: an expectation block (structure, counts, shape) checked against a world.
#pragma once

#include "experiment/binding.h"

#include <cstdint>
#include <string>
#include <vector>

namespace devo::experiment {

struct CheckResult {
    std::string what; // e.g. "structure: chain of 7 over X with legs of 2 at 1, 3, 5"
    bool passed;
    std::string detail; // what was found
};

// Every check of expectation block `expectation` on `world`, whose agents have `roles`.
std::vector<CheckResult> check_phenotype(const PreparedExperiment& prepared, const World& world,
                                         const Expectation& expectation,
                                         const std::vector<std::uint8_t>& roles);

// Whether every check passed.
bool all_pass(const std::vector<CheckResult>& checks);

} // namespace devo::experiment
