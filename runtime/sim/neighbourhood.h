// Neighbourhood graphs of agent positions: the trimmed Delaunay triangulation (CGAL) and the
// unit-disk graph. Kept apart so that CGAL is compiled in one translation unit only.
#pragma once

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace devo::sim {

// Which robots are neighbours: the Delaunay graph trimmed at the cutoff, or every robot within it.
enum class NeighbourhoodModel { TrimmedDelaunay, UnitDisk };

// The thesis's cutoff D = 3.56 d (5.2.1), in robot diameters: the default for any robot.
inline constexpr double default_cutoff_diameters = 3.56;

// What a caller that recomputes the graph often keeps between calls: the last triangulation
// (to be repaired rather than rebuilt when the points have moved) and the spatial order in which
// the points were last inserted. Each world keeps its own, so that nothing of one run (not even
// its speed) depends on what ran before it on the same thread.
struct KeptTriangulation; // CGAL's, in neighbourhood.cpp
struct KeptTriangulationDeleter {
    void operator()(KeptTriangulation* kept) const;
};
struct DelaunayState {
    std::vector<std::size_t> order;
    int age = 0;
    std::unique_ptr<KeptTriangulation, KeptTriangulationDeleter> kept;
    long repairs = 0;  // calls that repaired the kept triangulation
    long rebuilds = 0; // calls that built it anew
};

// Edges (i < j) of the Delaunay triangulation of the points whose length is at most `cutoff`,
// sorted. Coincident points are joined to the point they coincide with.
void trimmed_delaunay(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                      std::vector<std::pair<int, int>>& edges);
// The same, for points that moved since the last call with `state`. Robots move little between
// steps, so the last triangulation is repaired: its vertices moved (those whose faces would fold
// over, or whose hull corner would turn reflex, left behind), Lawson's edge flips with CGAL's
// in-circle test and its symbolic perturbation, then CGAL's own moves for those left behind. The
// result is the very triangulation CGAL builds from scratch. If too many would be left behind it
// is built anew, inserting in `state`'s spatial order (re-sorted every 32 builds), each point
// located from the last one's face.
void trimmed_delaunay(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                      std::vector<std::pair<int, int>>& edges, DelaunayState& state);

// Edges (i < j) between every two points at most `cutoff` apart, sorted (a uniform grid,
// grid.h).
void unit_disk(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
               std::vector<std::pair<int, int>>& edges);

} // namespace devo::sim
