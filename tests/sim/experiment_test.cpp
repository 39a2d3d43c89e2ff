// Experiment files: golden broken files with their exact diagnostics, valid files parsed into
// the expected structure, the shipped genomes/*.experiment clean, and no input that crashes.
// Set DEVO_UPDATE_GOLDEN=1 to rewrite the .expected files, then read the diff.
#include "experiment/experiment.h"
#include "harness/files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace devo::sim;
using namespace devo::experiment;

const fs::path source_dir = fs::path(DEVO_SOURCE_DIR);
const fs::path golden_dir = source_dir / "tests" / "golden" / "experiment";

std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

// Loads text in memory; the rendered diagnostics go to `rendered`.
std::optional<Experiment> load(const std::string& text, std::string* rendered = nullptr,
                               const std::string& name = "test.experiment") {
    devo::SourceFile source(name, text);
    devo::Diagnostics diagnostics(source);
    auto experiment = load_experiment(source, diagnostics);
    if (rendered) {
        *rendered = devo::render(diagnostics);
    }
    EXPECT_EQ(experiment.has_value(), !diagnostics.has_errors());
    return experiment;
}

std::vector<std::string> files_in(const fs::path& dir, const std::string& extension) {
    return devo::testing::file_stems(dir, extension);
}

std::string param_name(const testing::TestParamInfo<std::string>& info) {
    return info.param;
}

// ---- Golden broken files: one mistake each, the rendered diagnostics exactly.

class GoldenExperiment : public testing::TestWithParam<std::string> {};

TEST_P(GoldenExperiment, DiagnosticsMatch) {
    const std::string name = GetParam();
    fs::path expected_path = golden_dir / (name + ".expected");
    std::string actual;
    auto experiment =
        load(read_all(golden_dir / (name + ".experiment")), &actual, name + ".experiment");
    if (std::getenv("DEVO_UPDATE_GOLDEN")) {
        std::ofstream(expected_path, std::ios::binary) << actual;
        GTEST_SKIP() << "rewrote " << expected_path;
    }
    ASSERT_TRUE(fs::exists(expected_path)) << "missing " << expected_path;
    EXPECT_EQ(read_all(expected_path), actual);
    EXPECT_FALSE(experiment.has_value()) << name << " is a broken experiment but loaded";
}

INSTANTIATE_TEST_SUITE_P(Experiment, GoldenExperiment,
                         testing::ValuesIn(files_in(golden_dir, ".experiment")), param_name);

TEST(GoldenExperimentSet, HasEnoughCases) {
    EXPECT_GE(files_in(golden_dir, ".experiment").size(), 40u);
}

// ---- The shipped experiments load without a single diagnostic.

class ShippedExperiment : public testing::TestWithParam<std::string> {};

TEST_P(ShippedExperiment, LoadsClean) {
    auto load =
        load_experiment_file((source_dir / "genomes" / (GetParam() + ".experiment")).string());
    ASSERT_TRUE(load.ok()) << devo::render(*load.diagnostics);
    EXPECT_EQ(load.diagnostics->all().size(), 0u) << devo::render(*load.diagnostics);
    EXPECT_TRUE(fs::exists(load.experiment->genome_path)) << load.experiment->genome_path;
    // 100 seeds at 95% for the thesis's chapter 5 figures; the 80-robot body-and-limbs runs are
    // long, and the thesis had 20 of them: at least 20 seeds, at least 90% to pass.
    const std::size_t seeds = load.experiment->seeds.size();
    EXPECT_GE(seeds, GetParam() == "body_limbs" ? 20u : 100u);
    ASSERT_EQ(load.experiment->expectations.size(), 1u);
    EXPECT_GE(load.experiment->expectations[0].required_passes() * 10, seeds * 9);
}

INSTANTIATE_TEST_SUITE_P(Genomes, ShippedExperiment,
                         testing::ValuesIn(files_in(source_dir / "genomes", ".experiment")),
                         param_name);

