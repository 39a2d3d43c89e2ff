// Golden listings of every shipped genome, one per stage of the pipeline a reviewer reads: the IR
// after lowering (.lower.ir) and after the last IR pass (.ir), the disassembly of the verified
// image (.asm, each instruction with its genome line) and the generated C++ (.cpp).
// Set DEVO_UPDATE_GOLDEN=1 to rewrite tests/golden/listings/*, then read the diff.
#include "compiler/emit_cpp.h"
#include "compiler/pipeline.h"
#include "harness/files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> shipped_genomes() {
    return devo::testing::file_stems(fs::path(DEVO_SOURCE_DIR) / "genomes", ".genome");
}

// Every listing of one genome, by the golden file's extension.
std::map<std::string, std::string> listings(const std::string& genome) {
    std::map<std::string, std::string> out;
    devo::PipelineOptions options;
    options.after_pass = [&](devo::Pass pass, const devo::CompiledGenome& compiled) {
        if (pass == devo::Pass::Lower) {
            out[".lower.ir"] = devo::dump_after(pass, compiled);
        }
    };
    fs::path path = fs::path(DEVO_SOURCE_DIR) / "genomes" / (genome + ".genome");
    devo::CompiledGenome compiled = devo::compile_file(path.string(), options);
    if (!compiled.complete()) {
        ADD_FAILURE() << devo::render(*compiled.diagnostics);
        return out;
    }
    out[".ir"] = devo::dump_after(devo::Pass::FuseCompareJumps, compiled);
    out[".asm"] = devo::dump_after(devo::Pass::Verify, compiled);
    out[".cpp"] = devo::emit_cpp(*compiled.program);
    return out;
}

class GoldenListings : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenListings, EveryStageMatches) {
    fs::path golden = fs::path(DEVO_SOURCE_DIR) / "tests" / "golden" / "listings";
    std::map<std::string, std::string> actual = listings(GetParam());
    ASSERT_EQ(actual.size(), 4u);
    bool update = std::getenv("DEVO_UPDATE_GOLDEN") != nullptr;
    for (const auto& [extension, text] : actual) {
        fs::path expected_path = golden / (GetParam() + extension);
        if (update) {
            std::ofstream(expected_path, std::ios::binary) << text;
            continue;
        }
        std::ifstream in(expected_path, std::ios::binary);
        ASSERT_TRUE(in) << "missing " << expected_path;
        std::ostringstream expected;
        expected << in.rdbuf();
        EXPECT_EQ(expected.str(), text) << "differs from " << expected_path;
    }
    if (update) {
        GTEST_SKIP() << "rewrote the listings of " << GetParam() << " in " << golden;
    }
}

// The IR passes change the program: the lowered IR is not what the back ends get.
TEST(GoldenListings, IrPassesRewriteTheLoweredCode) {
    std::map<std::string, std::string> branched = listings("branched");
    EXPECT_NE(branched[".lower.ir"], branched[".ir"]);
}

INSTANTIATE_TEST_SUITE_P(Shipped, GoldenListings, ::testing::ValuesIn(shipped_genomes()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             return param.param;
                         });

} // namespace
