// Placing an experiment's robots for one seed.
#include "experiment/placement.h"

#include "runtime/sim/portable_random.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

namespace devo::experiment {

using namespace sim; // the world the experiments run in

namespace {

// Robots placed so far, by cell of a diameter's side: whether a new body would overlap one.
class PlacedBodies {
  public:
    explicit PlacedBodies(double diameter) : diameter_(diameter) {}

    bool overlaps(double x, double y) const {
        const std::int64_t cx = cell(x), cy = cell(y);
        for (std::int64_t i = cx - 1; i <= cx + 1; ++i) {
            for (std::int64_t j = cy - 1; j <= cy + 1; ++j) {
                auto it = cells_.find(key(i, j));
                if (it == cells_.end()) {
                    continue;
                }
                for (auto [px, py] : it->second) {
                    if ((px - x) * (px - x) + (py - y) * (py - y) < diameter_ * diameter_) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    void add(double x, double y) { cells_[key(cell(x), cell(y))].emplace_back(x, y); }

  private:
    std::int64_t cell(double v) const {
        return static_cast<std::int64_t>(std::floor(v / diameter_));
    }
    static std::int64_t key(std::int64_t i, std::int64_t j) { return i * 0x100000000ll + j; }
    double diameter_;
    std::unordered_map<std::int64_t, std::vector<std::pair<double, double>>> cells_;
};

// The draws a random placement may take for one robot before the run gives up on the region.
constexpr int placement_draws = 1000;

} // namespace

// Positions of every robot of the experiment, group by group, from the run's seed. Given
// positions (grids, `at` lists) are taken as they are (the loader checked that they do not
// overlap); a random placement draws again while the body would overlap a robot already
// placed, given or drawn. Every draw is unit_interval's, the same with any standard library.
std::vector<AgentSetup> place_robots(const PreparedExperiment& p, std::uint64_t seed) {
    std::mt19937_64 random(seed * 0x9E3779B97F4A7C15ull + 1);
    const double half_w = p.world.arena_width / 2 - p.world.robot.radius;
    const double half_h = p.world.arena_height / 2 - p.world.robot.radius;
    PlacedBodies placed(2 * p.world.robot.radius);
    auto given = [](const RobotGroup& group) {
        return std::holds_alternative<GridPlacement>(group.place) ||
               std::holds_alternative<FixedPlacement>(group.place);
    };
    // A robot's position: given, or drawn from its group's region.
    auto position = [&](const RobotGroup& group, std::int64_t i) {
        double x = 0, y = 0;
        std::visit(
            [&](const auto& place) {
                using T = std::decay_t<decltype(place)>;
                if constexpr (std::is_same_v<T, UniformPlacement>) {
                    x = place.x.min + unit_interval(random) * (place.x.max - place.x.min);
                    y = place.y.min + unit_interval(random) * (place.y.max - place.y.min);
                } else if constexpr (std::is_same_v<T, CentralPlacement>) {
                    double r = place.radius * std::sqrt(unit_interval(random));
                    double a = unit_interval(random) * 6.283185307179586;
                    x = place.center.x + r * std::cos(a);
                    y = place.center.y + r * std::sin(a);
                } else if constexpr (std::is_same_v<T, PeripheryPlacement>) {
                    double inner2 = place.inner * place.inner, outer2 = place.outer * place.outer;
                    double r = std::sqrt(inner2 + unit_interval(random) * (outer2 - inner2));
                    double a = unit_interval(random) * 6.283185307179586;
                    x = place.center.x + r * std::cos(a);
                    y = place.center.y + r * std::sin(a);
                } else if constexpr (std::is_same_v<T, GridPlacement>) {
                    x = place.origin.x + place.spacing * static_cast<double>(i % place.columns);
                    y = place.origin.y + place.spacing * static_cast<double>(i / place.columns);
                } else {
                    x = place.points[static_cast<std::size_t>(i)].x;
                    y = place.points[static_cast<std::size_t>(i)].y;
                }
            },
            group.place);
        return std::pair{std::clamp(x, -half_w, half_w), std::clamp(y, -half_h, half_h)};
    };
    for (const RobotGroup& group : p.experiment.robots) {
        if (given(group)) {
            for (std::int64_t i = 0; i < group.count; ++i) {
                auto [x, y] = position(group, i);
                placed.add(x, y);
            }
        }
    }
    std::vector<AgentSetup> out;
    for (std::size_t g = 0; g < p.experiment.robots.size(); ++g) {
        const RobotGroup& group = p.experiment.robots[g];
        for (std::int64_t i = 0; i < group.count; ++i) {
            auto [x, y] = position(group, i);
            if (!given(group)) {
                for (int draw = 1; placed.overlaps(x, y); ++draw) {
                    if (draw == placement_draws) {
                        throw PlacementError(fmt::format(
                            "{}: seed {}: robot {} of the {} group at line {} overlaps a robot "
                            "already placed in each of {} draws; its region is too crowded",
                            p.experiment.name, seed, i + 1,
                            p.module.roles.empty() ? std::string("agent")
                                                   : p.module.roles[p.group_roles[g]],
                            group.location.line, placement_draws));
                    }
                    std::tie(x, y) = position(group, i);
                }
                placed.add(x, y);
            }
            double heading = (unit_interval(random) - 0.5) * 6.283185307179586;
            out.push_back({p.group_roles[g], x, y, heading});
        }
    }
    return out;
}

} // namespace devo::experiment
