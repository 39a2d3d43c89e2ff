// Golden tests: each broken genome in tests/golden/check with the exact diagnostics expected.
// Set DEVO_UPDATE_GOLDEN=1 to rewrite the .expected files, then read the diff.
#include "compiler/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

const fs::path golden_dir = fs::path(DEVO_SOURCE_DIR) / "tests" / "golden" / "check";

std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

std::vector<std::string> golden_cases() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(golden_dir)) {
        if (entry.path().extension() == ".genome") {
            names.push_back(entry.path().stem().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

class GoldenCheck : public testing::TestWithParam<std::string> {};

TEST_P(GoldenCheck, DiagnosticsMatch) {
    const std::string name = GetParam();
    fs::path genome = golden_dir / (name + ".genome");
    fs::path expected_path = golden_dir / (name + ".expected");
    devo::CompiledGenome result = devo::check_text(name + ".genome", read_all(genome));
    std::string actual = devo::render(*result.diagnostics);
    if (std::getenv("DEVO_UPDATE_GOLDEN")) {
        std::ofstream(expected_path, std::ios::binary) << actual;
        GTEST_SKIP() << "rewrote " << expected_path;
    }
    ASSERT_TRUE(fs::exists(expected_path)) << "missing " << expected_path;
    EXPECT_EQ(read_all(expected_path), actual);
    EXPECT_TRUE(result.diagnostics->error_count() + result.diagnostics->warning_count() > 0)
        << name << " is a broken genome but gave no diagnostic";
}

INSTANTIATE_TEST_SUITE_P(Front, GoldenCheck, testing::ValuesIn(golden_cases()),
                         [](const testing::TestParamInfo<std::string>& param) {
                             return param.param;
                         });

TEST(Golden, HasEnoughCases) {
    EXPECT_GE(golden_cases().size(), 30u);
}

} // namespace
