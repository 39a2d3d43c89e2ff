// Golden disassembly of every shipped genome: the listing maps each instruction to its line.
// Set DEVO_UPDATE_GOLDEN=1 to rewrite tests/golden/disasm/*.asm, then read the diff.
#include "tests/core/static_world.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> shipped_genomes() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(fs::path(DEVO_SOURCE_DIR) / "genomes")) {
        if (entry.path().extension() == ".genome") {
            names.push_back(entry.path().stem().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

class GoldenDisassembly : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenDisassembly, ListingMatches) {
    fs::path root(DEVO_SOURCE_DIR);
    auto genome =
        devo::testing::compile_file((root / "genomes" / (GetParam() + ".genome")).string());
    std::string actual = devo::disassemble(*genome.program);
    fs::path expected_path = root / "tests" / "golden" / "disasm" / (GetParam() + ".asm");
    if (std::getenv("DEVO_UPDATE_GOLDEN")) {
        std::ofstream(expected_path, std::ios::binary) << actual;
        GTEST_SKIP() << "rewrote " << expected_path;
    }
    std::ifstream in(expected_path, std::ios::binary);
    ASSERT_TRUE(in) << "missing " << expected_path;
    std::ostringstream expected;
    expected << in.rdbuf();
    EXPECT_EQ(expected.str(), actual);
}

INSTANTIATE_TEST_SUITE_P(Shipped, GoldenDisassembly, ::testing::ValuesIn(shipped_genomes()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             return param.param;
                         });

} // namespace
