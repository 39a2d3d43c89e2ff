// The simulator: neighbourhood graphs, collisions, and deterministic runs of shipped genomes.
#include "experiment/outputs.h"
#include "harness/static_world.h"
#include "runtime/sim/geometry.h"
#include "runtime/sim/grid.h"
#include "runtime/sim/neighbourhood.h"
#include "runtime/sim/portable_random.h"
#include "runtime/sim/world.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <set>
#include <tuple>

namespace {

using Edges = std::vector<std::pair<int, int>>;

TEST(Neighbourhood, DelaunayOfASquareWithItsCentre) {
    std::vector<double> x{0, 1, 1, 0, 0.5};
    std::vector<double> y{0, 0, 1, 1, 0.5};
    Edges edges;
    devo::sim::trimmed_delaunay(x, y, 10.0, edges);
    // The four sides and the four spokes; no diagonal crosses the centre.
    EXPECT_EQ(edges, (Edges{{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}}));
    devo::sim::trimmed_delaunay(x, y, 0.8, edges); // sides are 1.0 long: only the spokes stay
    EXPECT_EQ(edges, (Edges{{0, 4}, {1, 4}, {2, 4}, {3, 4}}));
}

TEST(Neighbourhood, UnitDiskKeepsEveryPairWithinTheCutoff) {
    std::vector<double> x{0, 1, 1, 0, 0.5};
    std::vector<double> y{0, 0, 1, 1, 0.5};
    Edges edges;
    devo::sim::unit_disk(x, y, 1.0, edges);
    EXPECT_EQ(edges, (Edges{{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}}));
    devo::sim::unit_disk(x, y, 1.5, edges);
    EXPECT_EQ(edges.size(), 10u) << "the diagonals (1.41) join too";
}

// The grid finds exactly the pairs a test of every pair finds: clustered and spread points, a
// line of them (a grid one cell high), coincident ones, a range far below the spacing (cells
// wider than the range) and one wider than the whole set; with its memory kept between calls.
// And around() visits every point nearer than its cells reach, once.
TEST(Neighbourhood, TheGridFindsEveryPairWithinTheRange) {
    std::mt19937 random(11);
    devo::sim::UniformGrid grid;
    auto every_pair = [](const std::vector<double>& x, const std::vector<double>& y, double c) {
        Edges out;
        for (std::size_t i = 0; i < x.size(); ++i) {
            for (std::size_t j = i + 1; j < x.size(); ++j) {
                if ((x[j] - x[i]) * (x[j] - x[i]) + (y[j] - y[i]) * (y[j] - y[i]) <= c * c) {
                    out.emplace_back(static_cast<int>(i), static_cast<int>(j));
                }
            }
        }
        return out;
    };
    int pairs = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const double spread = trial % 4 == 0 ? 0.5 : trial % 4 == 1 ? 5 : 40;
        std::uniform_real_distribution<double> coordinate(-spread, spread);
        std::vector<double> x, y;
        for (int i = 0; i < 400; ++i) {
            x.push_back(coordinate(random));
            y.push_back(trial % 10 == 3 ? 2.0 : coordinate(random));
        }
        x.push_back(x[7]);
        y.push_back(y[7]);
        for (double range : {0.001, 0.3, 1.0, 2.5, 100.0}) {
            const Edges expected = every_pair(x, y, range);
            Edges found;
            grid.build(x, y, range);
            grid.pairs_within(range, found);
            for (const auto& [a, b] : found) {
                ASSERT_LT(a, b);
            }
            grid.sort_pairs(found);
            ASSERT_EQ(found, expected) << "trial " << trial << ", range " << range;
            devo::sim::unit_disk(x, y, range, found);
            ASSERT_EQ(found, expected) << "unit_disk, trial " << trial << ", range " << range;
            pairs += static_cast<int>(expected.size());
            // Two cells around: every point within two cell widths, each once, never itself.
            const std::size_t i = static_cast<std::size_t>(trial) % x.size();
            std::vector<int> seen(x.size(), 0);
            grid.around(i, 2, [&](int j) { ++seen[static_cast<std::size_t>(j)]; });
            EXPECT_EQ(seen[i], 0);
            for (std::size_t j = 0; j < x.size(); ++j) {
                ASSERT_LE(seen[j], 1);
                if (j != i && std::hypot(x[j] - x[i], y[j] - y[i]) < 2 * grid.cell()) {
                    ASSERT_EQ(seen[j], 1) << "trial " << trial << ", point " << j;
                }
            }
        }
    }
    EXPECT_GT(pairs, 100000) << "the cases had pairs to find";
    Edges none;
    devo::sim::unit_disk({}, {}, 1.0, none);
    EXPECT_TRUE(none.empty());
}

TEST(Neighbourhood, DelaunayEdgesAreASubsetOfTheUnitDiskAndCoincidentPointsJoin) {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coordinate(-5, 5);
    std::vector<double> x, y;
    for (int i = 0; i < 300; ++i) {
        x.push_back(coordinate(random));
        y.push_back(coordinate(random));
    }
    x.push_back(x[0]); // a robot exactly on top of another
    y.push_back(y[0]);
    Edges delaunay, disk;
    devo::sim::trimmed_delaunay(x, y, 1.2, delaunay);
    devo::sim::unit_disk(x, y, 1.2, disk);
    for (const auto& e : delaunay) {
        EXPECT_TRUE(std::binary_search(disk.begin(), disk.end(), e));
    }
    EXPECT_TRUE(std::binary_search(delaunay.begin(), delaunay.end(), std::make_pair(0, 300)));
    EXPECT_LT(delaunay.size(), disk.size());
}

devo::sim::WorldConfig thesis_world(std::uint32_t seed, std::vector<std::int32_t> params) {
    devo::sim::WorldConfig config;
    config.robot = *devo::sim::find_robot_model("thesis");
    config.arena_width = 16;
    config.arena_height = 16;
    config.cutoff = 1.78; // D = 3.56 d
    config.seed = seed;
    config.params = std::move(params);
    return config;
}

// `agents` robots in a square of side 2 * `half` (the first of role 0, the others of role 1),
// drawn from `seed` the same with any standard library.
std::vector<devo::sim::AgentSetup> scattered(int agents, std::uint32_t seed, double half) {
    std::mt19937_64 random(seed);
    auto coordinate = [&] { return (2 * devo::sim::unit_interval(random) - 1) * half; };
    auto angle = [&] { return (2 * devo::sim::unit_interval(random) - 1) * 3.14159; };
    std::vector<devo::sim::AgentSetup> out;
    for (int i = 0; i < agents; ++i) {
        out.push_back(
            {static_cast<std::uint8_t>(i == 0 ? 0 : 1), coordinate(), coordinate(), angle()});
    }
    return out;
}

