// Shape checks: each measure on constructed point sets (a disc, a bar, a limb sticking out of a
// body against a blob pressed flat on it), and the checks of an experiment run end to end.
#include "experiment/binding.h"
#include "experiment/run.h"
#include "experiment/shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using devo::experiment::Point;

// Points on a square grid of `step` inside a disc of `radius` about `centre`.
std::vector<Point> disc(Point centre, double radius, double step = 0.25) {
    std::vector<Point> out;
    for (double x = -radius; x <= radius; x += step) {
        for (double y = -radius; y <= radius; y += step) {
            if (x * x + y * y <= radius * radius) {
                out.push_back({centre.x + x, centre.y + y});
            }
        }
    }
    return out;
}

// `count` robots in a line from `start` along `angle` (radians), `spacing` apart, `width` across.
std::vector<Point> limb(Point start, double angle, int count, double spacing, int width = 1) {
    std::vector<Point> out;
    const double ux = std::cos(angle), uy = std::sin(angle);
    for (int i = 0; i < count; ++i) {
        for (int w = 0; w < width; ++w) {
            double across = (w - (width - 1) / 2.0) * spacing;
            out.push_back({start.x + i * spacing * ux - across * uy,
                           start.y + i * spacing * uy + across * ux});
        }
    }
    return out;
}

// Robots on an arc band around the origin: radii [inner, outer], angles centre +- half (radians).
std::vector<Point> arc(double inner, double outer, double centre, double half, int rings = 3,
                       int per_ring = 12) {
    std::vector<Point> out;
    for (int r = 0; r < rings; ++r) {
        double radius = inner + (outer - inner) * r / std::max(rings - 1, 1);
        for (int k = 0; k < per_ring; ++k) {
            double a = centre - half + 2 * half * k / (per_ring - 1);
            out.push_back({radius * std::cos(a), radius * std::sin(a)});
        }
    }
    return out;
}

TEST(ShapeMeasures, ADiscIsRoundAndABarIsLong) {
    EXPECT_NEAR(devo::experiment::elongation(disc({3, -2}, 2.6)), 1.0, 0.02);
    // A bar 17 long and 2 wide: the standard deviations' ratio, length over width.
    double bar = devo::experiment::elongation(limb({0, 0}, 0.3, 17, 0.5, 2));
    EXPECT_NEAR(bar, std::sqrt((17 * 17 - 1) / 12.0 / ((2 * 2 - 1) / 12.0)), 0.01);
    EXPECT_TRUE(std::isinf(devo::experiment::elongation(limb({1, 1}, 1.0, 5, 0.5))));
}

TEST(ShapeMeasures, ALimbProtrudesAndABlobOnTheEdgeDoesNot) {
    const Point body = devo::experiment::centroid(disc({0, 0}, 2.6));
    const double north = std::numbers::pi / 2;
    // 17 robots straight out of the body's north edge: long away from it, one robot across.
    double out = devo::experiment::protrusion(limb({0, 2.8}, north, 17, 0.4, 2), body);
    EXPECT_GT(out, 5);
    // The same robots pressed flat on the north edge: wider than thick, though elongated.
    std::vector<Point> flat = arc(2.8, 3.4, north, 0.7);
    EXPECT_GT(devo::experiment::elongation(flat), 2);
    EXPECT_LT(devo::experiment::protrusion(flat, body), 1);
    // A round blob beside the body is neither.
    EXPECT_NEAR(devo::experiment::protrusion(disc({0, 4.2}, 1.2), body), 1.0, 0.05);
}

TEST(ShapeMeasures, AnglesSeenFromAPoint) {
    EXPECT_NEAR(devo::experiment::angle_between({0, 5}, {0, -4}, {0, 0}), 180, 1e-9);
    EXPECT_NEAR(devo::experiment::angle_between({2, 0}, {0, 3}, {0, 0}), 90, 1e-9);
    EXPECT_NEAR(devo::experiment::angle_between({2, 1}, {2, 0}, {1, 0}), 45, 1e-9);
    EXPECT_NEAR(devo::experiment::angle_between({3, 0}, {5, 0}, {0, 0}), 0, 1e-9);
}

TEST(ShapeMeasures, ConnectedInTheGraph) {
    std::vector<std::pair<int, int>> edges = {{0, 1}, {1, 2}, {3, 4}};
    EXPECT_TRUE(devo::experiment::connected({0, 1, 2}, edges, 5));
    EXPECT_FALSE(devo::experiment::connected({0, 2}, edges, 5)); // joined only through 1
    EXPECT_FALSE(devo::experiment::connected({1, 3}, edges, 5));
    EXPECT_TRUE(devo::experiment::connected({4}, edges, 5));
    EXPECT_FALSE(devo::experiment::connected({}, edges, 5));
}

// The experiment's run: each check with its measured value, the chain folded on itself.
TEST(ShapeChecks, RunPrintsEveryMeasure) {
    auto load = devo::experiment::load_experiment_file(std::string(DEVO_SOURCE_DIR) +
                                                       "/tests/data/shape_checks.experiment");
    ASSERT_TRUE(load.ok()) << devo::render(*load.diagnostics);
    std::string report;
    auto prepared =
        devo::experiment::prepare_experiment(*load.experiment, {}, *load.diagnostics, report);
    ASSERT_TRUE(prepared) << report << devo::render(*load.diagnostics);
    std::unique_ptr<devo::sim::World> world;
    devo::experiment::RunResult run = devo::experiment::run_experiment(*prepared, 1, world);
    std::vector<std::string> lines;
    for (const auto& c : run.checks) {
        lines.push_back((c.passed ? "pass " : "FAIL ") + c.what + ": " + c.detail);
    }
    ASSERT_EQ(lines.size(), 7u);
    EXPECT_EQ(lines[0], "pass shape: chain has 8 agents: 8 agents");
    EXPECT_EQ(lines[1], "pass shape: chain connected: 8 agents, connected");
    EXPECT_EQ(lines[2], "pass shape: chain touches seed: 1 neighbour pairs");
    EXPECT_EQ(lines[3], "pass shape: loose has 3 agents: 3 agents");
    EXPECT_EQ(lines[4], "FAIL shape: chain elongation >= 10: 2.30 (8 agents)");
    EXPECT_EQ(lines[5], "pass shape: chain protrusion from seed <= 100: 0.71 (8 agents)");
    EXPECT_EQ(lines[6],
              "pass shape: chain and loose seen from seed at 90 +- 90 degrees: 39.4 degrees");
}

// Names that the genome does not have are refused when the experiment is bound to it.
TEST(ShapeChecks, GroupsResolveAgainstTheGenome) {
    auto load = devo::experiment::load_experiment_file(std::string(DEVO_SOURCE_DIR) +
                                                       "/tests/data/shape_checks.experiment");
    ASSERT_TRUE(load.ok());
    devo::experiment::Experiment e = *load.experiment;
    e.expectations[0].groups[0].states[0].value = "bussy";
    e.expectations[0].groups[1].role = "sead";
    std::string report;
    auto prepared = devo::experiment::prepare_experiment(e, {}, *load.diagnostics, report);
    EXPECT_FALSE(prepared);
    std::string rendered = devo::render(*load.diagnostics);
    EXPECT_NE(rendered.find("port end 'X.in' is closed, open or busy, not 'bussy'; did you mean "
                            "'busy'? [state-value]"),
              std::string::npos)
        << rendered;
    EXPECT_NE(rendered.find("genome 'chain' has no role 'sead'; did you mean 'seed'? "
                            "[unknown-role]"),
              std::string::npos)
        << rendered;
}

} // namespace
