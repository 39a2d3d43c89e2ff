// A uniform grid of points in the plane: the unit-disk neighbourhood model, and every step the
// robots near enough to touch or to be seen by a proximity sensor (world.cpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace devo::sim {

class UniformGrid {
  public:
    // Sorts the points into square cells at least `cell` wide (wider where there would
    // otherwise be more than a few cells per point). The grid keeps their coordinates as of
    // now; `cell` must be positive.
    void build(const std::vector<double>& x, const std::vector<double>& y, double cell);

    // Edges (i < j) between the points at most `range` apart (`range` at most the cell width),
    // each once, in the grid's order (which depends on the points alone).
    void pairs_within(double range, std::vector<std::pair<int, int>>& edges);
    // Sorts edges between this grid's points.
    void sort_pairs(std::vector<std::pair<int, int>>& edges);

    // Calls visit(j) for every point j (j != i) in the cells within `cells` cells of point i's:
    // every point nearer to it than `cells` cell widths, and some further.
    template <class Visit>
    void around(std::size_t i, std::size_t cells, Visit&& visit) const {
        const std::size_t column = column_of_[i];
        const std::size_t row = row_of_[i];
        const std::size_t c0 = column < cells ? 0 : column - cells;
        const std::size_t c1 = std::min(column + cells, columns_ - 1);
        const std::size_t r0 = row < cells ? 0 : row - cells;
        const std::size_t r1 = std::min(row + cells, rows_ - 1);
        for (std::size_t r = r0; r <= r1; ++r) {
            // The cells c0..c1 of row r are one run of the sorted points.
            for (std::size_t k = start_[r * columns_ + c0]; k < start_[r * columns_ + c1 + 1];
                 ++k) {
                if (static_cast<std::size_t>(points_[k]) != i) {
                    visit(points_[k]);
                }
            }
        }
    }

    double cell() const { return cell_; }

  private:
    double cell_ = 1;
    std::size_t columns_ = 1, rows_ = 1;
    std::vector<std::uint32_t> column_of_, row_of_; // per point, its cell's
    std::size_t cell_of(std::size_t i) const { return row_of_[i] * columns_ + column_of_[i]; }
    std::vector<std::uint32_t> start_;       // per cell, into points_; one more at the end
    std::vector<std::uint32_t> fill_;        // scratch
    std::vector<int> points_;                // by cell, in id order within a cell
    std::vector<std::pair<int, int>> found_; // scratch of sort_pairs
    std::vector<double> x_, y_;              // their coordinates, in the same order
};

} // namespace devo::sim
