// Neighbourhood graphs of agent positions: the trimmed Delaunay triangulation (CGAL) and the
// unit-disk graph. Kept apart so that CGAL is compiled in one translation unit only.
#pragma once

#include <utility>
#include <vector>

namespace devo::sim {

// Edges (i < j) of the Delaunay triangulation of the points whose length is at most `cutoff`,
// sorted. Coincident points are joined to the point they coincide with.
void trimmed_delaunay(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                      std::vector<std::pair<int, int>>& edges);

// Edges (i < j) between every two points at most `cutoff` apart, sorted (a uniform grid).
void unit_disk(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
               std::vector<std::pair<int, int>>& edges);

} // namespace devo::sim