TEST(ShippedExperiments, AllFourExist) {
    auto names = files_in(source_dir / "genomes", ".experiment");
    for (const char* name : {"branched_13", "branched_20", "chain_9", "t_shape"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    }
}

TEST(ShippedExperiments, Branched13IsThesisFigure53) {
    auto load = load_experiment_file((source_dir / "genomes" / "branched_13.experiment").string());
    ASSERT_TRUE(load.ok()) << devo::render(*load.diagnostics);
    const Experiment& e = *load.experiment;
    EXPECT_EQ(e.robot_count(), 13);
    EXPECT_EQ(e.robots_of_role("seed"), 1);
    EXPECT_DOUBLE_EQ(e.neighbourhood.cutoff, 3.56 * 0.5);
    const auto& chain = std::get<ChainShape>(e.expectations[0].structure->shape);
    EXPECT_EQ(chain.length, 7);
    ASSERT_EQ(chain.legs.size(), 1u);
    EXPECT_EQ(chain.legs[0].at, (std::vector<std::int64_t>{1, 3, 5}));
    EXPECT_EQ(tree_size(chain_tree(chain)), 13u);
}

// ---- A valid file, every field.

const char* full_file = R"yaml(experiment: full.1
genome: sub/body.genome
params: { N_limb: 17, k_attr: 1.0, grow_east: false, offset: -2, tiny: 1e-3 }
robot: { preset: thesis, diameter: 0.6 }
arena: { width: 20, height: 18.5 }
neighbourhood: { model: unit_disk, cutoff: 2.5, refresh: 4, linked: graph }
robots:
  - role: body_bot
    count: 10
    place: { central: { radius: 3, center: [1, -1] } }
  - role: limb_bot
    count: 6
    place: { central: { radius: 3, center: [1, -1] }, periphery: { outer: 5 } }
  - role: north_source
    place: { at: [[0, 0]] }
  - role: seed
    place: { at: [[0.6, 0]] }
  - role: spare
    count: 5
    place: { grid: { origin: [-8, -8], spacing: 0.7, columns: 2 } }
  - role: far
    count: 2
    place: { uniform: { x: [6, 8], y: [-1, 1] } }
  - role: ring
    count: 3
    place: { periphery: { inner: 0.5, outer: 1.5, center: [-6, 6] } }
overseer:
  phases:
    - phase: limbs
      after_quiet: 720
      quiet_on: [{ gradient_changed: [N, S], role: body_bot }, source_moved]
  end: { after_quiet: 2700, quiet_on: [{ message: recruit }, link_formed] }
steps: 18000
seeds: [3, 1, 4]
expect:
  - share: 0.5
    seeds: [1, 4]
    structure: { root: north_source, tree: "(r (a b) c)" }
    counts:
      linked: [3, 8]
      unlinked: [20, 25]
      role: { far: 2 }
      state: { super_type: { T_limb: [5, 6], T_body: 10 }, recruited: { true: 6 } }
    longest_link: 2.25
    settled_by: 17000
    settled_after: 10
  - structure: { chain: 4, port: X, legs: [{ port: Y, length: 1, at: [0] }, { port: Z, length: 2, at: [1, 3] }] }
)yaml";

