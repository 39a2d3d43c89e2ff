// The overseer: quiet timers that restart on their events, the end timer, and its names
// resolved against the genome with clear errors. Each run is checked against the world as an
// independent observer sees it step by step.
#include "experiment/run.h"
#include "harness/static_world.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

namespace {

namespace fs = std::filesystem;

// An experiment file next to the shipped genomes' copies: `body` follows the header lines.
std::string write_experiment(const std::string& name, const std::string& genome,
                             const std::string& body) {
    fs::path dir = fs::temp_directory_path() / "devo-overseer-test";
    fs::create_directories(dir);
    fs::path path = dir / (name + ".experiment");
    std::ofstream(path) << "experiment: " << name << "\ngenome: " << DEVO_SOURCE_DIR << "/genomes/"
                        << genome << "\n"
                        << body;
    return path.string();
}

struct Prepared {
    std::optional<devo::experiment::PreparedExperiment> experiment;
    std::string errors;
};

Prepared prepare(const std::string& path) {
    Prepared out;
    auto load = devo::experiment::load_experiment_file(path);
    if (!load.ok()) {
        out.errors = devo::render(*load.diagnostics);
        return out;
    }
    std::string genome_report;
    out.experiment = devo::experiment::prepare_experiment(*load.experiment, {}, *load.diagnostics,
                                                          genome_report);
    out.errors = devo::render(*load.diagnostics) + genome_report;
    if (out.experiment) {
        std::string why;
        auto engine = devo::testing::test_engine() == devo::testing::Engine::Cpp
                          ? devo::experiment::Engine::Cpp
                          : devo::experiment::Engine::Vm;
        EXPECT_TRUE(devo::experiment::use_engine(*out.experiment, engine, why)) << why;
    }
    return out;
}

const char* chain_world = R"(params: { x_N: 6, k_att: 1.0, L_att: 0.9, k_rep: 0.5, L_rep: 2.7 }
robot: thesis
arena: { width: 16, height: 16 }
neighbourhood: { model: delaunay, cutoff: 1.78 }
robots:
  - { role: seed, count: 1, place: { at: [[0, 0]] } }
  - { role: free, count: 8, place: { periphery: { inner: 0.75, outer: 2.5 } } }
seeds: [1, 2, 3]
expect: { counts: { linked: 6 } }
)";

// Every agent's links (peer, port) after each step, as an observer outside the overseer sees.
struct LinkLog {
    std::vector<std::set<std::tuple<int, int, int>>> per_step; // (agent, peer, port)

    devo::experiment::RunObserver observer() {
        devo::experiment::RunObserver observer;
        observer.every = 1;
        observer.observe = [this](const devo::sim::World& world, std::int64_t step) {
            if (step == 0) {
                return; // per_step[k] is after step k + 1
            }
            std::set<std::tuple<int, int, int>> links;
            for (int a = 0; a < world.size(); ++a) {
                for (int l = 0; l < world.agent(a).link_count(); ++l) {
                    links.insert({a, world.agent(a).link(l).peer, world.agent(a).link(l).port});
                }
            }
            per_step.push_back(links);
        };
        return observer;
    }
    // The last step (1-based) in which a link of an agent accepted by `counts` appeared.
    template <typename Counts>
    std::int64_t last_formed(Counts counts) const {
        std::int64_t last = 0;
        std::set<std::tuple<int, int, int>> before;
        for (std::size_t s = 0; s < per_step.size(); ++s) {
            for (const auto& link : per_step[s]) {
                if (!before.count(link) && counts(std::get<0>(link))) {
                    last = static_cast<std::int64_t>(s) + 1;
                }
            }
            before = per_step[s];
        }
        return last;
    }
};

TEST(Overseer, EndTimerFiresAfterTheLastLinkFormed) {
    auto p = prepare(write_experiment(
        "end-quiet", "chain.genome",
        std::string(chain_world) +
            "overseer: { end: { after_quiet: 150, quiet_on: [link_formed] } }\nsteps: 5000\n"));
    ASSERT_TRUE(p.experiment) << p.errors;
    for (std::uint64_t seed : {1, 2, 3}) {
        LinkLog log;
        std::unique_ptr<devo::sim::World> world;
        auto run = devo::experiment::run_experiment(*p.experiment, seed, world, log.observer());
        std::int64_t last = log.last_formed([](int) { return true; });
        ASSERT_GT(last, 0) << "seed " << seed << ": the chain grows";
        EXPECT_TRUE(run.overseer.ended_by_timer) << "seed " << seed;
        EXPECT_EQ(run.steps, last + 150) << "seed " << seed;
        EXPECT_TRUE(run.passed) << "seed " << seed << ": judged at its last step";
    }
}

