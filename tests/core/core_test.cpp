// Unit tests of the agent core on small hand-built neighbour graphs: gradients, the link
// handshake, links across contact loss, source hand-over, messages, springs.
#include "harness/static_world.h"
#include "runtime/core/spring_lanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <unistd.h>

namespace {

using devo::testing::CompiledGenome;
using devo::testing::StaticWorld;
constexpr std::int32_t undefined = devo::isa::undefined_value;

std::vector<StaticWorld::Position> on_a_line(int agents) {
    std::vector<StaticWorld::Position> out;
    for (int i = 0; i < agents; ++i) {
        out.push_back({1.0 * i, 0.0});
    }
    return out;
}

std::vector<std::pair<int, int>> path_edges(int agents) {
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i + 1 < agents; ++i) {
        out.emplace_back(i, i + 1);
    }
    return out;
}

const char* hop_genome = R"(genome hops;
role origin, plain;
class any(n) when true { spring off; messages; }
gradient g over any max 8;
init origin { become source g; }
rule stop_when_asked { if false { stop source g; } }
)";

std::vector<std::int32_t> values(StaticWorld& world, const std::string& slot) {
    std::vector<std::int32_t> out;
    for (int a = 0; a < world.size(); ++a) {
        out.push_back(world.value(a, slot));
    }
    return out;
}

TEST(Gradient, HopCountAlongAChain) {
    CompiledGenome g = devo::testing::compile_text("hops.genome", hop_genome);
    std::vector<int> roles(5, g.role("plain"));
    roles[0] = g.role("origin");
    StaticWorld world(g, on_a_line(5), path_edges(5), roles);
    world.run(10);
    EXPECT_EQ(values(world, "g"), (std::vector<std::int32_t>{0, 1, 2, 3, 4}));
}

TEST(Gradient, RingTakesTheShorterWay) {
    CompiledGenome g = devo::testing::compile_text("hops.genome", hop_genome);
    std::vector<int> roles(6, g.role("plain"));
    roles[0] = g.role("origin");
    auto edges = path_edges(6);
    edges.emplace_back(5, 0);
    StaticWorld world(g, on_a_line(6), edges, roles);
    world.run(10);
    EXPECT_EQ(values(world, "g"), (std::vector<std::int32_t>{0, 1, 2, 3, 2, 1}));
}

TEST(Gradient, ResetsWhenSupportIsLostAndRecovers) {
    CompiledGenome g = devo::testing::compile_text("hops.genome", hop_genome);
    std::vector<int> roles(4, g.role("plain"));
    roles[0] = g.role("origin");
    StaticWorld world(g, on_a_line(4), path_edges(4), roles);
    world.run(8);
    ASSERT_EQ(values(world, "g"), (std::vector<std::int32_t>{0, 1, 2, 3}));
    // Agents 1..3 lose the source. With the thesis's rule the stale values count up (each
    // agent is briefly supported by a neighbour that still holds the old field) until they
    // pass the gradient's max, and then the field is gone: max bounds the recovery time.
    world.cut(0, 1);
    world.run(12);
    EXPECT_EQ(values(world, "g"), (std::vector<std::int32_t>{0, undefined, undefined, undefined}));
    world.join(0, 1);
    world.run(8);
    EXPECT_EQ(values(world, "g"), (std::vector<std::int32_t>{0, 1, 2, 3}));
}

const char* link_genome = R"(genome links;
role parent, child;
port P capacity 1;
gradient depth over link P;
class any(n) when true { spring off; messages; }
init parent { open P.out; become source depth; }
init child { open P.in; }
)";

TEST(Handshake, TwoRequestersForOnePortGetOneLink) {
    CompiledGenome g = devo::testing::compile_text("links.genome", link_genome);
    // Agents 0 and 2 both ask agent 1 for its only P.in.
    std::vector<int> roles{g.role("parent"), g.role("child"), g.role("parent")};
    StaticWorld world(g, on_a_line(3), {{0, 1}, {1, 2}}, roles);
    world.run(12);
    ASSERT_EQ(world.linked(1, 0, 0).size(), 1u);
    int parent = world.linked(1, 0, 0)[0];
    EXPECT_EQ(parent, 0) << "the lower id wins a simultaneous request";
    EXPECT_EQ(world.linked(0, 0, 1), std::vector<int>{1});
    EXPECT_TRUE(world.linked(2, 0, 1).empty());
    EXPECT_EQ(world.value(1, "P.in"), 2);  // busy
    EXPECT_EQ(world.value(0, "P.out"), 2); // busy
    EXPECT_EQ(world.value(2, "P.out"), 1); // still open, still asking
    EXPECT_EQ(world.value(1, "depth"), 1);
}

