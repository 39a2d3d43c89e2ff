// Rendering of diagnostics: location, source line, caret placement, limits.
#include "support/diagnostics.h"

#include <gtest/gtest.h>

namespace {

TEST(Diagnostics, RendersLocationLineAndCaret) {
    devo::SourceFile source("x.genome", "genome x;\nstate a : int in 0..3 = 9;\n");
    devo::Diagnostics diagnostics(source);
    diagnostics.error({2, 25}, "out-of-range", "value {} is outside", 9);
    EXPECT_EQ(devo::render(diagnostics), "x.genome:2:25: error: value 9 is outside [out-of-range]\n"
                                         "  state a : int in 0..3 = 9;\n"
                                         "                          ^\n");
}

TEST(Diagnostics, CaretKeepsTabsAndCountsCodePoints) {
    devo::SourceFile source("t.genome", "\t/* \xC3\xA9 */ x");
    devo::Diagnostics diagnostics(source);
    EXPECT_EQ(source.location_of(source.text().find('x')).column, 10u);
    diagnostics.warning(source.location_of(source.text().find('x')), "w", "here");
    EXPECT_EQ(devo::render(diagnostics), "t.genome:1:10: warning: here [w]\n"
                                         "  \t/* \xC3\xA9 */ x\n"
                                         "  \t        ^\n");
}

TEST(Diagnostics, FileLevelErrorHasNoLine) {
    devo::SourceFile source("gone.genome", "");
    devo::Diagnostics diagnostics(source);
    diagnostics.error({}, "unreadable-file", "no such file");
    EXPECT_EQ(devo::render(diagnostics), "gone.genome: error: no such file [unreadable-file]\n");
}

TEST(Diagnostics, ControlCharactersAreNotEchoed) {
    devo::SourceFile source("b.genome", "ab\x1b[2Jc");
    devo::Diagnostics diagnostics(source);
    diagnostics.error({1, 3}, "stray-character", "bad");
    EXPECT_EQ(devo::render(diagnostics).find('\x1b'), std::string::npos);
}

TEST(Diagnostics, StopsAfterTheErrorLimit) {
    devo::SourceFile source("many.genome", "x\n");
    devo::Diagnostics diagnostics(source);
    for (int i = 0; i < 1000; ++i) {
        diagnostics.error({1, 1}, "e", "error {}", i);
    }
    EXPECT_EQ(diagnostics.all().size(), devo::Diagnostics::error_limit + 1);
    EXPECT_EQ(diagnostics.all().back().code, "too-many-errors");
}

TEST(Diagnostics, LongLinesAreNotPrinted) {
    devo::SourceFile source("long.genome", std::string(100000, 'a'));
    devo::Diagnostics diagnostics(source);
    diagnostics.error({1, 50000}, "e", "deep");
    EXPECT_EQ(devo::render(diagnostics), "long.genome:1:50000: error: deep [e]\n");
}

} // namespace