TEST(ExperimentLoad, FullFileGivesEveryField) {
    std::string rendered;
    auto e = load(full_file, &rendered, "dir/full.experiment");
    ASSERT_TRUE(e) << rendered;
    EXPECT_EQ(rendered, "");
    EXPECT_EQ(e->name, "full.1");
    EXPECT_EQ(e->genome, "sub/body.genome");
    EXPECT_EQ(e->genome_path, "dir/sub/body.genome");
    EXPECT_EQ(e->genome_location, (devo::Location{2, 9}));

    ASSERT_EQ(e->params.size(), 5u);
    EXPECT_EQ(e->params[0].name, "N_limb");
    EXPECT_EQ(std::get<std::int64_t>(e->params[0].value), 17);
    EXPECT_EQ(e->params[0].name_location, (devo::Location{3, 11}));
    EXPECT_EQ(e->params[0].value_location, (devo::Location{3, 19}));
    EXPECT_DOUBLE_EQ(std::get<double>(e->params[1].value), 1.0);
    EXPECT_EQ(std::get<bool>(e->params[2].value), false);
    EXPECT_EQ(std::get<std::int64_t>(e->params[3].value), -2);
    EXPECT_DOUBLE_EQ(std::get<double>(e->params[4].value), 0.001);

    EXPECT_EQ(e->robot.preset, "thesis");
    EXPECT_DOUBLE_EQ(e->robot.diameter, 0.6);
    EXPECT_DOUBLE_EQ(e->arena.width, 20);
    EXPECT_DOUBLE_EQ(e->arena.height, 18.5);
    EXPECT_EQ(e->neighbourhood.model, devo::sim::NeighbourhoodModel::UnitDisk);
    EXPECT_DOUBLE_EQ(e->neighbourhood.cutoff, 2.5);
    EXPECT_EQ(e->neighbourhood.refresh, 4);
    EXPECT_FALSE(e->neighbourhood.linked_always);

    ASSERT_EQ(e->robots.size(), 7u);
    EXPECT_EQ(e->robot_count(), 28);
    const auto& disc = std::get<CentralPlacement>(e->robots[0].place);
    EXPECT_DOUBLE_EQ(disc.radius, 3);
    EXPECT_DOUBLE_EQ(disc.center.x, 1);
    EXPECT_DOUBLE_EQ(disc.center.y, -1);
    const auto& around = std::get<PeripheryPlacement>(e->robots[1].place);
    EXPECT_DOUBLE_EQ(around.inner, 3) << "the ring starts at the central area's edge";
    EXPECT_DOUBLE_EQ(around.outer, 5);
    EXPECT_DOUBLE_EQ(around.center.x, 1);
    EXPECT_EQ(e->robots[3].count, 1) << "an 'at' list gives the count";
    const auto& fixed = std::get<FixedPlacement>(e->robots[3].place);
    ASSERT_EQ(fixed.points.size(), 1u);
    EXPECT_DOUBLE_EQ(fixed.points[0].x, 0.6);
    EXPECT_EQ(fixed.locations[0], (devo::Location{17, 19}));
    const auto& grid = std::get<GridPlacement>(e->robots[4].place);
    EXPECT_EQ(grid.columns, 2);
    EXPECT_DOUBLE_EQ(grid.spacing, 0.7);
    const auto& box = std::get<UniformPlacement>(e->robots[5].place);
    EXPECT_DOUBLE_EQ(box.x.min, 6);
    EXPECT_DOUBLE_EQ(box.y.max, 1);
    EXPECT_EQ(e->robots[5].role, "far");
    EXPECT_EQ(e->robots[5].role_location, (devo::Location{21, 11}));
    EXPECT_EQ(e->robots[5].place_location, (devo::Location{23, 12}));
    const auto& ring = std::get<PeripheryPlacement>(e->robots[6].place);
    EXPECT_DOUBLE_EQ(ring.inner, 0.5);
    EXPECT_DOUBLE_EQ(ring.center.y, 6);

    ASSERT_EQ(e->overseer.phases.size(), 1u);
    const PhaseChange& limbs = e->overseer.phases[0];
    EXPECT_EQ(limbs.phase, "limbs");
    EXPECT_EQ(limbs.timer.after_quiet, 720);
    ASSERT_EQ(limbs.timer.quiet_on.size(), 2u);
    EXPECT_EQ(limbs.timer.quiet_on[0].event, OverseerEvent::GradientChanged);
    EXPECT_EQ(limbs.timer.quiet_on[0].names, (std::vector<std::string>{"N", "S"}));
    EXPECT_EQ(limbs.timer.quiet_on[0].role, "body_bot");
    EXPECT_EQ(limbs.timer.quiet_on[1].event, OverseerEvent::SourceMoved);
    EXPECT_TRUE(limbs.timer.quiet_on[1].names.empty());
    ASSERT_TRUE(e->overseer.end);
    EXPECT_EQ(e->overseer.end->after_quiet, 2700);
    EXPECT_EQ(e->overseer.end->quiet_on[0].event, OverseerEvent::Message);
    EXPECT_EQ(e->overseer.end->quiet_on[0].names, (std::vector<std::string>{"recruit"}));
    EXPECT_EQ(e->overseer.end->quiet_on[1].event, OverseerEvent::LinkFormed);

    EXPECT_EQ(e->steps, 18000);
    EXPECT_EQ(e->seeds, (std::vector<std::uint64_t>{3, 1, 4}));

    ASSERT_EQ(e->expectations.size(), 2u);
    const Expectation& first = e->expectations[0];
    EXPECT_DOUBLE_EQ(first.share, 0.5);
    EXPECT_EQ(first.seeds, (std::vector<std::uint64_t>{1, 4}));
    EXPECT_EQ(first.required_passes(), 1u);
    EXPECT_EQ(first.structure->root_role, "north_source");
    const auto& tree = std::get<TreeShape>(first.structure->shape);
    EXPECT_EQ(tree.text, "(r (a b) c)");
    EXPECT_EQ(tree_size(tree.root), 4u);
    EXPECT_EQ(first.counts.linked->min, 3);
    EXPECT_EQ(first.counts.linked->max, 8);
    EXPECT_EQ(first.counts.unlinked->min, 20);
    EXPECT_EQ(first.counts.unlinked->max, 25);
    ASSERT_EQ(first.counts.roles.size(), 1u);
    EXPECT_EQ(first.counts.roles[0].role, "far");
    ASSERT_EQ(first.counts.states.size(), 3u);
    EXPECT_EQ(first.counts.states[0].state, "super_type");
    EXPECT_EQ(first.counts.states[0].value, "T_limb");
    EXPECT_EQ(first.counts.states[0].range.max, 6);
    EXPECT_EQ(first.counts.states[2].value, "true");
    EXPECT_DOUBLE_EQ(*first.longest_link, 2.25);
    EXPECT_EQ(first.settled_by, 17000);
    EXPECT_EQ(first.settled_after, 10);

    const Expectation& second = e->expectations[1];
    EXPECT_DOUBLE_EQ(second.share, 1.0) << "default: every seed must pass";
    EXPECT_EQ(second.seeds, e->seeds) << "default: the experiment's seeds";
    EXPECT_EQ(second.required_passes(), 3u);
    EXPECT_EQ(second.structure->root_role, "seed");
    const auto& chain = std::get<ChainShape>(second.structure->shape);
    EXPECT_EQ(chain.length, 4);
    EXPECT_EQ(chain.port, "X");
    ASSERT_EQ(chain.legs.size(), 2u);
    EXPECT_EQ(chain.legs[1].port, "Z");
    EXPECT_EQ(chain.legs[1].length, 2);
    EXPECT_EQ(chain.legs[1].at, (std::vector<std::int64_t>{1, 3}));
    EXPECT_FALSE(second.settled_by);
    EXPECT_FALSE(second.longest_link);
}

