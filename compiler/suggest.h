// "Did you mean" for misspelled names: the closest candidate within two edits.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace devo {

// Levenshtein distance between two names.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `wrong` when it is within two edits (and shorter than the
// candidate), else empty.
std::string closest_name(std::string_view wrong, const std::vector<std::string_view>& candidates);

} // namespace devo