TEST(Handshake, LinkPersistsAcrossContactLoss) {
    CompiledGenome g = devo::testing::compile_text("links.genome", link_genome);
    std::vector<int> roles{g.role("parent"), g.role("child")};
    StaticWorld world(g, on_a_line(2), {{0, 1}}, roles);
    world.run(6);
    ASSERT_EQ(world.linked(1, 0, 0), std::vector<int>{0});
    world.cut(0, 1);
    world.run(20);
    EXPECT_EQ(world.linked(1, 0, 0), std::vector<int>{0}) << "links are structural";
    EXPECT_EQ(world.value(1, "depth"), 1) << "the link keeps carrying the last value";
    world.join(0, 1);
    world.run(3);
    EXPECT_EQ(world.linked(0, 0, 1), std::vector<int>{1});
}

TEST(Handshake, ClosingAPortBreaksItsLinkOnBothEnds) {
    CompiledGenome g = devo::testing::compile_text("cut.genome", R"(genome cut;
role parent, child;
param cut_at : int in 0..100 = 8;
port P capacity 1;
private state age : int in 0..100 = 0;
class any(n) when true { spring off; messages; }
init parent { open P.out; }
init child { open P.in; }
rule tick { age = age + 1; if age == cut_at and P.out == busy { close P.out; } }
)");
    std::vector<int> roles{g.role("parent"), g.role("child")};
    StaticWorld world(g, on_a_line(2), {{0, 1}}, roles);
    world.run(6);
    ASSERT_EQ(world.linked(1, 0, 0), std::vector<int>{0});
    world.run(6);
    EXPECT_TRUE(world.linked(0, 0, 1).empty());
    EXPECT_TRUE(world.linked(1, 0, 0).empty());
    EXPECT_EQ(world.value(1, "P.in"), 1) << "the child's input is open again";
}

TEST(Handover, SourceMovesToTheChosenNeighbour) {
    CompiledGenome g = devo::testing::compile_text("hop.genome", R"(genome hop;
role start, plain;
broadcast state rank : int in 0..9 = 0;
class any(n) when true { spring off; messages; }
gradient g over any;
init start { become source g; }
init { rank = 0; }
init plain { rank = 5; }
rule climb {
    if is_source(g) {
        let better = argmax(m where m.rank > rank : m.rank);
        if better != nobody { handover g to better; }
    }
}
)");
    std::vector<int> roles{g.role("start"), g.role("plain"), g.role("plain")};
    StaticWorld world(g, on_a_line(3), {{0, 1}, {1, 2}}, roles);
    world.run(2);
    EXPECT_EQ(world.value(0, "source g"), 0);
    EXPECT_EQ(world.value(1, "source g"), 1);
    world.run(6);
    EXPECT_EQ(values(world, "g"), (std::vector<std::int32_t>{1, 0, 1}));
}

// A source handed over to a neighbour that is out of contact by the time the request arrives
// still reaches it (the world relays it, as it does link answers): the gradient keeps a source.
TEST(Handover, ReachesANeighbourThatLostContact) {
    CompiledGenome g = devo::testing::compile_text("hop.genome", R"(genome hop;
role start, plain;
class any(n) when true { spring off; messages; }
gradient g over any max 8;
init start { become source g; }
rule pass { if is_source(g) { handover g to argmin(m : 1); } }
)");
    StaticWorld world(g, on_a_line(2), {{0, 1}}, {g.role("start"), g.role("plain")});
    world.run(1); // agent 0 hands g over to agent 1
    ASSERT_EQ(world.value(0, "source g"), 0);
    world.cut(0, 1);
    world.run(1); // the request arrives: agent 1 has no neighbour to hand it on to
    EXPECT_EQ(world.value(1, "source g"), 1);
    world.run(20);
    EXPECT_EQ(values(world, "g"), (std::vector<std::int32_t>{undefined, 0}));
}