// The kept triangulation, repaired after the points move, gives the very graph a fresh build
// does: random robots drifting and jumping, a square grid (four points on every circle, where
// only CGAL's symbolic perturbation decides) with some points moving, points clamped onto a
// wall (a straight hull edge; points that slide past each other along it can fold the kept hull
// over itself with no reflex corner), and points pushed into a corner (where they coincide).
// Over these runs both repairs and rebuilds happen.
TEST(Neighbourhood, RepairedDelaunayIsTheRebuiltOne) {
    struct Scene {
        const char* name;
        std::vector<double> x, y;
        double step;         // largest move per call
        double jump_odds;    // chance that a point jumps anywhere
        bool grid;           // only every 7th point moves, the others keep their grid position
        double wall;         // points are clamped to x <= wall
        double floor = -1e9; // and to y >= floor
    };
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<Scene> scenes;
    {
        Scene drift{"drift", {}, {}, 0.05, 0.0, false, 1e9};
        Scene jumps{"jumps", {}, {}, 0.05, 0.01, false, 1e9};
        Scene wall{"wall", {}, {}, 0.1, 0.0, false, 3.0};
        // Points pushed into a corner of two walls, as robots into a corner of the arena: many
        // pile up on the corner itself, and the graph must not depend on which came first.
        Scene corner{"corner", {}, {}, 0.4, 0.0, false, 3.0, 6.0};
        for (int i = 0; i < 300; ++i) {
            double px = unit(random) * 10, py = unit(random) * 10;
            for (Scene* scene : {&drift, &jumps, &wall, &corner}) {
                scene->x.push_back(std::min(px, scene->wall));
                scene->y.push_back(std::max(py, scene->floor));
            }
        }
        scenes.push_back(drift);
        scenes.push_back(jumps);
        scenes.push_back(wall);
        scenes.push_back(corner);
        Scene grid{"grid", {}, {}, 0.2, 0.0, true, 1e9};
        for (int i = 0; i < 15; ++i) {
            for (int j = 0; j < 15; ++j) {
                grid.x.push_back(i * 0.5);
                grid.y.push_back(j * 0.5);
            }
        }
        scenes.push_back(grid);
    }
    long repairs = 0, rebuilds = 0;
    for (Scene& scene : scenes) {
        SCOPED_TRACE(scene.name);
        devo::sim::DelaunayState state;
        std::uniform_real_distribution<double> move(-scene.step, scene.step);
        for (int call = 0; call < 200; ++call) {
            Edges kept, fresh;
            devo::sim::trimmed_delaunay(scene.x, scene.y, 1.5, kept, state);
            devo::sim::trimmed_delaunay(scene.x, scene.y, 1.5, fresh);
            ASSERT_EQ(kept, fresh) << "call " << call;
            for (std::size_t i = 0; i < scene.x.size(); ++i) {
                if (scene.grid && i % 7 != 0) {
                    continue;
                }
                if (unit(random) < scene.jump_odds) {
                    scene.x[i] = unit(random) * 10;
                    scene.y[i] = unit(random) * 10;
                } else {
                    scene.x[i] += move(random);
                    scene.y[i] += move(random);
                }
                scene.x[i] = std::min(scene.x[i], scene.wall);
                scene.y[i] = std::max(scene.y[i], scene.floor);
            }
        }
        repairs += state.repairs;
        rebuilds += state.rebuilds;
    }
    EXPECT_GT(repairs, 400) << "most calls repair";
    EXPECT_GT(rebuilds, 4) << "and some rebuild";
    std::printf("repairs %ld, rebuilds %ld\n", repairs, rebuilds);
}

// The edge geometry lanes at a time (2 or 4) is the scalar code's, bit for bit: on the axes and
// diagonals (where the scalar code branches), at zero and -0, at +-pi (which wraps), at the
// octant boundary tan(pi/8), and on 200,000 random vectors from 1e-6 to 100 world units.
TEST(Geometry, EdgesSeveralAtATimeAreTheScalarCodeBitForBit) {
    namespace g = devo::sim::geometry;
    std::vector<std::pair<double, double>> vectors;
    const double special[] = {0.0,    -0.0,    1.0, -1.0, 0.41421356237309503, -0.41421356237309503,
                              1e-300, -1e-300, 2.5, -2.5};
    for (double dx : special) {
        for (double dy : special) {
            vectors.emplace_back(dx, dy);
        }
    }
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> exponent(-6, 2), unit(-1, 1);
    for (int i = 0; i < 200000; ++i) {
        vectors.emplace_back(unit(random) * std::pow(10, exponent(random)),
                             unit(random) * std::pow(10, exponent(random)));
    }
    int wrapped = 0;
    static_assert(g::lanes == 2 || g::lanes == 4 || g::lanes == 8,
                  "SSE2, or AVX or AVX-512 where the build has it");
    const auto lanes = static_cast<std::size_t>(g::lanes);
    for (std::size_t i = 0; i + lanes <= vectors.size(); i += lanes) {
        g::Doubles dx = g::build([&](std::size_t k) { return vectors[i + k].first; });
        g::Doubles dy = g::build([&](std::size_t k) { return vectors[i + k].second; });
        g::Edge two[g::lanes];
        g::edges(dx, dy, two);
        for (int k = 0; k < g::lanes; ++k) {
            const auto [x, y] = vectors[i + static_cast<std::size_t>(k)];
            const g::Edge one = g::edge(x, y);
            ASSERT_EQ(two[k].angle, one.angle) << "dx " << x << " dy " << y;
            ASSERT_EQ(two[k].distance, one.distance) << "dx " << x << " dy " << y;
            wrapped += one.angle == -32768 ? 1 : 0;
        }
    }
    EXPECT_GT(wrapped, 0) << "the cases at +-pi were covered";
    // And the scalar code's own units: a quarter turn is 16384 bau; 1 MU is 1000 thousandths.
    EXPECT_EQ(g::edge(0, 1).angle, 16384);
    EXPECT_EQ(g::edge(-1, 0).angle, -32768);
    EXPECT_EQ(g::edge(3, 4).distance, 5000);
}

