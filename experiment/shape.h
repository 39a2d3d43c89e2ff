// Shape checks: groups of agents picked by role and state, measured in space (sizes, connection
// in the neighbourhood graph, principal axes, protrusion, angles) with the definitions of
// docs/experiments.md ("shape").
#pragma once

#include "experiment/phenotype.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace devo::experiment {

struct Point {
    double x = 0;
    double y = 0;
};

// The mean of `points` (which must not be empty).
Point centroid(const std::vector<Point>& points);

// The principal-axis ratio sqrt(l1 / l2) of the points' covariance (l1 >= l2 its eigenvalues):
// 1 for a disc, the length over the width for a bar; infinite for collinear points. Needs two
// points at least.
double elongation(const std::vector<Point>& points);

// The points' extent away from `from` over their extent across: the standard deviation along the
// unit direction u from `from` to their centroid over that along u's normal. Above 1 for a group
// that sticks out from `from`, below 1 for one lying flat around it. Needs the centroid apart
// from `from`.
double protrusion(const std::vector<Point>& points, Point from);

// The angle at `from` between the directions to `a` and to `b`, in degrees (0 to 180).
double angle_between(Point a, Point b, Point from);

// Whether `members` (agent indices) form one component of the graph of `edges`.
bool connected(const std::vector<int>& members, const std::vector<std::pair<int, int>>& edges,
               int agents);

// The checks of `expectation`'s `shape` on `world`, whose agents have `roles`.
std::vector<CheckResult> check_shape(const PreparedExperiment& prepared, const World& world,
                                     const Expectation& expectation,
                                     const std::vector<std::uint8_t>& roles);

} // namespace devo::experiment