const char* message_genome(const char* messages) {
    static std::string text;
    text = std::string(R"(genome msg;
role caller, callee;
param big : int in 0..200 = 120;
message hello(amount: int in 0..100, flag: bool);
broadcast state got : int in 0..100 = 0;
broadcast state from_caller : bool = false;
private state calls : bool = false;
class talk(n) when true { spring off; )") +
           messages + R"( }
init caller { calls = true; }
rule greet {
    if calls {
        let target = argmin(n : 0);
        if target != nobody { send hello(big, true) to target; }
    }
}
on hello(amount, flag) from who {
    got = amount;
    from_caller = flag and who != nobody;
}
)";
    return text.c_str();
}

TEST(Messages, DirectedMessageReachesItsHandlerWithFieldsAndSender) {
    CompiledGenome g = devo::testing::compile_text("msg.genome", message_genome("messages;"));
    std::vector<int> roles{g.role("caller"), g.role("callee")};
    StaticWorld world(g, on_a_line(2), {{0, 1}}, roles);
    world.run(3);
    EXPECT_EQ(world.value(1, "got"), 100) << "120 is clamped to the field's range 0..100";
    EXPECT_EQ(world.value(1, "from_caller"), 1);
    EXPECT_EQ(world.value(0, "got"), 0);
}

TEST(Messages, DoNotFlowOverASilentClass) {
    CompiledGenome g = devo::testing::compile_text("msg.genome", message_genome(""));
    std::vector<int> roles{g.role("caller"), g.role("callee")};
    StaticWorld world(g, on_a_line(2), {{0, 1}}, roles);
    world.run(3);
    EXPECT_EQ(world.value(1, "got"), 0);
}

const char* spring_genome = R"(genome springs;
role one;
param k : real in 0.0..10.0 = 1.0;
param L : real in 0.0..10.0 = 2.0;
class pair(n) when true { spring k, L; }
)";

std::vector<std::int32_t> spring_params(const CompiledGenome& g, std::int32_t k,
                                        std::int32_t length) {
    std::vector<std::int32_t> params(g.module.params.size());
    params[g.param("k")] = k;
    params[g.param("L")] = length;
    return params;
}

TEST(Springs, ForcesCancelAtTheFreeLength) {
    CompiledGenome g = devo::testing::compile_text("springs.genome", spring_genome);
    StaticWorld world(g, {{0, 0}, {2, 0}}, {{0, 1}}, {0, 0}, spring_params(g, 1000, 2000));
    world.run(2);
    EXPECT_EQ(world.agent(0).motion().distance, 0);
    // Three neighbours at the free length around the agent: still no motion.
    StaticWorld star(g, {{0, 0}, {2, 0}, {-1, 1.7320508}, {-1, -1.7320508}},
                     {{0, 1}, {0, 2}, {0, 3}}, {0, 0, 0, 0}, spring_params(g, 1000, 2000));
    star.run(2);
    EXPECT_LE(std::abs(star.agent(0).motion().distance), 2);
}

TEST(Springs, StretchedSpringPullsTowardTheNeighbour) {
    CompiledGenome g = devo::testing::compile_text("springs.genome", spring_genome);
    StaticWorld world(g, {{0, 0}, {0, 2}}, {{0, 1}}, {0, 0}, spring_params(g, 500, 1000));
    world.run(2);
    const auto& motion = world.agent(0).motion();
    EXPECT_NEAR(motion.turn, 16384, 4) << "a quarter turn: the neighbour is at +90 degrees";
    EXPECT_NEAR(motion.distance, 500, 2) << "k * (d - L) = 0.5 * (2 - 1)";
    EXPECT_NEAR(world.agent(1).motion().turn, -16384, 4);
}

TEST(Springs, CompressedSpringPushesAway) {
    CompiledGenome g = devo::testing::compile_text("springs.genome", spring_genome);
    StaticWorld world(g, {{0, 0}, {1, 0}}, {{0, 1}}, {0, 0}, spring_params(g, 1000, 3000));
    world.run(2);
    const auto& motion = world.agent(0).motion();
    EXPECT_NEAR(std::abs(motion.turn), 32768, 4) << "away from a neighbour straight ahead";
    EXPECT_NEAR(motion.distance, 2000, 2);
}

