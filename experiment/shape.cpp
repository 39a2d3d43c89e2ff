// Shape checks in space: the only translation unit of the experiments that uses Eigen.
#include "experiment/shape.h"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace devo::experiment {

namespace {

// The points' covariance about their centroid (divided by their count).
Eigen::Matrix2d covariance(const std::vector<Point>& points) {
    const Point c = centroid(points);
    Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
    for (const Point& p : points) {
        Eigen::Vector2d d(p.x - c.x, p.y - c.y);
        sum += d * d.transpose();
    }
    return sum / static_cast<double>(points.size());
}

// The agents of `group`: of its role, if it names one, and holding each of its states.
std::vector<int> members(const PreparedExperiment& p, const World& world,
                         const std::vector<std::uint8_t>& roles, const AgentGroup& group) {
    const int role = group.role ? find_index(p.module.roles, *group.role) : -1;
    std::vector<std::pair<int, std::int32_t>> states;
    for (const StateCount& sc : group.states) {
        states.push_back(resolve_state(p.module, sc));
    }
    std::vector<int> out;
    for (int a = 0; a < world.size(); ++a) {
        bool in = role < 0 || roles[static_cast<std::size_t>(a)] == role;
        for (auto [slot, value] : states) {
            in = in && world.agent(a).slot(slot) == value;
        }
        if (in) {
            out.push_back(a);
        }
    }
    return out;
}

std::vector<Point> positions(const World& world, const std::vector<int>& agents) {
    std::vector<Point> out;
    for (int a : agents) {
        out.push_back({world.x(a), world.y(a)});
    }
    return out;
}

std::string bounds_text(const ShapeCheck& c) {
    if (c.at_least && c.at_most) {
        return fmt::format("in [{}, {}]", *c.at_least, *c.at_most);
    }
    return c.at_least ? fmt::format(">= {}", *c.at_least) : fmt::format("<= {}", *c.at_most);
}

bool within(const ShapeCheck& c, double value) {
    return (!c.at_least || value >= *c.at_least) && (!c.at_most || value <= *c.at_most);
}

// What the check is, as the output names it.
std::string describe(const ShapeCheck& c) {
    using M = ShapeCheck::Measure;
    switch (c.measure) {
    case M::Size:
        return c.count.min == c.count.max
                   ? fmt::format("shape: {} has {} agents", c.group, c.count.min)
                   : fmt::format("shape: {} has {}..{} agents", c.group, c.count.min, c.count.max);
    case M::Connected:
        return fmt::format("shape: {} connected", c.group);
    case M::Elongation:
        return fmt::format("shape: {} elongation {}", c.group, bounds_text(c));
    case M::Protrusion:
        return fmt::format("shape: {} protrusion from {} {}", c.group, c.other, bounds_text(c));
    case M::Touches:
        return fmt::format("shape: {} touches {}", c.group, c.other);
    case M::Angle:
        return fmt::format("shape: {} and {} seen from {} at {} +- {} degrees", c.group, c.other,
                           c.from, c.angle, c.tolerance);
    }
    return {};
}

// The measure of `c` on the groups' members: passed, and what was found.
std::pair<bool, std::string> measure(const ShapeCheck& c, const World& world,
                                     const std::vector<int>& group, const std::vector<int>& other,
                                     const std::vector<int>& from) {
    using M = ShapeCheck::Measure;
    const std::vector<Point> points = positions(world, group);
    switch (c.measure) {
    case M::Size: {
        auto n = static_cast<std::int64_t>(group.size());
        return {c.count.contains(n), fmt::format("{} agents", n)};
    }
    case M::Connected: {
        bool one = connected(group, world.edges(), world.size());
        return {one,
                fmt::format("{} agents, {}", group.size(), one ? "connected" : "not connected")};
    }
    case M::Elongation: {
        if (points.size() < 2) {
            return {false, fmt::format("{} agents: no axes", points.size())};
        }
        double e = elongation(points);
        return {within(c, e), fmt::format("{:.2f} ({} agents)", e, points.size())};
    }
    case M::Protrusion: {
        if (points.size() < 2 || other.empty()) {
            return {false,
                    fmt::format("{} and {} agents: no direction", points.size(), other.size())};
        }
        double value = protrusion(points, centroid(positions(world, other)));
        return {within(c, value), fmt::format("{:.2f} ({} agents)", value, points.size())};
    }
    case M::Touches: {
        std::vector<bool> in_other(static_cast<std::size_t>(world.size()), false);
        for (int a : other) {
            in_other[static_cast<std::size_t>(a)] = true;
        }
        std::vector<bool> in_group(static_cast<std::size_t>(world.size()), false);
        for (int a : group) {
            in_group[static_cast<std::size_t>(a)] = true;
        }
        int contacts = 0;
        for (auto [a, b] : world.edges()) {
            auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
            contacts += (in_group[ua] && in_other[ub]) || (in_group[ub] && in_other[ua]) ? 1 : 0;
        }
        return {contacts > 0, fmt::format("{} neighbour pairs", contacts)};
    }
    case M::Angle: {
        if (group.empty() || other.empty() || from.empty()) {
            return {false, "an empty group"};
        }
        double degrees = angle_between(centroid(points), centroid(positions(world, other)),
                                       centroid(positions(world, from)));
        return {std::abs(degrees - c.angle) <= c.tolerance, fmt::format("{:.1f} degrees", degrees)};
    }
    }
    return {false, ""};
}

} // namespace

