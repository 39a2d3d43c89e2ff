// The uniform grid: a counting sort of the points by cell, and the pairs within a range.
#include "runtime/sim/grid.h"

#include "runtime/sim/neighbourhood.h"

#include <algorithm>
#include <cmath>

namespace devo::sim {

void UniformGrid::build(const std::vector<double>& x, const std::vector<double>& y, double cell) {
    const std::size_t n = x.size();
    cell_of_.resize(n);
    column_of_.resize(n);
    row_of_.resize(n);
    sorted_at_.resize(n);
    points_.resize(n);
    x_.resize(n);
    y_.resize(n);
    if (n == 0) {
        cell_ = cell;
        columns_ = rows_ = 1;
        start_.assign(2, 0);
        return;
    }
    const auto [low_x, high_x] = std::minmax_element(x.begin(), x.end());
    const auto [low_y, high_y] = std::minmax_element(y.begin(), y.end());
    low_x_ = *low_x;
    low_y_ = *low_y;
    const double width = *high_x - low_x_;
    const double height = *high_y - low_y_;
    // A few cells per point at most, even for points along a line.
    const double points = static_cast<double>(n);
    cell_ = std::max({cell, std::sqrt(width * height / (4.0 * points)),
                      std::max(width, height) / (4.0 * points)});
    columns_ = static_cast<std::size_t>(width / cell_) + 1;
    rows_ = static_cast<std::size_t>(height / cell_) + 1;
    start_.assign(columns_ * rows_ + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t column =
            std::min(static_cast<std::size_t>((x[i] - low_x_) / cell_), columns_ - 1);
        const std::size_t row =
            std::min(static_cast<std::size_t>((y[i] - low_y_) / cell_), rows_ - 1);
        cell_of_[i] = static_cast<std::uint32_t>(row * columns_ + column);
        column_of_[i] = static_cast<std::uint32_t>(column);
        row_of_[i] = static_cast<std::uint32_t>(row);
        ++start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < columns_ * rows_; ++c) {
        start_[c + 1] += start_[c];
    }
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t at = fill_[cell_of_[i]]++;
        sorted_at_[i] = at;
        points_[at] = static_cast<int>(i);
        x_[at] = x[i];
        y_[at] = y[i];
    }
}

void UniformGrid::pairs_within(double range, std::vector<std::pair<int, int>>& edges) const {
    const double limit = range * range;
    const std::size_t n = cell_of_.size();
    // Each point's pairs with the points of higher id around it, appended without a branch (the
    // tests are data: whether a point is above or below is a coin toss), then put in order.
    std::size_t count = 0;
    edges.clear();
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t first = count;
        const std::size_t column = column_of_[i];
        const std::size_t row = row_of_[i];
        const std::size_t c0 = column == 0 ? 0 : column - 1;
        const std::size_t c1 = std::min(column + 1, columns_ - 1);
        const double xi = x_[sorted_at_[i]];
        const double yi = y_[sorted_at_[i]];
        for (std::size_t r = row == 0 ? 0 : row - 1; r <= row + 1 && r < rows_; ++r) {
            const std::size_t begin = start_[r * columns_ + c0];
            const std::size_t end = start_[r * columns_ + c1 + 1];
            if (edges.size() < count + (end - begin)) {
                edges.resize(2 * (count + (end - begin)));
            }
            for (std::size_t k = begin; k < end; ++k) {
                const int j = points_[k];
                const double dx = x_[k] - xi;
                const double dy = y_[k] - yi;
                edges[count] = {static_cast<int>(i), j};
                count += static_cast<std::size_t>((j > static_cast<int>(i)) &
                                                  (dx * dx + dy * dy <= limit));
            }
        }
        // A few pairs at most, as a rule: an insertion sort of their second ends.
        for (std::size_t k = first + 1; k < count; ++k) {
            const auto pair = edges[k];
            std::size_t to = k;
            for (; to > first && edges[to - 1].second > pair.second; --to) {
                edges[to] = edges[to - 1];
            }
            edges[to] = pair;
        }
    }
    edges.resize(count);
}

void unit_disk(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
               std::vector<std::pair<int, int>>& edges) {
    edges.clear();
    if (x.empty() || !(cutoff > 0)) {
        return;
    }
    UniformGrid grid;
    grid.build(x, y, cutoff);
    grid.pairs_within(cutoff, edges);
}

} // namespace devo::sim