TEST(Springs, AllAtOnceGiveTheSameSums) {
#if !DEVO_SPRING_LANES
    GTEST_SKIP() << "no AVX-512 in this build: the springs are summed one by one";
#else
    // Random tables of every size, with classes without a spring and no class at all, stretches
    // at and beyond the clamp both ways, any free length and stiffness, and any bearing.
    std::mt19937 random(17);
    auto any = [&](std::int64_t low, std::int64_t high) {
        return static_cast<std::int32_t>(
            std::uniform_int_distribution<std::int64_t>(low, high)(random));
    };
    namespace core = devo::core;
    constexpr int classes = core::ProgramLimits::classes;
    for (int round = 0; round < 20000; ++round) {
        core::SpringConstants springs[classes];
        for (auto& spring : springs) {
            const int stiffness = any(0, 3);
            spring.stiffness = stiffness == 0   ? any(0, 100000)
                               : stiffness == 1 ? 100000
                               : stiffness == 2 ? any(0, 999)
                                                : any(0, 2000);
            const int length = any(0, 2);
            spring.length = length == 0   ? any(INT32_MIN, INT32_MAX)
                            : length == 1 ? any(1 << 23, INT32_MAX)
                                          : any(0, 4000);
        }
        const auto with_spring = static_cast<std::uint32_t>(any(0, INT32_MAX)) |
                                 static_cast<std::uint32_t>(any(0, 1)) << 31;
        const int count = any(0, core::CoreLimits::neighbours);
        core::NeighbourEntry table[core::CoreLimits::neighbours];
        for (int n = 0; n < count; ++n) {
            const int kind = any(0, 9);
            table[n].id = static_cast<core::AgentId>(any(0, 65534));
            table[n].neighbour_class =
                kind == 0 ? 0xFF : static_cast<std::uint8_t>(any(0, classes - 1));
            table[n].angle = kind == 1 ? any(INT32_MIN, INT32_MAX) : any(-32768, 32767);
            // Near the stretch's clamp (2^23 either side of the free length) and beyond it.
            const std::int64_t length = springs[table[n].neighbour_class % classes].length;
            const std::int64_t side = any(0, 1) == 0 ? 1 : -1;
            const std::int64_t distance = kind == 2   ? any(0, INT32_MAX)
                                          : kind == 3 ? length + side * ((1 << 23) + any(-2, 2))
                                          : kind == 4 ? length + side * any(1 << 23, 1 << 25)
                                                      : any(0, 5000);
            table[n].distance =
                static_cast<std::int32_t>(std::clamp<std::int64_t>(distance, 0, INT32_MAX));
        }
        const core::SpringSum one = core::spring_sum(table, count, springs, with_spring);
        const core::SpringSum all = core::spring_sum_lanes(table, count, springs, with_spring);
        ASSERT_EQ(one.count, all.count) << "round " << round;
        ASSERT_EQ(one.x, all.x) << "round " << round;
        ASSERT_EQ(one.y, all.y) << "round " << round;
    }
    // Every bearing of the turn, one neighbour with a spring.
    core::SpringConstants springs[classes] = {};
    springs[3] = {1000, 0};
    for (std::int32_t a = -32768; a < 32768; ++a) {
        core::NeighbourEntry entry{1, 3, a, 5000};
        const core::SpringSum one = core::spring_sum(&entry, 1, springs, 1u << 3);
        const core::SpringSum all = core::spring_sum_lanes(&entry, 1, springs, 1u << 3);
        ASSERT_EQ(one.x, all.x) << "bearing " << a;
        ASSERT_EQ(one.y, all.y) << "bearing " << a;
    }
#endif
}

TEST(Determinism, SameSeedSameRandomDraws) {
    const char* text = R"(genome dice;
role one;
broadcast state roll : int in 0..1000 = 0;
rule throw { roll = random(0, 1000); }
)";
    CompiledGenome g = devo::testing::compile_text("dice.genome", text);
    auto draws = [&](std::uint32_t seed) {
        StaticWorld world(g, on_a_line(3), path_edges(3), {0, 0, 0}, {}, seed);
        std::vector<std::int32_t> out;
        for (int i = 0; i < 20; ++i) {
            world.step();
            for (int a = 0; a < 3; ++a) {
                out.push_back(world.value(a, "roll"));
            }
        }
        return out;
    };
    EXPECT_EQ(draws(7), draws(7));
    EXPECT_NE(draws(7), draws(8));
    auto d = draws(7);
    EXPECT_NE(d[0], d[1]) << "agents draw from their own generators";
}