Point centroid(const std::vector<Point>& points) {
    Point c;
    for (const Point& p : points) {
        c.x += p.x;
        c.y += p.y;
    }
    c.x /= static_cast<double>(points.size());
    c.y /= static_cast<double>(points.size());
    return c;
}

double elongation(const std::vector<Point>& points) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance(points));
    const double small = std::max(solver.eigenvalues()(0), 0.0); // ascending order
    const double large = std::max(solver.eigenvalues()(1), 0.0);
    if (small <= large * 1e-12) {
        return large > 0 ? std::numeric_limits<double>::infinity() : 1.0;
    }
    return std::sqrt(large / small);
}

double protrusion(const std::vector<Point>& points, Point from) {
    const Point c = centroid(points);
    Eigen::Vector2d u(c.x - from.x, c.y - from.y);
    if (u.norm() == 0) {
        return 0;
    }
    u.normalize();
    const Eigen::Vector2d v(-u.y(), u.x());
    const Eigen::Matrix2d cov = covariance(points);
    const double along = std::sqrt(std::max(u.dot(cov * u), 0.0));
    const double across = std::sqrt(std::max(v.dot(cov * v), 0.0));
    return across > 0 ? along / across : std::numeric_limits<double>::infinity();
}

double angle_between(Point a, Point b, Point from) {
    const Eigen::Vector2d da(a.x - from.x, a.y - from.y), db(b.x - from.x, b.y - from.y);
    const double cross = da.x() * db.y() - da.y() * db.x();
    return std::abs(std::atan2(cross, da.dot(db))) * 180 / std::numbers::pi;
}

bool connected(const std::vector<int>& members, const std::vector<std::pair<int, int>>& edges,
               int agents) {
    if (members.empty()) {
        return false;
    }
    // Union-find over the members' edges.
    std::vector<int> parent(static_cast<std::size_t>(agents), -1);
    for (int a : members) {
        parent[static_cast<std::size_t>(a)] = a;
    }
    auto root = [&](int a) {
        while (parent[static_cast<std::size_t>(a)] != a) {
            a = parent[static_cast<std::size_t>(a)] =
                parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
        }
        return a;
    };
    std::size_t components = members.size();
    for (auto [a, b] : edges) {
        if (parent[static_cast<std::size_t>(a)] < 0 || parent[static_cast<std::size_t>(b)] < 0) {
            continue;
        }
        int ra = root(a), rb = root(b);
        if (ra != rb) {
            parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
            --components;
        }
    }
    return components == 1;
}

std::vector<CheckResult> check_shape(const PreparedExperiment& p, const World& world,
                                     const Expectation& e, const std::vector<std::uint8_t>& roles) {
    auto group_members = [&](const std::string& name) {
        for (const AgentGroup& g : e.groups) {
            if (g.name == name) {
                return members(p, world, roles, g);
            }
        }
        return std::vector<int>{};
    };
    std::vector<CheckResult> out;
    for (const ShapeCheck& c : e.shape) {
        auto [passed, detail] =
            measure(c, world, group_members(c.group),
                    c.other.empty() ? std::vector<int>{} : group_members(c.other),
                    c.from.empty() ? std::vector<int>{} : group_members(c.from));
        out.push_back({describe(c), passed, detail});
    }
    return out;
}

} // namespace devo::experiment