TEST(ExperimentLoad, TheExampleInTheDocsLoads) {
    std::string docs = read_all(source_dir / "docs" / "experiments.md");
    std::size_t begin = docs.find("```yaml\n");
    ASSERT_NE(begin, std::string::npos);
    begin += 8;
    std::string example = docs.substr(begin, docs.find("```", begin) - begin);
    std::string rendered;
    auto e = load(example, &rendered, "genomes/example.experiment");
    ASSERT_TRUE(e) << rendered;
    EXPECT_EQ(rendered, "");
    EXPECT_EQ(e->genome_path, "genomes/branched.genome");
}

TEST(ExperimentLoad, DefaultsAreTheThesisWorld) {
    std::string rendered;
    auto e = load("experiment: tiny\ngenome: g.genome\nrobots:\n  - { role: seed, count: 1, "
                  "place: { at: [[0, 0]] } }\nsteps: 10\n",
                  &rendered);
    ASSERT_TRUE(e) << rendered;
    EXPECT_EQ(e->robot.preset, "thesis");
    EXPECT_DOUBLE_EQ(e->robot.diameter, 0.5);
    EXPECT_DOUBLE_EQ(e->arena.width, 16);
    EXPECT_DOUBLE_EQ(e->arena.height, 16);
    EXPECT_EQ(e->neighbourhood.model, devo::sim::NeighbourhoodModel::TrimmedDelaunay);
    EXPECT_DOUBLE_EQ(e->neighbourhood.cutoff, 1.78);
    EXPECT_EQ(e->neighbourhood.refresh, 1);
    EXPECT_TRUE(e->neighbourhood.linked_always);
    EXPECT_TRUE(e->params.empty());
    EXPECT_TRUE(e->overseer.phases.empty());
    EXPECT_FALSE(e->overseer.end);
    EXPECT_EQ(e->seeds, (std::vector<std::uint64_t>{1}));
    EXPECT_TRUE(e->expectations.empty());
    EXPECT_EQ(e->genome_path, "g.genome");
}