// A robot's turn in one step: sine and cosine by series within half a radian, within an ulp
// or so of libm's (on a fine grid and on random turns); beyond it, libm's own.
TEST(Geometry, TurnSineAndCosineAreLibms) {
    namespace g = devo::sim::geometry;
    auto ulps = [](double a, double b) {
        return std::abs(a - b) / std::max(std::numeric_limits<double>::denorm_min(),
                                          std::abs(std::nextafter(b, 2 * b) - b));
    };
    std::vector<double> turns;
    for (int k = -50000; k <= 50000; ++k) {
        turns.push_back(k * 1e-5);
    }
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> unit(-0.5, 0.5);
    for (int i = 0; i < 100000; ++i) {
        turns.push_back(unit(random));
    }
    double worst = 0;
    for (double t : turns) {
        const g::SineCosine r = g::turn_sin_cos(t);
        worst = std::max({worst, ulps(r.sin, std::sin(t)), ulps(r.cos, std::cos(t))});
    }
    EXPECT_LE(worst, 2.0);
    for (double t : {0.5000001, -0.7, 2.9, -3.1}) {
        EXPECT_EQ(g::turn_sin_cos(t).sin, std::sin(t));
        EXPECT_EQ(g::turn_sin_cos(t).cos, std::cos(t));
    }
}