TEST(Overseer, EventsOfOtherRolesDoNotRestartATimer) {
    auto p = prepare(write_experiment(
        "end-role", "chain.genome",
        std::string(chain_world) +
            "overseer: { end: { after_quiet: 40, quiet_on: [{ link_formed: X, role: seed }] } }\n"
            "steps: 5000\n"));
    ASSERT_TRUE(p.experiment) << p.errors;
    LinkLog log;
    std::unique_ptr<devo::sim::World> world;
    auto run = devo::experiment::run_experiment(*p.experiment, 1, world, log.observer());
    // The seed is the first group's robot, agent 0: only its one link counts.
    std::int64_t seed_link = log.last_formed([](int agent) { return agent == 0; });
    ASSERT_GT(seed_link, 0);
    EXPECT_EQ(run.steps, seed_link + 40);
    EXPECT_LT(run.steps, log.last_formed([](int) { return true; }) + 40)
        << "later links (of free robots) would have ended it later";
}

TEST(Overseer, PlainAndQuietPhaseTimersInOrder) {
    // Phase limbs after 30 quiet steps of the body's positional gradients; without quiet_on a
    // timer is a plain delay.
    const std::string world = R"(robot: thesis
arena: { width: 16, height: 16 }
neighbourhood: { model: delaunay, cutoff: 1.94 }
robots:
  - { role: north_source, count: 1, place: { central: { radius: 1.6 } } }
  - { role: south_source, count: 1, place: { central: { radius: 1.6 } } }
  - { role: east_source, count: 1, place: { central: { radius: 1.6 } } }
  - { role: west_source, count: 1, place: { central: { radius: 1.6 } } }
  - { role: body_bot, count: 12, place: { central: { radius: 1.6 } } }
  - { role: limb_bot, count: 6, place: { central: { radius: 1.6 }, periphery: { outer: 2.4 } } }
seeds: [4]
expect: { counts: { role: { limb_bot: 6 } } }
)";
    auto plain = prepare(write_experiment(
        "phase-plain", "body_limbs.genome",
        world + "overseer: { phases: [{ phase: limbs, after_quiet: 25 }] }\nsteps: 60\n"));
    ASSERT_TRUE(plain.experiment) << plain.errors;
    std::unique_ptr<devo::sim::World> w;
    auto run = devo::experiment::run_experiment(*plain.experiment, 4, w);
    ASSERT_EQ(run.overseer.phase_changes.size(), 1u);
    EXPECT_EQ(run.overseer.phase_changes[0], (std::pair<std::string, std::int64_t>{"limbs", 25}));
    EXPECT_EQ(w->agent(0).phase(), 1);
    EXPECT_FALSE(run.overseer.ended_by_timer);
    EXPECT_EQ(run.steps, 60);

    auto quiet = prepare(write_experiment(
        "phase-quiet", "body_limbs.genome",
        world + "overseer:\n  phases:\n    - phase: limbs\n      after_quiet: 30\n"
                "      quiet_on: [{ gradient_changed: [N, S, E, W] }]\nsteps: 3000\n"));
    ASSERT_TRUE(quiet.experiment) << quiet.errors;
    // Record every agent's N, S, E, W after each step and find the last change.
    std::vector<std::vector<std::int32_t>> values;
    const auto& module = quiet.experiment->module;
    devo::experiment::RunObserver observer;
    observer.every = 1;
    observer.observe = [&](const devo::sim::World& wd, std::int64_t step) {
        if (step == 0) {
            return;
        }
        std::vector<std::int32_t> v;
        for (int a = 0; a < wd.size(); ++a) {
            for (int g = 0; g < 4; ++g) {
                v.push_back(wd.agent(a).slot(module.gradients[g].value_slot));
            }
        }
        values.push_back(v);
    };
    run = devo::experiment::run_experiment(*quiet.experiment, 4, w, observer);
    ASSERT_EQ(run.overseer.phase_changes.size(), 1u);
    std::int64_t fired = run.overseer.phase_changes[0].second;
    // The timer fires at the first step that follows 30 steps without a change.
    std::int64_t last_change = 0;
    for (std::size_t s = 1; s < values.size() && static_cast<std::int64_t>(s) < fired; ++s) {
        if (values[s] != values[s - 1]) {
            last_change = static_cast<std::int64_t>(s) + 1;
        }
    }
    EXPECT_GT(fired, 30) << "the body's gradients settle only after some steps";
    EXPECT_EQ(fired, last_change + 30) << "last change after step " << last_change;
}