TEST(ExperimentLoad, PsiswarmPresetScalesTheDefaultCutoff) {
    auto e = load("experiment: lab\ngenome: g.genome\nrobot: psiswarm\narena: { width: 1.7, "
                  "height: 1.8 }\nrobots:\n  - { role: seed, count: 3, place: { uniform: { x: "
                  "[-0.5, 0.5], y: [-0.5, 0.5] } } }\nsteps: 10\nseeds: 7\n");
    ASSERT_TRUE(e);
    EXPECT_DOUBLE_EQ(e->robot.diameter, 0.108);
    EXPECT_DOUBLE_EQ(e->neighbourhood.cutoff, 3.56 * 0.108);
    EXPECT_EQ(e->seeds, (std::vector<std::uint64_t>{7}));
}

// ---- Errors: collected in one run, in file order, at their nodes.

TEST(ExperimentErrors, SeveralInOneRunInFileOrder) {
    std::string rendered;
    auto e = load("experiment: x\ngenome: g.genome\nrobot: thesis\nrobots:\n  - { role: seed, "
                  "count: 0, place: { at: [[0, 0]] } }\n  - { role: free, cont: 3, place: { "
                  "grid: { origin: [0, 0], spacing: 1, columns: 0 } } }\nsteps: -1\nseeds: { "
                  "from: 1, count: 1 }\nneighbourhood: { model: voronoi }\n",
                  &rendered);
    EXPECT_FALSE(e);
    std::vector<std::string> lines;
    std::istringstream in(rendered);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("test.experiment:", 0) == 0) {
            lines.push_back(line.substr(0, line.find(": error")));
        }
    }
    EXPECT_EQ(lines, (std::vector<std::string>{"test.experiment:5:26", "test.experiment:6:19",
                                               "test.experiment:6:82", "test.experiment:7:8",
                                               "test.experiment:9:25"}))
        << rendered;
}

TEST(ExperimentErrors, SyntaxErrorGoesThroughTheReporter) {
    std::string rendered;
    EXPECT_FALSE(load("experiment: x\nrobots: [1, 2\nsteps: 3\n", &rendered));
    EXPECT_EQ(rendered.rfind("test.experiment:3:6: error: invalid YAML: ", 0), 0u) << rendered;
    EXPECT_NE(rendered.find("[yaml-syntax]"), std::string::npos);
}

TEST(ExperimentErrors, StrayTokenAfterTheDocument) {
    // yaml-cpp 0.7 loops forever on this in LoadAll and drops the ',' in Load.
    std::string rendered;
    EXPECT_FALSE(load("{ experiment: x },\n", &rendered));
    EXPECT_EQ(rendered.rfind("test.experiment:1:18: error: invalid YAML: unexpected ','", 0), 0u)
        << rendered;
    EXPECT_FALSE(load(",", &rendered));
    EXPECT_EQ(rendered.rfind("test.experiment:1:1: error: invalid YAML: unexpected ','", 0), 0u)
        << rendered;
}