// The heading's unit vector is turned with the heading rather than computed from it: over
// 20,000 steps of a random walk, every step's drive is along the heading the robot then has.
TEST(World, ARandomWalkerDrivesAlongItsHeading) {
    auto genome = devo::testing::compile_text(
        "wander.genome", "genome wander; role plain;\nrule go { move random_walk; }\n");
    auto config = thesis_world(3, {});
    config.arena_width = config.arena_height = 4000;
    devo::sim::World world(*genome.program, *genome.code, config, {{0, 0.0, 0.0, 2.0}});
    const double drive = config.robot.speed * config.robot.step_seconds;
    double worst = 0;
    for (int step = 0; step < 20000; ++step) {
        const double x = world.x(0), y = world.y(0);
        world.step();
        worst = std::max({worst, std::abs((world.x(0) - x) / drive - std::cos(world.heading(0))),
                          std::abs((world.y(0) - y) / drive - std::sin(world.heading(0)))});
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(std::hypot(world.x(0), world.y(0)), 1.0) << "it went somewhere";
}

TEST(World, RobotsNeverOverlapAndStayInTheArena) {
    auto genome =
        devo::testing::compile_file(std::string(DEVO_SOURCE_DIR) + "/genomes/branched.genome");
    devo::sim::World world(*genome.program, *genome.code, thesis_world(5, {}),
                           scattered(40, 5, 2.0));
    for (int step = 0; step < 300; ++step) {
        world.step();
    }
    double worst = 1e9;
    for (int a = 0; a < world.size(); ++a) {
        EXPECT_LE(std::abs(world.x(a)), 8 - 0.25 + 1e-9);
        EXPECT_LE(std::abs(world.y(a)), 8 - 0.25 + 1e-9);
        for (int b = a + 1; b < world.size(); ++b) {
            worst = std::min(worst, std::hypot(world.x(a) - world.x(b), world.y(a) - world.y(b)));
        }
    }
    EXPECT_GT(worst, 0.5 * 0.999) << "collision resolution keeps robots apart";
}

// Programs that read no geometry (no spring, no n.dist or n.angle) are given none; any that
// reads some is given all of it, by every path it can read it.
TEST(World, NeighbourGeometryIsGivenToProgramsThatReadIt) {
    const std::string head = "genome g; role plain;\n"
                             "state near : bool = false; state ahead : bool = false;\n";
    const std::string no_spring = "class anyone(n) when true { spring off; messages; }\n";
    const std::string spring = "class anyone(n) when true { spring 1.0, 0.6; messages; }\n";
    const std::string reads = "rule look { near = exists(m where m.dist < 0.9);\n"
                              "  ahead = exists(m where abs(m.angle) < 20); }\n";
    const std::string halts = "rule stay { move halt; }\n";
    // Two robots 0.8 apart along x, the first facing the second.
    const std::vector<devo::sim::AgentSetup> pair{{0, -0.4, 0, 0}, {0, 0.4, 0, 0}};
    struct Case {
        std::string text;
        bool needs;
        bool reads;
    };
    for (const Case& c :
         {Case{head + no_spring + halts, false, false}, Case{head + spring + halts, true, false},
          Case{head + no_spring + reads + halts, true, true}}) {
        SCOPED_TRACE(c.text);
        auto genome = devo::testing::compile_text("g.genome", c.text);
        EXPECT_EQ(devo::core::needs_neighbour_geometry(*genome.program), c.needs);
        EXPECT_EQ(devo::core::reads_neighbour_geometry(*genome.program), c.reads);
        devo::sim::World world(*genome.program, *genome.code, thesis_world(1, {}), pair);
        world.step();
        const auto& first = world.agent(0);
        ASSERT_EQ(first.neighbour_count(), 1);
        EXPECT_EQ(first.neighbour(0).distance, c.needs ? 800 : 0);
        EXPECT_EQ(first.neighbour(0).angle, 0); // dead ahead, or not given
        EXPECT_EQ(world.agent(1).neighbour(0).angle, c.needs ? -32768 : 0);
        EXPECT_EQ(first.slot(0), c.reads ? 1 : 0) << "near";
        EXPECT_EQ(first.slot(1), c.reads ? 1 : 0) << "ahead";
    }
}

// Over the core's capacity a table keeps the nearest neighbours (in id order), whether or not
// the program reads their geometry.
TEST(World, OverCapacityTheNearestNeighboursAreKept) {
    const std::string head = "genome g; role plain;\nrule stay { move halt; }\n";
    std::vector<devo::sim::AgentSetup> robots{{0, 0, 0, 0}};
    for (int i = 1; i < 20; ++i) { // further for lower ids: the nearest are the highest ids
        const double r = 3.0 - 0.1 * i;
        robots.push_back({0, r * std::cos(0.7 * i), r * std::sin(0.7 * i), 0});
    }
    auto config = thesis_world(1, {});
    config.neighbourhood = devo::sim::NeighbourhoodModel::UnitDisk;
    config.cutoff = 10;
    for (const char* spring : {"spring off;", "spring 1.0, 0.6;"}) {
        SCOPED_TRACE(spring);
        auto genome = devo::testing::compile_text(
            "g.genome", head + "class anyone(n) when true { " + spring + " messages; }\n");
        devo::sim::World world(*genome.program, *genome.code, config, robots);
        world.step();
        const auto& centre = world.agent(0);
        ASSERT_EQ(centre.neighbour_count(), devo::core::CoreLimits::neighbours);
        for (int k = 0; k < centre.neighbour_count(); ++k) {
            EXPECT_EQ(centre.neighbour(k).id, 20 - devo::core::CoreLimits::neighbours + k);
        }
    }
}

// Bodies collide whatever the neighbourhood: robots told of their neighbours only every 25 steps
// (a slow camera), or never (a unit-disk cutoff below their diameter), still push each other
// rather than pass through.
// One cutoff per neighbour class, as the thesis's D_body and D_limb: the experiment's cutoff
// bounds the graph, and a class condition on `n.dist` bounds its class (docs/experiments.md).
// A robot with neighbours 0.8, 1.2 and 1.6 away, a graph cutoff of 1.78 and class cutoffs of
// 1.0 and 1.4 (params, so that an experiment may set them): one neighbour in each class and
// one in neither.
TEST(World, EachClassMayHaveItsOwnCutoff) {
    auto genome = devo::testing::compile_text("cutoffs.genome", R"(genome cutoffs;
role plain;
param D_near : real in 0.0..10.0 = 1.0;
param D_mid : real in 0.0..10.0 = 1.4;
state near : int in 0..16 = 0;
state mid : int in 0..16 = 0;
state all : int in 0..16 = 0;
class near_class(n) when n.dist <= D_near { spring off; messages; }
class mid_class(n) when n.dist <= D_mid { spring off; messages; }
class beyond(n) when true { spring off; messages; }
rule look {
    near = count(m in near_class);
    mid = count(m in mid_class);
    all = count(m);
    move halt;
}
)");
    // On a line, the centre robot's neighbours are its two sides; the third robot is beside.
    const std::vector<devo::sim::AgentSetup> robots{
        {0, 0, 0, 0}, {0, 0.8, 0, 0}, {0, -1.2, 0, 0}, {0, 0, 1.6, 0}};
    for (const auto& [d_near, d_mid, near, mid] :
         {std::tuple{1.0, 1.4, 1, 1}, std::tuple{1.3, 1.7, 2, 1}, std::tuple{0.5, 1.0, 0, 1}}) {
        auto config = thesis_world(1, {});
        config.cutoff = 1.78;
        config.params = {static_cast<std::int32_t>(d_near * 1000),
                         static_cast<std::int32_t>(d_mid * 1000)};
        devo::sim::World world(*genome.program, *genome.code, config, robots);
        world.step();
        world.step();
        const auto& centre = world.agent(0);
        ASSERT_EQ(centre.slot(genome.slot("all")), 3) << "the graph has all three";
        EXPECT_EQ(centre.slot(genome.slot("near")), near) << d_near;
        EXPECT_EQ(centre.slot(genome.slot("mid")), mid) << d_mid;
    }
}

// A robot at the origin and a post: the explore genome (posts halt).
devo::testing::CompiledGenome explore_genome() {
    return devo::testing::compile_text("explore.genome", R"(genome explore;
role explorer, post;
state exploring : bool = false;
init explorer { exploring = true; }
rule go {
    if exploring { move explore; } else { move halt; }
}
)");
}

// Sensor k faces 22.5 + 45 k degrees clockwise from the heading.
double sensor_bearing(int k) {
    return -(22.5 + 45.0 * k) * std::acos(-1.0) / 180;
}

// The eight side sensors, one post at a time around the robot at three headings: each sees its
// own cone, out to its reach; a post on the edge between two cones is seen by both, and a near
// post by three. Walls: what each cone reaches past.
TEST(World, EightProximitySensorsSeeTheirCones) {
    auto genome = explore_genome();
    const auto config = thesis_world(1, {}); // reach: 0.25 beyond a body of radius 0.25
    auto seen = [&](double heading, double bearing, double distance) {
        const double at = heading + bearing;
        devo::sim::World world(
            *genome.program, *genome.code, config,
            {{0, 0, 0, heading}, {1, distance * std::cos(at), distance * std::sin(at), 0}});
        return world.proximity(0);
    };
    for (double heading : {0.0, 1.0, -2.5}) {
        SCOPED_TRACE(heading);
        for (int k = 0; k < 8; ++k) {
            SCOPED_TRACE(k);
            // At 0.72 the post spans 20.3 degrees either side of its bearing: one cone only.
            EXPECT_EQ(seen(heading, sensor_bearing(k), 0.72), 1u << k);
            // Its near edge 0.05 beyond reach: nothing.
            EXPECT_EQ(seen(heading, sensor_bearing(k), 0.80), 0u);
            // On the edge between sensors k and k + 1: both.
            EXPECT_EQ(seen(heading, sensor_bearing(k) - std::acos(-1.0) / 8, 0.72),
                      (1u << k) | (1u << (k + 1) % 8));
        }
        // Near, a post spans more than a cone: at 0.55, 27 degrees either side.
        EXPECT_EQ(seen(heading, sensor_bearing(0), 0.55), 0x83u);
    }
    // Walls: the arena is 16 x 16, so a robot at x = 7.6 has the east wall 0.4 away, which only
    // the cones reaching past 0.8 of the reach toward it see (the front pair, facing east).
    auto walls = [&](double x, double y, double heading) {
        devo::sim::World world(*genome.program, *genome.code, config, {{0, x, y, heading}});
        return world.proximity(0);
    };
    EXPECT_EQ(walls(7.6, 0, 0), 0x81u);
    EXPECT_EQ(walls(7.6, 0, std::acos(-1.0) / 2), 0x06u); // facing north: the right side
    EXPECT_EQ(walls(0, 0, 0), 0u);
    // In the north-east corner, 0.3 from both walls: every cone reaching past 0.6 toward one.
    EXPECT_EQ(walls(7.7, 7.7, 0), 0xF3u);
}

// Explore reads four of the eight sensors (thesis 5.1 alpha): a robot or a wall seen by the
// front pair turns the explorer left on the spot; one seen by the right side only keeps it
// driving straight; nothing there curves it gently right. One step of an explorer facing +x at
// the origin, with a halted robot placed around it.
TEST(World, ExploreTurnsAtWhatItsSensorsSee) {
    auto genome = explore_genome();
    const auto config = thesis_world(1, {});
    const double max_turn = config.robot.turn_rate * config.robot.step_seconds;
    const double drive = config.robot.speed * config.robot.step_seconds;
    struct Case {
        const char* what;
        double bearing, distance; // of the post
        double turn;
        bool drives;
    };
    const double left = max_turn, curve = -max_turn / 8;
    for (const Case& c :
         {Case{"ahead: the front pair", 0, 0.7, left, false},
          Case{"front-right (sensor 0)", sensor_bearing(0), 0.72, left, false},
          Case{"front-left (sensor 7)", sensor_bearing(7), 0.72, left, false},
          Case{"right-front (sensor 1)", sensor_bearing(1), 0.72, 0, true},
          Case{"right (sensors 1 and 2)", -std::acos(-1.0) / 2, 0.7, 0, true},
          Case{"right-rear (sensor 2)", sensor_bearing(2), 0.72, 0, true},
          Case{"rear-right (sensor 3)", sensor_bearing(3), 0.72, curve, true},
          Case{"left (sensors 5 and 6)", std::acos(-1.0) / 2, 0.7, curve, true},
          Case{"ahead, out of reach", 0, 0.8, curve, true}, Case{"nothing", 0.8, 6, curve, true}}) {
        SCOPED_TRACE(c.what);
        const double post_x = c.distance * std::cos(c.bearing);
        const double post_y = c.distance * std::sin(c.bearing);
        devo::sim::World world(*genome.program, *genome.code, config,
                               {{0, 0, 0, 0}, {1, post_x, post_y, 0}});
        world.step();
        EXPECT_NEAR(world.heading(0), c.turn, 1e-12);
        EXPECT_NEAR(world.x(0), c.drives ? drive * std::cos(c.turn) : 0, 1e-12);
        EXPECT_EQ(world.x(1), post_x) << "the post stays";
    }
    // A wall ahead: the arena is 16 wide, so its east wall is 0.4 ahead of a robot at x = 7.6.
    devo::sim::World walled(*genome.program, *genome.code, config, {{0, 7.6, 0, 0}});
    walled.step();
    EXPECT_NEAR(walled.heading(0), max_turn, 1e-12);
}

// An anchor and a walker link; then the walker random-walks away. With `linked_always` (the
// default) the two stay in each other's tables wherever the walker goes, on either model;
// with it off, they drop out once the graph no longer joins them.
TEST(World, LinkedRobotsStayNeighboursAtAnyDistance) {
    auto genome = devo::testing::compile_text("tether.genome", R"(genome tether;
port X capacity 1;
gradient x_g over link X;
role anchor, walker;
class tied(n) when linked(n) { spring 1.0, 0.9; messages; }
class other(n) when true { spring off; messages; }
init anchor { close X.in; open X.out; become source x_g; }
init walker { open X.in; close X.out; }
rule go {
    if is_source(x_g) or not defined(x_g) { move halt; } else { move random_walk; }
}
)");
    for (auto model : {devo::sim::NeighbourhoodModel::TrimmedDelaunay,
                       devo::sim::NeighbourhoodModel::UnitDisk}) {
        for (bool always : {true, false}) {
            SCOPED_TRACE(::testing::Message() << "model " << static_cast<int>(model)
                                              << (always ? ", linked always" : ", graph only"));
            auto config = thesis_world(7, {});
            config.neighbourhood = model;
            config.linked_always = always;
            devo::sim::World world(*genome.program, *genome.code, config,
                                   {{0, 0, 0, 0}, {1, 0.8, 0, 0}});
            auto walker_in_table = [&]() -> const devo::core::NeighbourEntry* {
                const auto& anchor = world.agent(0);
                for (int k = 0; k < anchor.neighbour_count(); ++k) {
                    if (anchor.neighbour(k).id == 1) {
                        return &anchor.neighbour(k);
                    }
                }
                return nullptr;
            };
            int step = 0;
            for (; step < 100 && world.agent(0).link_count() == 0; ++step) {
                world.step();
            }
            ASSERT_EQ(world.agent(0).link_count(), 1) << "linked by step " << step;
            // Until the walker is three cutoffs away (its table entry is as the step began).
            bool far = false;
            for (; step < 20000 && !far; ++step) {
                const double away = std::hypot(world.x(1) - world.x(0), world.y(1) - world.y(0));
                world.step();
                far = away > 3 * config.cutoff;
                ASSERT_EQ(world.agent(0).link_count(), 1) << "the link holds";
                if (always) {
                    const devo::core::NeighbourEntry* walker = walker_in_table();
                    ASSERT_NE(walker, nullptr) << "step " << step << ", " << away << " away";
                    EXPECT_EQ(walker->distance, devo::sim::geometry::round_to_int(away * 1000));
                } else if (away > config.cutoff) {
                    ASSERT_EQ(walker_in_table(), nullptr) << "step " << step << ", " << away;
                }
            }
            EXPECT_TRUE(far) << "the walker never got three cutoffs away";
        }
    }
}

TEST(World, RobotsCollideBetweenNeighbourhoodRefreshes) {
    auto genome = devo::testing::compile_text(
        "wander.genome", "genome wander; role plain;\nrule go { move random_walk; }\n");
    for (auto model : {devo::sim::NeighbourhoodModel::TrimmedDelaunay,
                       devo::sim::NeighbourhoodModel::UnitDisk}) {
        auto config = thesis_world(3, {});
        config.arena_width = config.arena_height = 10;
        config.neighbourhood = model;
        config.cutoff = model == devo::sim::NeighbourhoodModel::UnitDisk ? 0.3 : 1.78;
        config.refresh_period = 25;
        auto robots = scattered(60, 3, 4.5);
        for (auto& robot : robots) {
            robot.role = 0;
        }
        devo::sim::World world(*genome.program, *genome.code, config, robots);
        double worst = 1e9;
        for (int step = 1; step <= 400; ++step) {
            world.step();
            for (int a = 0; step % 10 == 0 && a < world.size(); ++a) {
                for (int b = a + 1; b < world.size(); ++b) {
                    worst = std::min(worst,
                                     std::hypot(world.x(a) - world.x(b), world.y(a) - world.y(b)));
                }
            }
        }
        // Random walkers drive into each other every step; what the relaxation's rounds leave
        // in a crowd is below a thousandth of the diameter with its over-relaxation (3% with
        // rounds that push pairs just apart; passing through would leave pairs nearly on top
        // of each other: the neighbourhood alone found none here).
        EXPECT_GT(worst, 0.5 * 0.999) << "model " << static_cast<int>(model);
    }
}

TEST(World, SameSeedSameWorldHash) {
    auto genome =
        devo::testing::compile_file(std::string(DEVO_SOURCE_DIR) + "/genomes/branched.genome");
    auto run = [&](std::uint32_t seed) {
        devo::sim::World world(*genome.program, *genome.code, thesis_world(seed, {}),
                               scattered(13, seed, 2.0));
        for (int step = 0; step < 200; ++step) {
            world.step();
        }
        return world.hash();
    };
    std::uint64_t first = run(42);
    EXPECT_EQ(first, run(42));
    EXPECT_NE(first, run(43));
    // Pinned: a change to the core, the genome or the physics that alters a run changes this
    // constant, and the reviewer decides whether it should (Box2D's determinism test).
    EXPECT_EQ(first, 0xa916630180bde06full) << std::hex << "hash 0x" << first;
}

} // namespace

