// Neighbourhood graphs of agent positions: the trimmed Delaunay triangulation (CGAL) and the
// unit-disk graph. Kept apart so that CGAL is compiled in one translation unit only.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace devo::sim {

// What a caller that rebuilds the graph often keeps between calls: the spatial order in which
// the points were last inserted. Each world keeps its own, so that nothing of one run (not even
// its speed) depends on what ran before it on the same thread.
struct DelaunayOrder {
    std::vector<std::size_t> order;
    int age = 0;
};

// Edges (i < j) of the Delaunay triangulation of the points whose length is at most `cutoff`,
// sorted. Coincident points are joined to the point they coincide with.
void trimmed_delaunay(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                      std::vector<std::pair<int, int>>& edges);
// The same, inserting in `order`'s spatial order (re-sorted every 32 calls): robots move little
// between steps, so each point is located quickly from the last one.
void trimmed_delaunay(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                      std::vector<std::pair<int, int>>& edges, DelaunayOrder& order);

// Edges (i < j) between every two points at most `cutoff` apart, sorted (a uniform grid).
void unit_disk(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
               std::vector<std::pair<int, int>>& edges);

} // namespace devo::sim