TEST(ExperimentErrors, ColumnsCountCodePoints) {
    std::string rendered;
    EXPECT_FALSE(
        load("experiment: \xC3\xA9t\xC3\xA9\ngenome: g\nrobots: []\nsteps: 1\n", &rendered));
    EXPECT_NE(rendered.find("test.experiment:1:13: error:"), std::string::npos) << rendered;
    EXPECT_NE(rendered.find("test.experiment:3:9: error: 'robots' is empty"), std::string::npos)
        << rendered;
}

TEST(ExperimentErrors, InvalidUtf8IsOneError) {
    std::string rendered;
    EXPECT_FALSE(load("experiment: x\ngenome: \xFF\n", &rendered));
    EXPECT_NE(rendered.find("test.experiment:2:9: error: the file is not valid UTF-8"),
              std::string::npos)
        << rendered;
}

TEST(ExperimentErrors, MissingFileIsADiagnostic) {
    auto load = load_experiment_file("/nonexistent/x.experiment");
    EXPECT_FALSE(load.ok());
    ASSERT_EQ(load.diagnostics->all().size(), 1u);
    EXPECT_EQ(load.diagnostics->all()[0].code, "unreadable-file");
}

TEST(ExperimentErrors, TopLevelMustBeAMap) {
    std::string rendered;
    EXPECT_FALSE(load("- 1\n- 2\n", &rendered));
    EXPECT_NE(rendered.find("1:1: error: expected a map (the experiment)"), std::string::npos)
        << rendered;
}

TEST(ExperimentErrors, TruthValuesAreStrict) {
    std::string rendered;
    EXPECT_FALSE(load("experiment: x\ngenome: g\nparams: { free_repulsion: on }\nrobots:\n  - { "
                      "role: seed, count: 1, place: { at: [[0, 0]] } }\nsteps: 1\n",
                      &rendered));
    EXPECT_NE(rendered.find("expected a number or true/false for parameter 'free_repulsion', "
                            "found 'on'"),
              std::string::npos)
        << rendered;
}

TEST(ExperimentErrors, NonFiniteNumbersAreRefused) {
    for (const char* value : {".inf", "-.inf", ".nan", "1e999", "0x10", "1_000"}) {
        std::string rendered;
        std::string text = std::string("experiment: x\ngenome: g\narena: { width: ") + value +
                           ", height: 4 }\nrobots:\n  - { role: seed, count: 1, place: { at: "
                           "[[0, 0]] } }\nsteps: 1\n";
        EXPECT_FALSE(load(text, &rendered)) << value;
        EXPECT_NE(rendered.find("test.experiment:3:17:"), std::string::npos) << rendered;
    }
}

// ---- Warnings do not stop a load.

TEST(ExperimentWarnings, ReportedButLoaded) {
    std::string rendered;
    auto e = load("experiment: x\ngenome: g\nneighbourhood: { cutoff: 0.3 }\nrobots:\n  - { role: "
                  "a, count: 1, place: { central: { radius: 2 }, periphery: { inner: 1, outer: "
                  "3 } } }\noverseer:\n  end: { after_quiet: 50 }\nsteps: 40\n",
                  &rendered);
    ASSERT_TRUE(e) << rendered;
    EXPECT_NE(rendered.find("3:26: warning: the cutoff 0.3 is less than a robot's diameter"),
              std::string::npos)
        << rendered;
    EXPECT_NE(rendered.find("[periphery-overlaps-centre]"), std::string::npos) << rendered;
    EXPECT_NE(rendered.find("7:23: warning: this timer needs 50 quiet steps"), std::string::npos)
        << rendered;
}

// ---- Trees

TEST(ExperimentTrees, ParseAndCompareUpToIsomorphism) {
    auto tree = [](const char* text) { return std::get<TreeNode>(parse_tree(text)); };
    EXPECT_EQ(tree_size(tree("(a (b c) d)")), 4u);
    EXPECT_EQ(tree("(a (b c) d)").children[0].label, "b");
    EXPECT_EQ(tree_size(tree("solo")), 1u);
    EXPECT_EQ(canonical_tree(tree("(a (b c) d)")), canonical_tree(tree("(x y (z w))")));
    EXPECT_NE(canonical_tree(tree("(a (b c) d)")), canonical_tree(tree("(a b c d)")));
    EXPECT_NE(canonical_tree(tree("(a (b c))")), canonical_tree(tree("(b a c)")))
        << "rooted: where the root sits matters";
}