namespace {

// Follows P.out links from `from`: the agents of a chain in order.
std::vector<int> chain(const devo::sim::World& world, int from, int port) {
    std::vector<int> out{from};
    for (;;) {
        const auto& agent = world.agent(out.back());
        int next = -1;
        for (int l = 0; l < agent.link_count(); ++l) {
            if (agent.link(l).port == port && agent.link(l).end == 1) {
                next = agent.link(l).peer;
            }
        }
        if (next < 0 || out.size() > 64) {
            return out;
        }
        out.push_back(next);
    }
}

// Thesis 5.2.1: 13 robots, x_N = 7, y_N = 3 grow a 7-chain with 2-agent legs at positions
// 1, 3, 5. This pins the share the simulator reaches today over 20 seeds (the issue's bar,
// 95% of 100 seeds, is the experiment suite's job).
TEST(WorldPhenotype, ThirteenRobotBranchedCreature) {
    auto genome =
        devo::testing::compile_file(std::string(DEVO_SOURCE_DIR) + "/genomes/branched.genome");
    std::vector<std::int32_t> params = genome.params({{"x_N", 7}, {"y_N", 3}});
    int grown = 0;
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
        devo::sim::World world(*genome.program, *genome.code, thesis_world(seed, params),
                               scattered(13, seed, 2.0));
        for (int step = 0; step < 3000; ++step) {
            world.step();
        }
        std::vector<int> body = chain(world, 0, 0);
        bool ok = body.size() == 7;
        for (std::size_t i = 0; ok && i < body.size(); ++i) {
            ok = chain(world, body[i], 1).size() == (i % 2 == 1 ? 3u : 1u);
        }
        grown += ok ? 1 : 0;
    }
    EXPECT_GE(grown, 17) << grown << " of 20 seeds grew the creature";
}

} // namespace

