// "Did you mean" for misspelled names: the closest candidate within two edits, and the phrases
// every diagnostic of devo (genomes, experiments, the command line) suggests it with.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace devo {

// Levenshtein distance between two names.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `wrong` when it is within two edits (and shorter than the
// candidate), else empty.
std::string closest_name(std::string_view wrong, std::span<const std::string_view> candidates);

// "; did you mean 'x'?" when a candidate is within two edits, else "".
std::string did_you_mean(std::string_view wrong, std::span<const std::string_view> candidates);
std::string did_you_mean(std::string_view wrong, const std::vector<std::string>& candidates);

// did_you_mean, or else "; LISTING a, b, c" of every candidate ("; NONE" when there are none).
std::string did_you_mean_or_list(std::string_view wrong, const std::vector<std::string>& candidates,
                                 std::string_view listing, std::string_view none);

// did_you_mean, or else " (expected one of: a, b, c)".
std::string did_you_mean_or_expected(std::string_view wrong,
                                     std::span<const std::string_view> candidates);

} // namespace devo