// The host's class memo compares only what the class conditions read (some slots of this
// agent, some fields of the neighbour's record); every shipped genome must run as without it,
// as the robot runs them: the same slots and the same classes at every step, while a
// structure grows on a clique of 13 agents (every neighbour seen by every agent).
// Runs three shipped genomes on a 13-agent clique for 200 steps, with the memos `off` and
// with them on, and checks that they agree slot for slot and class for class; body_limbs
// changes phase at step 100. Returns the steps the memoised run replayed at rest.
std::uint64_t run_with_and_without(devo::testing::WithoutMemo::Off off) {
    struct Case {
        const char* file;
        std::vector<std::string> roles;
        int phase_at; // the step at which phase 1 begins; -1 none
    };
    const std::vector<Case> cases = {
        {"branched.genome", {"seed", "free"}, -1},
        {"chain.genome", {"seed", "free"}, -1},
        {"body_limbs.genome",
         {"north_source", "south_source", "east_source", "west_source", "body_bot", "limb_bot"},
         100},
    };
    std::uint64_t replayed = 0;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        std::string path = std::string(DEVO_SOURCE_DIR) + "/genomes/" + c.file;
        CompiledGenome remembering = devo::testing::compile_file(path);
        CompiledGenome plain = devo::testing::compile_file(path);
        devo::testing::WithoutMemo without(*plain.code, off);
        plain.code = &without;
        const int agents = 13;
        std::vector<StaticWorld::Position> positions;
        std::vector<std::pair<int, int>> edges;
        std::vector<int> roles;
        for (int i = 0; i < agents; ++i) {
            double angle = 2 * M_PI * i / agents;
            positions.push_back({1.5 * std::cos(angle), 1.5 * std::sin(angle)});
            std::size_t r = static_cast<std::size_t>(i) < c.roles.size()
                                ? static_cast<std::size_t>(i)
                                : c.roles.size() - 1;
            roles.push_back(remembering.role(c.roles[r]));
            for (int j = i + 1; j < agents; ++j) {
                edges.emplace_back(i, j);
            }
        }
        StaticWorld a(remembering, positions, edges, roles);
        StaticWorld b(plain, positions, edges, roles);
        for (int step = 0; step < 200; ++step) {
            if (step == c.phase_at) {
                a.set_phase(1);
                b.set_phase(1);
            }
            a.run(1);
            b.run(1);
            for (int i = 0; i < agents; ++i) {
                const devo::core::Agent& x = a.agent(i);
                const devo::core::Agent& y = b.agent(i);
                EXPECT_EQ(x.neighbour_count(), y.neighbour_count());
                for (int n = 0; n < std::min(x.neighbour_count(), y.neighbour_count()); ++n) {
                    EXPECT_EQ(x.neighbour(n).neighbour_class, y.neighbour(n).neighbour_class)
                        << "step " << step << ", agent " << i << ", neighbour " << n;
                }
                for (int s = 0; s < remembering.program->slot_count; ++s) {
                    EXPECT_EQ(x.slot(s), y.slot(s)) << "step " << step << ", agent " << i;
                }
                EXPECT_EQ(x.motion().motion, y.motion().motion) << "step " << step;
                EXPECT_EQ(x.motion().turn, y.motion().turn) << "step " << step;
                EXPECT_EQ(x.motion().distance, y.motion().distance) << "step " << step;
                if (testing::Test::HasFailure()) {
                    return replayed;
                }
            }
        }
        for (int i = 0; i < agents; ++i) {
#if DEVO_CLASS_MEMO
            EXPECT_TRUE(a.agent(i).memoises_classes());
            EXPECT_EQ(b.agent(i).memoises_classes(),
                      (off & devo::testing::WithoutMemo::Classes) == 0);
#endif
#if DEVO_STEP_MEMO
            EXPECT_TRUE(a.agent(i).memoises_steps());
            EXPECT_EQ(b.agent(i).memoises_steps(), (off & devo::testing::WithoutMemo::Steps) == 0);
            replayed += a.agent(i).replayed_steps();
#endif
        }
    }
    return replayed;
}

TEST(ClassMemo, ShippedGenomesRunAsWithoutIt) {
    run_with_and_without(devo::testing::WithoutMemo::Classes);
}

// A step at rest is replayed: the same classes, slots and motion as running it, through a
// phase change (which wakes every agent: its `on enter` has not run).
TEST(StepMemo, ShippedGenomesRunAsWithoutIt) {
    std::uint64_t replayed = run_with_and_without(devo::testing::WithoutMemo::Steps);
#if DEVO_STEP_MEMO
    // On a static clique most agents settle within a few dozen of the 3 x 13 x 200 steps.
    EXPECT_GT(replayed, 3u * 13u * 100u) << "steps at rest are replayed";
#else
    EXPECT_EQ(replayed, 0u);
#endif
}