namespace {

TEST(Run, ExperimentRunsWithATraceEveryKSteps) {
    auto load = devo::experiment::load_experiment_file(std::string(DEVO_SOURCE_DIR) +
                                                       "/genomes/chain_9.experiment");
    ASSERT_TRUE(load.ok()) << devo::render(*load.diagnostics);
    std::string genome_report;
    auto prepared = devo::experiment::prepare_experiment(*load.experiment, {"x_N=4"},
                                                         *load.diagnostics, genome_report);
    ASSERT_TRUE(prepared) << devo::render(*load.diagnostics) << genome_report;
    std::vector<std::int64_t> observed;
    std::vector<std::int64_t> progress;
    devo::experiment::RunObserver observer;
    observer.every = 700;
    observer.observe = [&](const devo::sim::World&, std::int64_t step) {
        observed.push_back(step);
    };
    observer.progress_every = 500;
    observer.progress = [&](std::int64_t step) { progress.push_back(step); };
    std::unique_ptr<devo::sim::World> world;
    devo::experiment::RunResult run =
        devo::experiment::run_experiment(*prepared, 1, world, observer);
    // The world as placed, every 700 steps, and after the last step.
    ASSERT_EQ(run.steps, 3000);
    std::vector<std::int64_t> expected;
    for (std::int64_t step = 0; step <= run.steps; step += 700) {
        expected.push_back(step);
    }
    if (expected.back() != run.steps) {
        expected.push_back(run.steps);
    }
    EXPECT_EQ(observed, expected);
    std::vector<std::int64_t> expected_progress;
    for (std::int64_t step = 500; step <= run.steps; step += 500) {
        expected_progress.push_back(step);
    }
    EXPECT_EQ(progress, expected_progress);
    for (double s : run.stage_seconds) {
        EXPECT_EQ(s, 0.0) << "stages are timed only when asked";
    }
    EXPECT_FALSE(run.passed) << "x_N = 4 grows a 4-chain, not the 9-chain the file expects";
    std::string header = devo::experiment::trace_header(*prepared, 1);
    EXPECT_NE(header.find("\"slots\":[\"x_g\""), std::string::npos) << header;
    std::string line = devo::experiment::trace_line(*prepared, *world, run.steps);
    EXPECT_EQ(line.rfind("{\"agents\":[", 0), 0u) << line.substr(0, 80);
    EXPECT_EQ(line.back(), '\n');
}

// Loads a shipped experiment and binds it, with `sets` as --set options, on the tests' engine.
std::optional<devo::experiment::PreparedExperiment>
prepared_experiment(const std::string& file, const std::vector<std::string>& sets = {}) {
    auto load =
        devo::experiment::load_experiment_file(std::string(DEVO_SOURCE_DIR) + "/genomes/" + file);
    EXPECT_TRUE(load.ok()) << devo::render(*load.diagnostics);
    if (!load.ok()) {
        return std::nullopt;
    }
    std::string genome_report;
    auto prepared = devo::experiment::prepare_experiment(*load.experiment, sets, *load.diagnostics,
                                                         genome_report);
    EXPECT_TRUE(prepared) << devo::render(*load.diagnostics) << genome_report;
    if (prepared) {
        std::string error;
        const bool cpp = devo::testing::test_engine() == devo::testing::Engine::Cpp;
        EXPECT_TRUE(devo::experiment::use_engine(
            *prepared, cpp ? devo::experiment::Engine::Cpp : devo::experiment::Engine::Vm, error))
            << error;
    }
    return prepared;
}

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
        ++n;
    }
    return n;
}

