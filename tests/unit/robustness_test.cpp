// No input may crash or hang the front end: each hostile input gets a clear error.
#include "compiler/pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace {

std::string codes(const devo::CompiledGenome& result) {
    std::string out;
    for (const auto& d : result.diagnostics->all()) {
        out += d.code + " ";
    }
    return out;
}

bool has_code(const devo::CompiledGenome& result, const std::string& code) {
    return codes(result).find(code + " ") != std::string::npos;
}

TEST(Robustness, EmptyFile) {
    auto result = devo::check_text("empty.genome", "");
    EXPECT_FALSE(result.ok());
    EXPECT_TRUE(has_code(result, "empty-genome")) << codes(result);
}

TEST(Robustness, OnlyCommentsAndSpace) {
    auto result = devo::check_text("c.genome", "// nothing\n/* here */\n\n\t \n");
    EXPECT_TRUE(has_code(result, "empty-genome")) << codes(result);
}

TEST(Robustness, BinaryGarbage) {
    std::mt19937 random(12345);
    for (int round = 0; round < 50; ++round) {
        std::string bytes(4096, '\0');
        for (char& c : bytes) {
            c = static_cast<char>(random() & 0xFF);
        }
        auto result = devo::check_text("garbage.genome", bytes);
        EXPECT_FALSE(result.ok());
        EXPECT_FALSE(devo::render(*result.diagnostics).empty());
    }
}

TEST(Robustness, AsciiGarbageStopsAtTheErrorLimit) {
    std::mt19937 random(7);
    std::string text = "genome g;\n";
    for (int i = 0; i < 200000; ++i) {
        text += static_cast<char>(' ' + random() % 95);
    }
    auto result = devo::check_text("ascii.genome", text);
    EXPECT_FALSE(result.ok());
    EXPECT_LE(result.diagnostics->all().size(), devo::Diagnostics::error_limit + 1);
}

TEST(Robustness, InvalidUtf8) {
    for (std::string bad : {"\xC0\xAF", "\xED\xA0\x80", "\xF5\x80\x80\x80", "\xE2\x82", "\xFF"}) {
        auto result = devo::check_text("u.genome", "genome u; // " + bad + "\n");
        EXPECT_TRUE(has_code(result, "invalid-utf8")) << codes(result);
    }
}

TEST(Robustness, NonAsciiOutsideCommentsIsAStrayCharacter) {
    auto result = devo::check_text("n.genome", "genome n;\nstate \xC3\xA9t\xC3\xA9 : bool;\n");
    EXPECT_TRUE(has_code(result, "stray-character")) << codes(result);
}

TEST(Robustness, HundredThousandNestedParentheses) {
    std::string text =
        "genome p;\ndef d = " + std::string(100000, '(') + "1" + std::string(100000, ')') + ";\n";
    auto result = devo::check_text("p.genome", text);
    EXPECT_TRUE(has_code(result, "nesting-too-deep")) << codes(result);
}

TEST(Robustness, HundredThousandNestedBlocks) {
    std::string text = "genome b;\nstate s : bool;\nrule r {\n";
    for (int i = 0; i < 100000; ++i) {
        text += "if s {";
    }
    text += std::string(100000, '}') + "}\n";
    auto result = devo::check_text("b.genome", text);
    EXPECT_TRUE(has_code(result, "nesting-too-deep")) << codes(result);
}

TEST(Robustness, HundredThousandPrefixOperators) {
    std::string text = "genome n;\ndef d = ";
    for (int i = 0; i < 100000; ++i) {
        text += "not ";
    }
    text += "true;\n";
    auto result = devo::check_text("n.genome", text);
    EXPECT_TRUE(has_code(result, "nesting-too-deep")) << codes(result);
}

TEST(Robustness, LongOperatorChain) {
    std::string text = "genome c;\ndef d = 1";
    for (int i = 0; i < 200000; ++i) {
        text += " + 1";
    }
    text += ";\n";
    auto result = devo::check_text("c.genome", text);
    EXPECT_TRUE(has_code(result, "statement-too-long")) << codes(result);
}

TEST(Robustness, DeepButShortOperatorChain) {
    std::string text = "genome c;\ndef d = 1";
    for (int i = 0; i < 3000; ++i) {
        text += " + 1";
    }
    text += ";\n";
    auto result = devo::check_text("c.genome", text);
    EXPECT_TRUE(has_code(result, "nesting-too-deep")) << codes(result);
}

TEST(Robustness, TenMegabyteFile) {
    std::string text = "genome big;\n";
    for (int i = 0; text.size() < (10u << 20); ++i) {
        text += "state s" + std::to_string(i) + " : int in 0..10 = 3;  // a state of the file\n";
    }
    auto result = devo::check_text("big.genome", text);
    EXPECT_FALSE(result.diagnostics->has_errors()) << codes(result);
    EXPECT_GT(result.diagnostics->warning_count(), 100000u); // every state is unused
}

TEST(Robustness, UnterminatedComment) {
    auto result = devo::check_text("u.genome", "genome u;\n/* never closed\nstate s : bool;\n");
    EXPECT_TRUE(has_code(result, "unterminated-comment")) << codes(result);
}

TEST(Robustness, MissingFileAndDirectory) {
    auto missing = devo::check_file("/nonexistent/dir/x.genome");
    EXPECT_TRUE(has_code(missing, "unreadable-file")) << codes(missing);
    auto directory = devo::check_file(DEVO_SOURCE_DIR);
    EXPECT_TRUE(has_code(directory, "unreadable-file")) << codes(directory);
    EXPECT_NE(devo::render(*directory.diagnostics).find("is a directory"), std::string::npos);
}

TEST(Robustness, HugeIntegerLiteral) {
    auto result = devo::check_text("i.genome",
                                   "genome i;\nparam p : int in 0..99999999999999999999999 = 1;\n");
    EXPECT_TRUE(has_code(result, "literal-too-large")) << codes(result);
}

} // namespace
