// The uniform grid: a counting sort of the points by cell, and the pairs within a range.
#include "runtime/sim/grid.h"

#include "runtime/sim/neighbourhood.h"

#include <algorithm>
#include <cmath>

namespace devo::sim {

void UniformGrid::build(const std::vector<double>& x, const std::vector<double>& y, double cell) {
    const std::size_t n = x.size();
    column_of_.resize(n);
    row_of_.resize(n);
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
    const double width = *high_x - *low_x;
    const double height = *high_y - *low_y;
    // A few cells per point at most, even for points along a line.
    const double points = static_cast<double>(n);
    // A hair wider than asked: points a cell apart, multiplied by the rounded reciprocal,
    // still land at most one column or row apart.
    cell_ = std::max({cell, std::sqrt(width * height / (4.0 * points)),
                      std::max(width, height) / (4.0 * points)}) *
            (1 + 1e-9);
    const double per_cell = 1 / cell_;
    columns_ = static_cast<std::size_t>(width * per_cell) + 1;
    rows_ = static_cast<std::size_t>(height * per_cell) + 1;
    start_.assign(columns_ * rows_ + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t column =
            std::min(static_cast<std::size_t>((x[i] - *low_x) * per_cell), columns_ - 1);
        const std::size_t row =
            std::min(static_cast<std::size_t>((y[i] - *low_y) * per_cell), rows_ - 1);
        column_of_[i] = static_cast<std::uint32_t>(column);
        row_of_[i] = static_cast<std::uint32_t>(row);
        ++start_[cell_of(i) + 1];
    }
    for (std::size_t c = 0; c < columns_ * rows_; ++c) {
        start_[c + 1] += start_[c];
    }
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t at = fill_[cell_of(i)]++;
        points_[at] = static_cast<int>(i);
        x_[at] = x[i];
        y_[at] = y[i];
    }
}

void UniformGrid::pairs_within(double range, std::vector<std::pair<int, int>>& edges) {
    const double limit = range * range;
    const std::size_t n = points_.size();
    // Each pair once, from its end that comes first in cell order: with the rest of that end's
    // cell and the next cell of its row (one run of the sorted points), and with the three
    // cells below (another run). Appended without a branch (whether a pair is near enough is
    // data): each candidate is written, and kept by counting it.
    std::size_t count = 0;
    auto search = [&](std::size_t p, std::size_t begin, std::size_t end) {
        if (edges.size() < count + (end - begin)) {
            edges.resize(2 * (count + (end - begin)));
        }
        const int i = points_[p];
        const double xi = x_[p];
        const double yi = y_[p];
        for (std::size_t k = begin; k < end; ++k) {
            const int j = points_[k];
            const double dx = x_[k] - xi;
            const double dy = y_[k] - yi;
            edges[count] = i < j ? std::pair{i, j} : std::pair{j, i};
            count += static_cast<std::size_t>(dx * dx + dy * dy <= limit);
        }
    };
    for (std::size_t p = 0; p < n; ++p) {
        const auto id = static_cast<std::size_t>(points_[p]);
        const std::size_t column = column_of_[id];
        const std::size_t row = row_of_[id];
        const std::size_t cell = cell_of(id);
        search(p, p + 1, start_[column + 1 < columns_ ? cell + 2 : cell + 1]);
        if (row + 1 < rows_) {
            const std::size_t below = cell + columns_;
            search(p, start_[column == 0 ? below : below - 1],
                   start_[column + 1 < columns_ ? below + 2 : below + 1]);
        }
    }
    edges.resize(count);
}

void UniformGrid::sort_pairs(std::vector<std::pair<int, int>>& edges) {
    // A counting sort by first end, then an insertion sort of each end's few pairs.
    const std::size_t n = points_.size();
    const std::size_t count = edges.size();
    fill_.assign(n + 1, 0);
    for (const auto& edge : edges) {
        ++fill_[static_cast<std::size_t>(edge.first) + 1];
    }
    for (std::size_t i = 0; i < n; ++i) {
        fill_[i + 1] += fill_[i];
    }
    found_.resize(count);
    for (const auto& edge : edges) {
        found_[fill_[static_cast<std::size_t>(edge.first)]++] = edge;
    }
    for (std::size_t k = 1; k < count; ++k) {
        const auto pair = found_[k];
        std::size_t to = k;
        for (; to > 0 && found_[to - 1] > pair; --to) {
            found_[to] = found_[to - 1];
        }
        found_[to] = pair;
    }
    edges.swap(found_);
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
    grid.sort_pairs(edges);
}

} // namespace devo::sim