TEST(Run, SummaryDescribesTheFinalWorld) {
    auto prepared = prepared_experiment("chain_9.experiment");
    ASSERT_TRUE(prepared);
    devo::experiment::RunObserver timed;
    timed.timed = true;
    std::unique_ptr<devo::sim::World> world;
    devo::experiment::RunResult run = devo::experiment::run_experiment(*prepared, 3, world, timed);
    ASSERT_TRUE(run.passed) << "seed 3 grows the 9-chain";
    nlohmann::json summary =
        nlohmann::json::parse(devo::experiment::summary_json(*prepared, *world, run));
    EXPECT_EQ(summary["experiment"], "chain-9");
    EXPECT_EQ(summary["seed"], 3);
    EXPECT_EQ(summary["steps"], run.steps);
    ASSERT_EQ(summary["agents"].size(), 12u);
    EXPECT_EQ(summary["agents"][0]["role"], "seed");
    int free = 0;
    for (const auto& agent : summary["agents"]) {
        free += agent["role"] == "free";
        EXPECT_TRUE(agent["state"].contains("x_g")) << agent.dump();
        EXPECT_EQ(agent["phase"], "main") << "the chain genome declares no phases";
    }
    EXPECT_EQ(free, 11);
    // A 9-chain: eight X links, each from the agent that grew it to its recruit.
    ASSERT_EQ(summary["links"].size(), 8u);
    std::set<int> recruits;
    for (const auto& link : summary["links"]) {
        EXPECT_EQ(link["port"], "X");
        recruits.insert(link["to"].get<int>());
        const devo::core::Agent& from = world->agent(link["from"].get<int>());
        bool found = false;
        for (int l = 0; l < from.link_count(); ++l) {
            found |= from.link(l).peer == link["to"].get<int>() && from.link(l).end == 1;
        }
        EXPECT_TRUE(found) << link.dump();
    }
    EXPECT_EQ(recruits.size(), 8u);
    EXPECT_EQ(recruits.count(0), 0u) << "the seed recruits, it is not recruited";
    // The trace's line of the final world lists the same links, and each agent's link count.
    nlohmann::json line =
        nlohmann::json::parse(devo::experiment::trace_line(*prepared, *world, run.steps));
    EXPECT_EQ(line["links"], summary["links"]);
    int ends = 0;
    for (const auto& agent : line["agents"]) {
        ends += agent["links"].get<int>();
    }
    EXPECT_EQ(ends, 16) << "8 links, two ends each";
    ASSERT_EQ(summary["expectations"].size(), run.checks.size());
    for (std::size_t c = 0; c < run.checks.size(); ++c) {
        EXPECT_EQ(summary["expectations"][c]["check"], run.checks[c].what);
        EXPECT_EQ(summary["expectations"][c]["passed"], true);
    }
    // Timings: the stages took some of the run's time, and not more than all of it.
    const auto& stages = summary["timings"]["stages"];
    double staged = 0;
    for (const char* stage : {"neighbourhood", "sense", "genome", "physics"}) {
        ASSERT_TRUE(stages.contains(stage)) << stages.dump();
        EXPECT_GT(stages[stage].get<double>(), 0.0) << stage;
        staged += stages[stage].get<double>();
    }
    EXPECT_LE(staged, summary["timings"]["seconds"].get<double>());
    EXPECT_GT(summary["timings"]["robot_steps_per_second"].get<double>(), 0.0);
}

TEST(Run, SummaryListsAreArraysWhenEmpty) {
    auto prepared = prepared_experiment("chain_9.experiment");
    ASSERT_TRUE(prepared);
    prepared->experiment.steps = 1; // too soon for any link
    prepared->experiment.expectations.clear();
    std::unique_ptr<devo::sim::World> world;
    devo::experiment::RunResult run = devo::experiment::run_experiment(*prepared, 3, world);
    nlohmann::json summary =
        nlohmann::json::parse(devo::experiment::summary_json(*prepared, *world, run));
    ASSERT_TRUE(summary["links"].is_array()) << summary["links"].dump();
    EXPECT_TRUE(summary["links"].empty());
    ASSERT_TRUE(summary["expectations"].is_array());
    EXPECT_TRUE(summary["expectations"].empty());
    EXPECT_EQ(summary["timings"]["stages"]["genome"], 0.0) << "not timed";
}

TEST(Run, PictureDrawsRobotsLinksAndALegend) {
    auto prepared = prepared_experiment("t_shape.experiment");
    ASSERT_TRUE(prepared);
    std::unique_ptr<devo::sim::World> world;
    devo::experiment::RunResult run = devo::experiment::run_experiment(*prepared, 1, world);
    ASSERT_TRUE(run.passed);
    std::string svg = devo::experiment::picture_svg(*prepared, *world);
    EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(count_of(svg, "<title>agent "), static_cast<std::size_t>(world->size()));
    // The 3 + 6 T: eight links, each an arrow in its port's colour.
    EXPECT_EQ(count_of(svg, " link "), 8u);
    EXPECT_EQ(count_of(svg, "marker-end=\"url(#port"), 8u + prepared->module.ports.size());
    for (std::size_t k = 0; k < prepared->module.ports.size(); ++k) {
        EXPECT_NE(svg.find(fmt::format("<marker id=\"port{}\"", k)), std::string::npos);
        EXPECT_NE(svg.find(">port " + prepared->module.ports[k].name + "</text>"),
                  std::string::npos)
            << "the legend names port " << prepared->module.ports[k].name;
    }
    for (const std::string& role : prepared->module.roles) {
        EXPECT_NE(svg.find(">" + role + "</text>"), std::string::npos)
            << "the legend names role " << role;
    }
    EXPECT_NE(svg.find(">neighbours</text>"), std::string::npos);
}