// A step that changes a slot is not at rest, even with the same inputs: a counter counts
// every step until it saturates, and only then do the steps replay.
TEST(StepMemo, AStepThatChangesAnythingRuns) {
    CompiledGenome g = devo::testing::compile_text("counter.genome", R"(genome counter;
role a;
state ticks : int in 0..100 = 0;
state flips : bool = false;
rule tick {
    if ticks < 10 { ticks = ticks + 1; flips = not flips; }
}
)");
    StaticWorld world(g, {{0, 0}, {0.5, 0}}, {{0, 1}}, {0, 0});
    for (int step = 1; step <= 30; ++step) {
        world.run(1);
        ASSERT_EQ(world.value(0, "ticks"), std::min(step, 10)) << "step " << step;
        ASSERT_EQ(world.value(0, "flips"), std::min(step, 10) % 2) << "step " << step;
    }
#if DEVO_STEP_MEMO
    // Steps 11 (the first with nothing to change) and after are at rest: 12..30 replay.
    EXPECT_EQ(world.agent(0).replayed_steps(), 19u);
#endif
}

// Where the genome reads distances, they are inputs of a step at rest: a neighbour that moves
// out of the class's reach is reclassified at once, as when every step runs.
TEST(StepMemo, GeometryIsAnInputWhereTheGenomeReadsIt) {
    CompiledGenome g = devo::testing::compile_text("near.genome", R"(genome near;
role a;
state near : bool = false;
class within(n) when n.dist < 1.0 { spring off; messages; }
rule look {
    if count(n in within) > 0 { near = true; } else { near = false; }
}
)");
    devo::testing::WithoutMemo without(*g.code);
    auto memoised = std::make_unique<devo::core::Agent>();
    auto plain = std::make_unique<devo::core::Agent>();
    memoised->start(*g.program, *g.code, 0, 0, 1, nullptr);
    plain->start(*g.program, without, 0, 0, 1, nullptr);
    devo::core::Neighbour other{};
    other.id = 1;
    other.distance = 500;
    const int near = g.slot("near");
    for (int step = 0; step < 40; ++step) {
        if (step == 20) {
            other.distance = 1500; // the neighbour moves away; its record is the same
        }
        for (auto* agent : {memoised.get(), plain.get()}) {
            agent->set_neighbours(&other, 1);
            agent->step();
        }
        ASSERT_EQ(memoised->slot(near), plain->slot(near)) << "step " << step;
        ASSERT_EQ(memoised->neighbour(0).neighbour_class, plain->neighbour(0).neighbour_class)
            << "step " << step;
        ASSERT_EQ(memoised->slot(near), step < 20 ? 1 : 0) << "step " << step;
    }
#if DEVO_STEP_MEMO
    EXPECT_GT(memoised->replayed_steps(), 30u);
    EXPECT_EQ(plain->replayed_steps(), 0u);
#endif
}

