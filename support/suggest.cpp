// "Did you mean" for misspelled names.
#include "support/suggest.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace devo {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string closest_name(std::string_view wrong, std::span<const std::string_view> candidates) {
    std::string_view best;
    std::size_t best_distance = 3;
    for (std::string_view candidate : candidates) {
        std::size_t distance = edit_distance(wrong, candidate);
        if (distance < best_distance && distance < std::max<std::size_t>(candidate.size(), 2)) {
            best = candidate;
            best_distance = distance;
        }
    }
    return std::string(best);
}

std::string did_you_mean(std::string_view wrong, std::span<const std::string_view> candidates) {
    std::string best = closest_name(wrong, candidates);
    return best.empty() ? "" : fmt::format("; did you mean '{}'?", best);
}

std::string did_you_mean(std::string_view wrong, const std::vector<std::string>& candidates) {
    std::vector<std::string_view> views(candidates.begin(), candidates.end());
    return did_you_mean(wrong, views);
}

std::string did_you_mean_or_list(std::string_view wrong, const std::vector<std::string>& candidates,
                                 std::string_view listing, std::string_view none) {
    std::string close = did_you_mean(wrong, candidates);
    return !close.empty()       ? close
           : candidates.empty() ? fmt::format("; {}", none)
                                : fmt::format("; {} {}", listing, fmt::join(candidates, ", "));
}

std::string did_you_mean_or_expected(std::string_view wrong,
                                     std::span<const std::string_view> candidates) {
    std::string close = did_you_mean(wrong, candidates);
    return !close.empty() ? close
                          : fmt::format(" (expected one of: {})", fmt::join(candidates, ", "));
}

} // namespace devo