// Every shipped experiment's robots, as placed for a seed: each in its group's region and inside
// the walls, and no two bodies overlapping.
TEST(Run, PlacementsKeepToTheirRegionsWithoutOverlaps) {
    std::vector<std::string> files;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(DEVO_SOURCE_DIR) + "/genomes")) {
        if (entry.path().extension() == ".experiment") {
            files.push_back(entry.path().filename().string());
        }
    }
    ASSERT_GE(files.size(), 9u);
    for (const std::string& file : files) {
        auto prepared = prepared_experiment(file);
        ASSERT_TRUE(prepared) << file;
        prepared->experiment.steps = 0; // the world as placed
        const double r = prepared->world.robot.radius;
        const double half_w = prepared->world.arena_width / 2,
                     half_h = prepared->world.arena_height / 2;
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            std::unique_ptr<devo::sim::World> world;
            devo::experiment::run_experiment(*prepared, seed, world);
            int a = 0;
            for (const devo::experiment::RobotGroup& group : prepared->experiment.robots) {
                for (std::int64_t i = 0; i < group.count; ++i, ++a) {
                    const double x = world->x(a), y = world->y(a);
                    SCOPED_TRACE(
                        fmt::format("{} seed {} robot {} at ({}, {})", file, seed, a, x, y));
                    EXPECT_LE(std::abs(x), half_w - r + 1e-12);
                    EXPECT_LE(std::abs(y), half_h - r + 1e-12);
                    std::visit(
                        [&](const auto& place) {
                            using T = std::decay_t<decltype(place)>;
                            if constexpr (std::is_same_v<T, devo::experiment::UniformPlacement>) {
                                EXPECT_TRUE(x >= place.x.min && x <= place.x.max &&
                                            y >= place.y.min && y <= place.y.max);
                            } else if constexpr (std::is_same_v<
                                                     T, devo::experiment::CentralPlacement>) {
                                EXPECT_LE(std::hypot(x - place.center.x, y - place.center.y),
                                          place.radius + 1e-12);
                            } else if constexpr (std::is_same_v<
                                                     T, devo::experiment::PeripheryPlacement>) {
                                double d = std::hypot(x - place.center.x, y - place.center.y);
                                EXPECT_TRUE(d >= place.inner - 1e-12 && d <= place.outer + 1e-12);
                            } else if constexpr (std::is_same_v<T,
                                                                devo::experiment::FixedPlacement>) {
                                EXPECT_EQ(x, place.points[static_cast<std::size_t>(i)].x);
                                EXPECT_EQ(y, place.points[static_cast<std::size_t>(i)].y);
                            }
                        },
                        group.place);
                }
            }
            ASSERT_EQ(a, world->size());
            for (int i = 0; i < world->size(); ++i) {
                for (int j = i + 1; j < world->size(); ++j) {
                    EXPECT_GE(std::hypot(world->x(i) - world->x(j), world->y(i) - world->y(j)),
                              2 * r)
                        << file << " seed " << seed << ": robots " << i << " and " << j;
                }
            }
        }
    }
}

// A region too crowded for the sampler, though the loader's area check passes: the run says so.
TEST(Run, ACrowdedPlacementIsReportedNotOverlapped) {
    auto load = devo::experiment::load_experiment_file(std::string(DEVO_SOURCE_DIR) +
                                                       "/tests/data/too_crowded.experiment");
    ASSERT_TRUE(load.ok()) << devo::render(*load.diagnostics);
    std::string genome_report;
    auto prepared = devo::experiment::prepare_experiment(*load.experiment, {}, *load.diagnostics,
                                                         genome_report);
    ASSERT_TRUE(prepared) << devo::render(*load.diagnostics) << genome_report;
    std::unique_ptr<devo::sim::World> world;
    try {
        devo::experiment::run_experiment(*prepared, 1, world);
        FAIL() << "30 bodies do not fit one by one in a 2 x 2 square";
    } catch (const devo::experiment::PlacementError& error) {
        EXPECT_STREQ(error.what(), "too-crowded: seed 1: robot 13 of the free group at line 12 "
                                   "overlaps a robot already placed in each of 1000 draws; its "
                                   "region is too crowded");
    }
}

TEST(Run, PictureColoursRobotsByAState) {
    auto prepared = prepared_experiment("body_limbs.experiment");
    ASSERT_TRUE(prepared);
    prepared->experiment.steps = 1;
    std::string error;
    const int kind = devo::experiment::colour_slot(*prepared, "kind", error);
    ASSERT_GE(kind, 0) << error;
    std::unique_ptr<devo::sim::World> world;
    devo::experiment::run_experiment(*prepared, 1, world);
    std::string svg = devo::experiment::picture_svg(*prepared, *world, kind);
    for (const char* member : {"none", "north", "south", "east", "west"}) {
        EXPECT_NE(svg.find(fmt::format(">kind = {}</text>", member)), std::string::npos) << member;
    }
    EXPECT_EQ(svg.find(">body_bot</text>"), std::string::npos)
        << "the legend is of kinds, not roles";
    // Every robot is filled with its kind's colour, and its title says which.
    EXPECT_EQ(count_of(svg, ", kind = none)</title>"), static_cast<std::size_t>(world->size()))
        << "after one step no agent has differentiated";
    EXPECT_EQ(count_of(svg, "fill=\"#d62728\" fill-opacity"),
              static_cast<std::size_t>(world->size()));
    // A bool, and the refusals.
    EXPECT_GE(devo::experiment::colour_slot(*prepared, "recruited", error), 0);
    EXPECT_LT(devo::experiment::colour_slot(*prepared, "regin", error), 0);
    EXPECT_EQ(error, "--colour-by regin: genome 'body_limbs' has no state 'regin'; did you mean "
                     "'region'?");
    EXPECT_LT(devo::experiment::colour_slot(*prepared, "recruit_wait", error), 0);
    EXPECT_EQ(error,
              "--colour-by recruit_wait: 'recruit_wait' is not a state of at most 10 values; "
              "it can colour by super_type, kind, region, recruited, hook");
}

TEST(Run, BadOverridesAreErrors) {
    auto load = devo::experiment::load_experiment_file(std::string(DEVO_SOURCE_DIR) +
                                                       "/genomes/chain_9.experiment");
    ASSERT_TRUE(load.ok());
    std::string genome_report;
    auto prepared = devo::experiment::prepare_experiment(
        *load.experiment, {"x_N=500", "nope=1", "x_N"}, *load.diagnostics, genome_report);
    EXPECT_FALSE(prepared);
    std::string text = devo::render(*load.diagnostics);
    EXPECT_NE(text.find("--set x_N=500: 500 is outside the range 1..64 of 'x_N'"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("--set nope=1: genome 'chain' has no parameter 'nope'"), std::string::npos)
        << text;
    EXPECT_EQ(load.diagnostics->error_count(), 3u) << text;
}

} // namespace