// Two neighbours whose `hops` values (and the second's id) follow a script, ten steps each: the
// agent with the memo and one without see the same, and must hold the same slots and broadcast
// the same record every step. Returns the steps replayed with the memo.
// The genome: one gradient `hops` over every neighbour, the state `state` and the rule `rule`.
std::uint64_t run_hops_script(const std::string& state, const std::string& rule) {
    const std::string text = "genome hops;\n"
                             "role a;\n" +
                             state +
                             "\n"
                             "class anyone(n) when true { spring off; messages; }\n"
                             "gradient hops over anyone;\n"
                             "rule look {\n" +
                             rule + "\n}\n";
    CompiledGenome g = devo::testing::compile_text("hops.genome", text);
    devo::testing::WithoutMemo without(*g.code);
    auto memoised = std::make_unique<devo::core::Agent>();
    auto plain = std::make_unique<devo::core::Agent>();
    memoised->start(*g.program, *g.code, 0, 0, 1, nullptr);
    plain->start(*g.program, without, 0, 0, 1, nullptr);
    // (neighbour 1's hops, the second neighbour's id and hops) and the agent's value that
    // follows. At step 50 the second neighbour is another robot, with a shorter way, while the
    // first keeps supporting the value.
    const struct {
        int first, second_id, second, expected;
    } script[] = {{2, 2, 3, 3}, {2, 2, 5, 3}, {2, 2, 1, 2}, {undefined, 2, undefined, undefined},
                  {2, 2, 1, 2}, {1, 3, 0, 1}};
    constexpr int steps = 10 * static_cast<int>(std::size(script));
    const int hops = g.slot("hops");
    devo::core::Neighbour others[2]{};
    for (int n = 0; n < 2; ++n) {
        others[n].distance = 500;
    }
    for (int step = 0; step < steps; ++step) {
        const auto& phase = script[step / 10];
        others[0].id = 1;
        others[1].id = phase.second_id;
        devo::core::write_record(*g.program, others[0].record, static_cast<std::uint16_t>(hops),
                                 phase.first);
        devo::core::write_record(*g.program, others[1].record, static_cast<std::uint16_t>(hops),
                                 phase.second);
        for (auto* agent : {memoised.get(), plain.get()}) {
            agent->set_neighbours(others, 2);
            agent->step();
        }
        EXPECT_EQ(memoised->slot(hops), phase.expected) << "step " << step;
        for (int s = 0; s < g.program->slot_count; ++s) {
            EXPECT_EQ(memoised->slot(s), plain->slot(s)) << "slot " << s << ", step " << step;
        }
        EXPECT_TRUE(std::equal(memoised->record(),
                               memoised->record() + g.program->broadcast_bytes(), plain->record()))
            << "step " << step;
        if (testing::Test::HasFailure()) {
            break;
        }
    }
    EXPECT_EQ(plain->replayed_steps(), 0u);
    return memoised->replayed_steps();
}

// A gradient whose neighbours' values nothing but its own update reads: a change of them alone
// replays the step when the agent's value stays (step 10), or, when the genome reads only
// whether the value is defined, when it stays defined (step 20: a shorter way while the support
// stays, 3 to 2, broadcast as 2). A change to or from undefined (steps 30, 40) runs the step,
// and so does the step after it. A new neighbour (step 50) runs the step; the value it takes
// (2 to 1) is the update's fixed point, so the next step is at rest.
TEST(StepMemo, AGradientThatOnlyItsUpdateReadsReplaysWhileItStaysDefined) {
    std::uint64_t replayed = run_hops_script(
        "state lost : bool = false;", "if defined(hops) { lost = false; } else { lost = true; }");
#if DEVO_STEP_MEMO
    // Steps 0 and 1 run (the value is taken, then seen to rest), 2..29 replay; 30, 31, 40, 41
    // run; 32..39 and 42..49 replay; 50 runs, 51..59 replay.
    EXPECT_EQ(replayed, 28u + 8u + 8u + 9u);
#else
    EXPECT_EQ(replayed, 0u);
#endif
}

// Where the genome reads the value itself, a new value runs the step (step 20: `far` turns
// false), and the step after it (51 too); where it reads the neighbours' values, every change
// of them runs it (step 10).
TEST(StepMemo, AGradientWhoseValueIsReadRunsTheStepWhenItChanges) {
    std::uint64_t value_read = run_hops_script("state far : bool = false;",
                                               "if hops > 2 { far = true; } else { far = false; }");
    std::uint64_t neighbours_read = run_hops_script("state higher : int in 0..16 = 0;",
                                                    "higher = count(m where m.hops > hops);");
#if DEVO_STEP_MEMO
    // 2..9 and 10..19 replay, 20 and 21 run, then as above but 50 and 51 run.
    EXPECT_EQ(value_read, 8u + 10u + 8u + 8u + 8u + 8u);
    // 10 and 11 run too (and so 12..19 replay).
    EXPECT_EQ(neighbours_read, 8u + 8u + 8u + 8u + 8u + 8u);
#else
    EXPECT_EQ(value_read, 0u);
    EXPECT_EQ(neighbours_read, 0u);
#endif
}

} // namespace

