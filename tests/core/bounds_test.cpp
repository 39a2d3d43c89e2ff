// Static bounds: computed from the image, checked against a target profile.
#include "compiler/bounds.h"
#include "harness/static_world.h"
#include "targets/psiswarm/profile.h"

#include <gtest/gtest.h>

namespace {

TEST(Bounds, PsiswarmRefusesABroadcastRecordThatDoesNotFit) {
    std::string text = "genome wide;\nclass any(n) when true { spring off; messages; }\n";
    std::string reads = "0";
    for (int i = 0; i < 30; ++i) {
        text += "broadcast state s" + std::to_string(i) + " : int in 0..1000 = 0;\n";
        reads += " + max(n : n.s" + std::to_string(i) + ")";
    }
    text += "broadcast state total : int in 0..100 = 0;\nrule r { total = defined_or(" + reads +
            ", 0); }\n";
    auto genome = devo::testing::compile_text("wide.genome", text);
    const devo::TargetProfile& psiswarm = devo::psiswarm::profile();
    devo::StaticBounds bounds = devo::compute_bounds(*genome.program, psiswarm);
    EXPECT_EQ(bounds.broadcast_bytes, (30 * 10 + 7 + 7) / 8); // 30 x 10 bits, 7 for total
    std::vector<std::string> over = devo::over_limits(bounds, psiswarm);
    ASSERT_EQ(over.size(), 1u);
    EXPECT_EQ(over[0], "broadcast bytes 39 exceed the psiswarm limit 24 by 15");
    EXPECT_TRUE(devo::over_limits(bounds, devo::host_profile()).empty())
        << devo::describe_bounds(bounds, devo::host_profile());
}

TEST(Bounds, NestedQueriesMultiplyByTheNeighbourCapacity) {
    auto genome = devo::testing::compile_text("nest.genome", R"(genome nest;
broadcast state v : int in 0..9 = 0;
class any(n) when true { spring off; messages; }
rule r {
    v = count(a where count(b where b.v > a.v) > count(c where c.v < a.v));
}
)");
    const devo::TargetProfile& psiswarm = devo::psiswarm::profile();
    devo::StaticBounds bounds = devo::compute_bounds(*genome.program, psiswarm);
    EXPECT_EQ(bounds.query_nesting, 2);
    // rule: QUERY STORE RETURN; outer filter: QUERY QUERY GT RETURN_VALUE; inner filters:
    // CURRENT 1 NFIELD NFIELD_CURRENT GT/LT RETURN_VALUE (a is the query at depth 0); the
    // class: PUSH_SMALL RETURN_VALUE.
    EXPECT_EQ(bounds.instructions_per_step, 3u + 12u * (4u + 12u * 5u + 12u * 5u) + 12u * 2u);
}

TEST(Bounds, ShippedGenomesFitThePsiswarm) {
    for (const char* name : {"chain", "branched", "t_shape", "body_limbs"}) {
        auto genome = devo::testing::compile_file(std::string(DEVO_SOURCE_DIR) + "/genomes/" +
                                                  name + ".genome");
        const devo::TargetProfile& psiswarm = devo::psiswarm::profile();
        auto bounds = devo::compute_bounds(*genome.program, psiswarm);
        EXPECT_TRUE(devo::over_limits(bounds, psiswarm).empty())
            << name << "\n"
            << devo::describe_bounds(bounds, psiswarm);
    }
}

} // namespace
