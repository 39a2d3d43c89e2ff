// Static-agent phenotypes (thesis figures 5.1 and 5.2): the shipped genomes grow the right
// link graph when run by the agent core alone on a fixed neighbour graph.
#include "harness/static_world.h"

#include <gtest/gtest.h>

namespace {

using devo::testing::CompiledGenome;
using devo::testing::StaticWorld;

std::string genome_path(const std::string& name) {
    return std::string(DEVO_SOURCE_DIR) + "/genomes/" + name;
}

// Agents on a ring of radius 1.2 with every pair within 2.5 of each other as neighbours.
StaticWorld ring_world(const CompiledGenome& g, int agents, std::vector<std::int32_t> params) {
    std::vector<StaticWorld::Position> positions;
    for (int i = 0; i < agents; ++i) {
        double angle = 2 * M_PI * i / agents;
        positions.push_back({1.2 * std::cos(angle), 1.2 * std::sin(angle)});
    }
    std::vector<std::pair<int, int>> edges;
    for (int a = 0; a < agents; ++a) {
        for (int b = a + 1; b < agents; ++b) {
            edges.emplace_back(a, b);
        }
    }
    std::vector<int> roles(agents, g.role("free"));
    roles[0] = g.role("seed");
    return StaticWorld(g, positions, edges, roles, params);
}

// Follows X.out links from the seed: the chain, in order.
std::vector<int> chain_from(StaticWorld& world, int seed, int port) {
    std::vector<int> chain{seed};
    for (;;) {
        auto next = world.linked(chain.back(), port, 1);
        if (next.empty()) {
            return chain;
        }
        EXPECT_EQ(next.size(), 1u);
        chain.push_back(next[0]);
    }
}

TEST(StaticPhenotype, ChainOfFour) {
    CompiledGenome g = devo::testing::compile_file(genome_path("chain.genome"));
    std::vector<std::int32_t> params = g.params({{"x_N", 4}});
    StaticWorld world = ring_world(g, 6, params);
    world.run(60);
    std::vector<int> chain = chain_from(world, 0, 0);
    ASSERT_EQ(chain.size(), 4u);
    for (std::size_t i = 0; i < chain.size(); ++i) {
        EXPECT_EQ(world.value(chain[i], "x_g"), static_cast<int>(i));
    }
    int free_agents = 0;
    for (int a = 0; a < world.size(); ++a) {
        free_agents += world.agent(a).link_count() == 0 ? 1 : 0;
    }
    EXPECT_EQ(free_agents, 2);
}

TEST(StaticPhenotype, BranchedNineAgentCreature) {
    CompiledGenome g = devo::testing::compile_file(genome_path("branched.genome"));
    std::vector<std::int32_t> params = g.params({{"x_N", 5}, {"y_N", 3}});
    StaticWorld world = ring_world(g, 11, params);
    world.run(120);
    std::vector<int> body = chain_from(world, 0, 0);
    ASSERT_EQ(body.size(), 5u);
    int in_structure = 0;
    for (std::size_t position = 0; position < body.size(); ++position) {
        std::vector<int> leg = chain_from(world, body[position], 1);
        std::size_t expected = position % 2 == 1 ? 3u : 1u; // the body agent and 2 leg agents
        EXPECT_EQ(leg.size(), expected) << "leg at position " << position;
        in_structure += static_cast<int>(leg.size());
    }
    EXPECT_EQ(in_structure, 9);
    int free_agents = 0;
    for (int a = 0; a < world.size(); ++a) {
        free_agents += world.agent(a).link_count() == 0 ? 1 : 0;
    }
    EXPECT_EQ(free_agents, 2);
}

} // namespace