// A query over every neighbour with no `where` (`count(n)`, `exists(n)`) is answered from the
// table's size; with a class or a `where` it looks at each neighbour. Both engines, 0 to 16
// neighbours, half of them in the class.
TEST(Queries, CountAndExistsOverEveryNeighbour) {
    CompiledGenome g = devo::testing::compile_text("counts.genome", R"(genome counts;
role a;
broadcast state odd : bool = false;
state all : int in 0..255 = 0;
state any : bool = false;
state odd_ones : int in 0..255 = 0;
state any_odd : bool = false;
class odd_class(n) when n.odd { spring off; messages; }
class rest(n) when true { spring off; messages; }
rule look {
    all = count(n);
    any = exists(n);
    odd_ones = count(n in odd_class);
    any_odd = exists(m where m.odd);
}
)");
    auto agent = std::make_unique<devo::core::Agent>();
    agent->start(*g.program, *g.code, 0, 0, 1, nullptr);
    for (int count = 0; count <= devo::core::CoreLimits::neighbours; ++count) {
        std::vector<devo::core::Neighbour> table(static_cast<std::size_t>(count));
        for (int k = 0; k < count; ++k) {
            table[static_cast<std::size_t>(k)].id = static_cast<devo::core::AgentId>(k + 1);
            devo::core::write_record(*g.program, table[static_cast<std::size_t>(k)].record,
                                     static_cast<std::uint16_t>(g.slot("odd")), k % 2);
        }
        agent->set_neighbours(table.data(), count);
        agent->step();
        EXPECT_EQ(agent->slot(g.slot("all")), count);
        EXPECT_EQ(agent->slot(g.slot("any")), count > 0 ? 1 : 0);
        EXPECT_EQ(agent->slot(g.slot("odd_ones")), count / 2);
        EXPECT_EQ(agent->slot(g.slot("any_odd")), count > 1 ? 1 : 0);
    }
}

namespace {

std::string file_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The generated C++ is compiled at run time against the copy of the core headers that the build
// took as it built devo, not against the checkout, which may have been edited since: the copy is
// the source's as of this build, header for header.
TEST(CppEngine, CompilesAgainstTheHeadersDevoWasBuiltWith) {
    namespace fs = std::filesystem;
    const fs::path built = fs::path(devo::CppEngine::built_include_dir()) / "runtime" / "core";
    const fs::path source = fs::path(DEVO_SOURCE_DIR) / "runtime" / "core";
    EXPECT_NE(fs::weakly_canonical(built), fs::weakly_canonical(source));
    int headers = 0;
    for (const auto& entry : fs::directory_iterator(source)) {
        if (entry.path().extension() == ".h") {
            ++headers;
            const fs::path copy = built / entry.path().filename();
            ASSERT_TRUE(fs::exists(copy)) << copy;
            EXPECT_EQ(file_text(copy), file_text(entry.path())) << copy << " is not this build's";
        }
    }
    EXPECT_GE(headers, 5);
}

// An object compiled against headers that lay the agent out otherwise than this executable
// ($DEVO_INCLUDE_DIR naming another tree) is refused with a reason, not run on the wrong layout.
TEST(CppEngine, RefusesAnObjectCompiledAgainstAnotherAgentLayout) {
    namespace fs = std::filesystem;
    const CompiledGenome genome = devo::testing::compile_file(
        DEVO_SOURCE_DIR "/genomes/chain.genome", devo::testing::Engine::Vm);
    const fs::path root =
        fs::temp_directory_path() / ("devo-layout-test-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "runtime" / "core");
    for (const auto& entry :
         fs::directory_iterator(fs::path(DEVO_SOURCE_DIR) / "runtime" / "core")) {
        if (entry.path().extension() == ".h") {
            fs::copy_file(entry.path(), root / "runtime" / "core" / entry.path().filename());
        }
    }
    devo::CppEngineOptions options;
    options.include_dir = root.string();
    options.cache_dir = (root / "cache").string();
    std::string error;
    EXPECT_NE(devo::CppEngine::load(*genome.program, options, error), nullptr)
        << "the same headers load: " << error;

    // The same size, other offsets: two members swap places.
    const fs::path header = root / "runtime" / "core" / "agent.h";
    std::string text = file_text(header);
    const std::string params = "    int32_t params_[ProgramLimits::params];\n";
    const std::string slots = "    int32_t slots_[ProgramLimits::slots];\n";
    const std::size_t at = text.find(slots + params);
    ASSERT_NE(at, std::string::npos) << "agent.h declares slots_ then params_";
    text.replace(at, slots.size() + params.size(), params + slots);
    {
        std::ofstream out(header, std::ios::trunc);
        out << text;
    }
    error.clear();
    EXPECT_EQ(devo::CppEngine::load(*genome.program, options, error), nullptr);
    EXPECT_NE(error.find("lay out the agent otherwise than this devo was built with"),
              std::string::npos)
        << error;
    fs::remove_all(root);
}

} // namespace