TEST(ExperimentTrees, ParseErrorsGiveOffsets) {
    auto error = [](const char* text) { return std::get<TreeParseError>(parse_tree(text)); };
    EXPECT_EQ(error("").offset, 0u);
    EXPECT_EQ(error("(a (b c)").offset, 0u);
    EXPECT_EQ(error("(a b))").offset, 5u);
    EXPECT_EQ(error("(a (b c) d) e").offset, 12u);
    EXPECT_EQ(error("((a) b)").offset, 1u);
    EXPECT_EQ(error("(a ())").offset, 4u);
    EXPECT_EQ(error(")").offset, 0u);
    std::string deep;
    for (int i = 0; i < 300; ++i) {
        deep += "(a ";
    }
    EXPECT_EQ(error(deep.c_str()).message, "nested more than 256 deep");
}

TEST(ExperimentTrees, ChainWithLegsAsATree) {
    ChainShape branched{7, "X", {}, {{"Y", 2, {1, 3, 5}, {}, {}}}};
    TreeNode tree = chain_tree(branched);
    EXPECT_EQ(tree_size(tree), 13u);
    auto expected = std::get<TreeNode>(parse_tree("(s (a (l m) (b (c (l m) (d (e (l m) f))))))"));
    EXPECT_EQ(canonical_tree(tree), canonical_tree(expected));
}

// ---- Robustness: no input crashes the loader.

void load_quietly(const std::string& text) {
    devo::SourceFile source("fuzz.experiment", text);
    devo::Diagnostics diagnostics(source);
    auto experiment = load_experiment(source, diagnostics);
    EXPECT_EQ(experiment.has_value(), !diagnostics.has_errors());
    (void)devo::render(diagnostics);
}

TEST(ExperimentRobustness, EveryPrefixOfTheShippedFiles) {
    for (const std::string& name : files_in(source_dir / "genomes", ".experiment")) {
        std::string text = read_all(source_dir / "genomes" / (name + ".experiment"));
        for (std::size_t cut = 0; cut <= text.size(); cut += 7) {
            load_quietly(text.substr(0, cut));
        }
    }
}

TEST(ExperimentRobustness, RandomMutations) {
    std::string text = full_file;
    std::mt19937 random(20240613);
    const std::string alphabet = "{}[]:,-\"'#&*!|>? \n\t0123456789.eE~abcxyz";
    for (int round = 0; round < 1500; ++round) {
        std::string mutated = text;
        int edits = 1 + static_cast<int>(random() % 4);
        for (int k = 0; k < edits; ++k) {
            std::size_t at = random() % mutated.size();
            switch (random() % 3) {
            case 0:
                mutated[at] = alphabet[random() % alphabet.size()];
                break;
            case 1:
                mutated.erase(at, 1 + random() % 8);
                break;
            default:
                mutated.insert(at, 1, alphabet[random() % alphabet.size()]);
                break;
            }
            if (mutated.empty()) {
                mutated = "x";
            }
        }
        load_quietly(mutated);
    }
}

TEST(ExperimentRobustness, HugeCountsAndDeepNesting) {
    load_quietly("experiment: x\ngenome: g\nrobots:\n  - { role: a, count: 99999999999999999999, "
                 "place: { at: [[0, 0]] } }\nsteps: 1\n");
    load_quietly("experiment: x\ngenome: g\nrobots:\n  - { role: a, count: 100000, place: { "
                 "grid: { origin: [0, 0], spacing: 0.5, columns: 1 } } }\nsteps: 1\n");
    load_quietly(std::string(5000, '[') + std::string(5000, ']'));
    load_quietly("a: &x [*x]\n");
    load_quietly(std::string("\xEF\xBB\xBF") + "experiment: bom\n");
}

} // namespace
