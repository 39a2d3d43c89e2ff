// The checker's findings on small genomes: precedence, types, ranges, symbols, warnings.
#include "compiler/pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

devo::CompiledGenome check(const std::string& body) {
    return devo::check_text("t.genome", "genome t;\n" + body);
}

std::string rendered(const devo::CompiledGenome& result) {
    return devo::render(*result.diagnostics);
}

const devo::ast::Binary& binary(const devo::ast::ExprPtr& e) {
    return std::get<devo::ast::Binary>(e->node);
}

TEST(Checker, PrecedenceOfLogicComparisonAndArithmetic) {
    auto result = check("broadcast state x : int in 0..9 = 0;\nstate y : bool;\n"
                        "def d = x % 2 == 1 and not y or x + 1 * 2 > 3;\n");
    ASSERT_TRUE(result.ok()) << rendered(result);
    const auto& root = binary(result.genome->defs[0].value);
    EXPECT_EQ(root.op, devo::ast::BinaryOp::Or);
    const auto& conjunction = binary(root.left);
    EXPECT_EQ(conjunction.op, devo::ast::BinaryOp::And);
    EXPECT_EQ(binary(conjunction.left).op, devo::ast::BinaryOp::Equal);
    EXPECT_EQ(binary(binary(conjunction.left).left).op, devo::ast::BinaryOp::Remainder);
    const auto& greater = binary(root.right);
    EXPECT_EQ(greater.op, devo::ast::BinaryOp::Greater);
    EXPECT_EQ(binary(greater.left).op, devo::ast::BinaryOp::Add);
    EXPECT_EQ(binary(binary(greater.left).right).op, devo::ast::BinaryOp::Multiply);
}

TEST(Checker, AnnotatesExpressionTypes) {
    auto result = check("port X;\ngradient g over link X;\nstate s : int in 0..3;\n"
                        "rule r { if g + 1 > 2 { s = 1; } }\n");
    ASSERT_TRUE(result.ok()) << rendered(result);
    const auto& branch = std::get<devo::ast::If>(result.genome->rules[0].body[0].node);
    EXPECT_EQ(branch.branches[0].condition->type.kind, devo::ast::TypeKind::Bool);
    EXPECT_EQ(binary(branch.branches[0].condition).left->type.kind, devo::ast::TypeKind::Hops);
}

TEST(Checker, RecordsSymbolsAndDeclaredRanges) {
    auto result = check("enum Region { none, north }\nstate r : Region = north;\n"
                        "port X capacity 2;\ngradient g over link X max 40;\n"
                        "state q : int in -5..5 = 0;\nrule use { if r == north and q > 0 "
                        "and defined(g) { q = 1; } }\n");
    ASSERT_TRUE(result.ok()) << rendered(result);
    const auto& symbols = result.checked.symbols;
    EXPECT_EQ(symbols.at("north").kind, devo::SymbolKind::EnumMember);
    EXPECT_EQ(symbols.at("north").member, 1);
    EXPECT_EQ(symbols.at("q").kind, devo::SymbolKind::State);
    EXPECT_EQ(result.checked.state_ranges[1].low, -5);
    EXPECT_EQ(result.checked.port_capacities[0], 2);
    EXPECT_EQ(result.checked.gradient_limits[0], 40);
}

TEST(Checker, RangeAnalysisFindsConditionsThatNeverHold) {
    auto result = check("port X;\ngradient g over link X;\nstate s : int in 0..3;\n"
                        "rule r { if s > 3 { s = 0; } if g == -1 { s = 1; } if s >= 0 and "
                        "s <= 3 { s = 2; } }\n");
    EXPECT_FALSE(result.diagnostics->has_errors()) << rendered(result);
    EXPECT_EQ(result.diagnostics->warning_count(), 2u) << rendered(result);
    EXPECT_NE(rendered(result).find("t.genome:5:13: warning: this condition can never be true"),
              std::string::npos)
        << rendered(result);
}

TEST(Checker, SeveralErrorsInOneRun) {
    auto result = check("state s : int in 0..3;\nrule r { s = true; t = 1; move fly; }\n");
    EXPECT_EQ(result.diagnostics->error_count(), 3u) << rendered(result);
}

TEST(Checker, NeighbourFieldsNeedBroadcastState) {
    auto result = check("state secret : int in 0..3;\nbroadcast state open_value : int in 0..3;\n"
                        "rule r { if exists(n where n.open_value > secret) { secret = 1; } }\n");
    EXPECT_TRUE(result.ok()) << rendered(result);
    auto bad = check("state secret : int in 0..3;\n"
                     "rule r { if exists(n where n.secret > 0) { secret = 1; } }\n");
    EXPECT_NE(rendered(bad).find("state 'secret' is private"), std::string::npos) << rendered(bad);
}

TEST(Checker, QueryResultsMayBeUndefined) {
    auto result =
        check("relay q : int in 0..9 over c by max;\nclass c(n) when true { spring off; }\n"
              "rule r { q = max(n in c : n.q); }\n");
    EXPECT_NE(rendered(result).find("may be undefined; use defined_or"), std::string::npos)
        << rendered(result);
    auto fixed =
        check("relay q : int in 0..9 over c by max;\nclass c(n) when true { spring off; }\n"
              "rule r { q = defined_or(max(n in c : n.q), 0); }\n");
    EXPECT_TRUE(fixed.ok()) << rendered(fixed);
}

namespace fs = std::filesystem;

TEST(ShippedGenomes, CheckCleanWithoutWarnings) {
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(DEVO_SOURCE_DIR) / "genomes")) {
        if (entry.path().extension() != ".genome") {
            continue;
        }
        auto result = devo::check_file(entry.path().string());
        EXPECT_TRUE(result.ok()) << rendered(result);
        EXPECT_EQ(result.diagnostics->warning_count(), 0u) << rendered(result);
        ++checked;
    }
    EXPECT_GE(checked, 4);
}

TEST(ShippedGenomes, BranchedDeclaresAlgorithmOne) {
    auto result = devo::check_file(std::string(DEVO_SOURCE_DIR) + "/genomes/branched.genome");
    ASSERT_TRUE(result.ok()) << rendered(result);
    const devo::ast::Genome& g = *result.genome;
    ASSERT_EQ(g.ports.size(), 2u);
    EXPECT_EQ(g.ports[0].name.text, "X");
    EXPECT_EQ(g.ports[1].name.text, "Y");
    ASSERT_EQ(g.gradients.size(), 4u);
    EXPECT_EQ(g.gradients[0].link_port->text, "X");
    std::vector<std::string> classes;
    for (const auto& c : g.classes) {
        classes.push_back(c.name.text);
    }
    EXPECT_EQ(classes, (std::vector<std::string>{"linked_pair", "structure", "toward_recruiter",
                                                 "free_lab", "outside"}));
    ASSERT_EQ(g.roles.size(), 2u);
    EXPECT_EQ(g.roles[0].text, "seed");
}

} // namespace