TEST(Overseer, NamesAreResolvedAgainstTheGenome) {
    auto p = prepare(write_experiment(
        "bad-names", "chain.genome",
        std::string(chain_world) +
            "overseer:\n  end: { after_quiet: 10, quiet_on: [{ gradient_changed: x_q }, "
            "{ link_formed: Z }, { message: hello }, { source_moved: x_g, role: sede }] }\n"
            "steps: 100\n"));
    EXPECT_FALSE(p.experiment);
    EXPECT_NE(p.errors.find("genome 'chain' has no gradient 'x_q'; did you mean 'x_g'?"),
              std::string::npos)
        << p.errors;
    EXPECT_NE(p.errors.find("genome 'chain' has no port 'Z'"), std::string::npos) << p.errors;
    EXPECT_NE(p.errors.find("genome 'chain' has no message 'hello'"), std::string::npos)
        << p.errors;
    EXPECT_NE(p.errors.find("genome 'chain' has no role 'sede'; did you mean 'seed'?"),
              std::string::npos)
        << p.errors;
    EXPECT_NE(p.errors.find("bad-names.experiment:13:"), std::string::npos)
        << "file:line:col of the name\n"
        << p.errors;
}

TEST(Overseer, StateCountsNameEnumMembers) {
    const std::string world = R"(robot: thesis
arena: { width: 16, height: 16 }
robots:
  - { role: north_source, count: 1, place: { central: { radius: 1.6 } } }
  - { role: body_bot, count: 5, place: { central: { radius: 1.6 } } }
steps: 5
seeds: [1]
)";
    auto bad = prepare(write_experiment(
        "bad-member", "body_limbs.genome",
        world + "expect: { counts: { state: { super_type: { T_bodi: 6 }, kind: { 2: 1 } } } }\n"));
    EXPECT_FALSE(bad.experiment);
    EXPECT_NE(bad.errors.find("'T_bodi' is not a member of state 'super_type' (T_body, T_limb); "
                              "did you mean 'T_body'?"),
              std::string::npos)
        << bad.errors;
    EXPECT_NE(bad.errors.find("'2' is not a member of state 'kind'"), std::string::npos)
        << bad.errors;

    auto good = prepare(write_experiment(
        "good-member", "body_limbs.genome",
        world + "expect: { counts: { state: { super_type: { T_body: 6, T_limb: 0 } } } }\n"));
    ASSERT_TRUE(good.experiment) << good.errors;
    std::unique_ptr<devo::sim::World> w;
    auto run = devo::experiment::run_experiment(*good.experiment, 1, w);
    EXPECT_TRUE(run.passed);
    ASSERT_EQ(run.checks.size(), 2u);
    EXPECT_EQ(run.checks[0].detail, "6 agents");
}

} // namespace

namespace {

// devo test runs seeds on several threads: a run must not depend on what runs beside it, or
// on what ran before it on the same thread. A grid start (cocircular robots, where Delaunay
// depends on the insertion order) and a random one.
TEST(Run, RunsOnThreadsMatchRunsOneAfterAnother) {
    auto grid = prepare(write_experiment("grid-start", "branched.genome",
                                         R"(params: { x_N: 5, y_N: 3 }
robot: thesis
arena: { width: 16, height: 16 }
neighbourhood: { model: delaunay, cutoff: 1.78 }
robots:
  - { role: seed, count: 1, place: { at: [[0, 0]] } }
  - { role: free, count: 24, place: { grid: { origin: [-2.1, 1.0], spacing: 0.7, columns: 6 } } }
steps: 400
seeds: [1, 2, 3]
expect: { counts: { linked: [0, 25] } }
)"));
    ASSERT_TRUE(grid.experiment) << grid.errors;
    auto random = prepare(std::string(DEVO_SOURCE_DIR) + "/genomes/branched_13.experiment");
    ASSERT_TRUE(random.experiment) << random.errors;
    struct Job {
        const devo::experiment::PreparedExperiment* experiment;
        std::uint64_t seed;
    };
    std::vector<Job> jobs; // runs of one size in a row: each could inherit the last one's state
    for (const auto* experiment : {&*grid.experiment, &*random.experiment}) {
        for (std::uint64_t seed : {1, 2, 3}) {
            jobs.push_back({experiment, seed});
        }
    }
    auto run_one = [](const Job& job) {
        std::unique_ptr<devo::sim::World> world;
        auto run = devo::experiment::run_experiment(*job.experiment, job.seed, world);
        return std::pair{world->hash(), run.settled_at};
    };
    std::vector<std::pair<std::uint64_t, std::optional<std::int64_t>>> sequential,
        threaded(jobs.size()), reversed(jobs.size());
    for (const Job& job : jobs) {
        sequential.push_back(run_one(job));
    }
    for (std::size_t i = jobs.size(); i-- > 0;) { // the other way round, on this thread
        reversed[i] = run_one(jobs[i]);
    }
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        threads.emplace_back([&, i] { threaded[i] = run_one(jobs[i]); });
    }
    for (auto& t : threads) {
        t.join();
    }
    EXPECT_EQ(sequential, threaded);
    EXPECT_EQ(sequential, reversed);
}

} // namespace
