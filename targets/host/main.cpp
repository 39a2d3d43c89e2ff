// The devo command line: one subcommand per job (check, build, verify, disasm, isa, sim, test).
#include "compiler/bounds.h"
#include "compiler/bytecode.h"
#include "compiler/cpp_engine.h"
#include "compiler/emit_cpp.h"
#include "compiler/pipeline.h"
#include "experiment/outputs.h"
#include "experiment/test_runner.h"
#include "support/suggest.h"
#include "targets/psiswarm/profile.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

// Exit codes: 0 all good, 1 a genome has errors, 2 the command line itself is wrong.
constexpr int exit_genome_errors = 1;
constexpr int exit_usage = 2;

struct CheckOptions {
    std::vector<std::string> files;
    bool warnings_as_errors = false;
    bool quiet = false;
};

int run_check(const CheckOptions& options) {
    std::size_t failed = 0;
    for (const std::string& file : options.files) {
        devo::CompiledGenome result = devo::check_file(file);
        const devo::Diagnostics& diagnostics = *result.diagnostics;
        std::fputs(devo::render(diagnostics).c_str(), stderr);
        bool bad = diagnostics.has_errors() ||
                   (options.warnings_as_errors && diagnostics.warning_count() > 0);
        failed += bad ? 1 : 0;
        if (!options.quiet) {
            std::string verdict = bad ? "FAILED" : "ok";
            std::fputs(fmt::format("{}: {} ({} error(s), {} warning(s))\n", file, verdict,
                                   diagnostics.error_count(), diagnostics.warning_count())
                           .c_str(),
                       stdout);
        }
    }
    return failed == 0 ? 0 : exit_genome_errors;
}

// The targets whose limits `devo build --profile` holds a genome to.
const devo::TargetProfile* find_profile(const std::string& name) {
    for (const devo::TargetProfile* profile : {&devo::host_profile(), &devo::psiswarm::profile()}) {
        if (profile->name == name) {
            return profile;
        }
    }
    return nullptr;
}

struct BuildOptions {
    std::string file;
    std::string output;
    std::string emit;
    std::string profile = "host";
    std::string symbol = "devo_genome";
    std::vector<std::string> dump_after;
    bool stats = false;
    bool list_passes = false;
};

// Loads an image file; a missing, unreadable or refused image is a one-line reason.
bool load_image_file(const std::string& path, std::vector<std::uint8_t>& bytes,
                     devo::core::Program& program, std::string& reason) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        reason = fmt::format("{}: cannot open", path);
        return false;
    }
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (bytes.size() > (1u << 20)) {
        reason = fmt::format("{}: larger than 1 MB; not a devo image", path);
        return false;
    }
    devo::core::VerifyError error =
        devo::core::load_program(bytes.data(), static_cast<std::uint32_t>(bytes.size()), program);
    if (!error.ok()) {
        reason = error.function >= 0
                     ? fmt::format("{}: refused: {} (function {}, byte {})", path, error.reason,
                                   error.function, error.offset)
                     : fmt::format("{}: refused: {} (byte {})", path, error.reason, error.offset);
        return false;
    }
    return true;
}

// `devo build --passes`: every pass of the pipeline, in order.
int list_passes() {
    for (const devo::PassInfo& info : devo::passes()) {
        std::fputs(fmt::format("{:<20} {}\n", info.name, info.does).c_str(), stdout);
    }
    return 0;
}

// Compiles through the pipeline, printing the program after each pass of --dump-after (and
// then stopping), or up to what --emit prints; nullopt when it stopped (its status in `status`).
std::optional<devo::CompiledGenome> compile_for_build(const BuildOptions& options, int& status) {
    devo::PipelineOptions pipeline;
    std::vector<devo::Pass> dumps;
    for (const std::string& name : options.dump_after) {
        dumps.push_back(devo::find_pass(name)->pass); // the option's check allows only these
    }
    if (!dumps.empty()) {
        pipeline.stop_after = *std::max_element(dumps.begin(), dumps.end());
    } else if (options.emit == "ast") {
        pipeline.stop_after = devo::Pass::Check;
    } else if (options.emit == "ir") {
        pipeline.stop_after = devo::Pass::FuseCompareJumps; // the IR as the back ends get it
    }
    pipeline.after_pass = [&](devo::Pass pass, const devo::CompiledGenome& compiled) {
        if (std::find(dumps.begin(), dumps.end(), pass) == dumps.end()) {
            return;
        }
        if (dumps.size() > 1) {
            std::fputs(
                fmt::format(";; after {}\n", devo::passes()[static_cast<int>(pass)].name).c_str(),
                stdout);
        }
        std::fputs(devo::dump_after(pass, compiled).c_str(), stdout);
    };
    devo::CompiledGenome compiled = devo::compile_file(options.file, pipeline);
    std::fputs(devo::render(*compiled.diagnostics).c_str(), stderr);
    status = compiled.ok() ? 0 : exit_genome_errors;
    if (!compiled.ok() || !dumps.empty()) {
        return std::nullopt;
    }
    if (options.emit == "ast" || options.emit == "ir") {
        std::fputs(devo::dump_after(*compiled.last, compiled).c_str(), stdout);
        return std::nullopt;
    }
    return compiled;
}

int run_build(const BuildOptions& options) {
    if (options.list_passes) {
        return list_passes();
    }
    if (options.file.empty()) {
        std::fputs("devo build: a genome file is required (or --passes)\n", stderr);
        return exit_usage;
    }
    int status = 0;
    std::optional<devo::CompiledGenome> compiled = compile_for_build(options, status);
    if (!compiled) {
        return status;
    }
    const std::vector<std::uint8_t>& image = compiled->image;
    const devo::core::Program* program = compiled->program.get();
    const devo::TargetProfile& profile = *find_profile(options.profile);
    devo::StaticBounds bounds = devo::compute_bounds(*program, profile);
    if (options.stats) {
        std::fputs(devo::describe_bounds(bounds, profile).c_str(), stdout);
    }
    std::vector<std::string> over = devo::over_limits(bounds, profile);
    for (const std::string& reason : over) {
        std::fputs(fmt::format("{}: error: does not fit profile {}: {}\n", options.file,
                               profile.name, reason)
                       .c_str(),
                   stderr);
    }
    if (!over.empty()) {
        return exit_genome_errors;
    }
    if (options.emit == "asm") {
        std::fputs(devo::disassemble(*program).c_str(), stdout);
        return 0;
    }
    if (options.emit == "cpp") {
        std::string source = devo::emit_cpp(*program, options.symbol);
        if (options.output.empty()) {
            std::fputs(source.c_str(), stdout);
            return 0;
        }
        std::ofstream out(options.output, std::ios::binary);
        out << source;
        if (!out) {
            std::fputs(fmt::format("devo: cannot write {}\n", options.output).c_str(), stderr);
            return exit_genome_errors;
        }
        return 0;
    }
    std::string output = options.output;
    if (output.empty()) {
        std::filesystem::path path(options.file);
        output = path.replace_extension(".dvb").string();
    }
    std::ofstream out(output, std::ios::binary);
    out.write(reinterpret_cast<const char*>(image.data()),
              static_cast<std::streamsize>(image.size()));
    if (!out) {
        std::fputs(fmt::format("devo: cannot write {}\n", output).c_str(), stderr);
        return exit_genome_errors;
    }
    std::fputs(fmt::format("{}: {} bytes\n", output, image.size()).c_str(), stdout);
    return 0;
}

int run_image_command(const std::string& path, bool list) {
    std::vector<std::uint8_t> bytes;
    auto program = std::make_unique<devo::core::Program>();
    std::string reason;
    if (!load_image_file(path, bytes, *program, reason)) {
        std::fputs(fmt::format("devo: {}\n", reason).c_str(), stderr);
        return exit_genome_errors;
    }
    if (list) {
        std::fputs(devo::disassemble(*program).c_str(), stdout);
    } else {
        std::fputs(fmt::format("{}: valid image of genome {}, {} bytes\n", path,
                               std::string(reinterpret_cast<const char*>(program->name),
                                           program->name_length),
                               bytes.size())
                       .c_str(),
                   stdout);
    }
    return 0;
}

struct SimOptions {
    std::string experiment;
    std::optional<std::int64_t> seed;
    std::vector<std::string> sets;
    std::string out = "devo-out";
    std::int64_t trace_every = 10;
    std::string engine = "vm";
    std::string colour_by;             // a state to colour the picture's robots by; empty: by role
    std::optional<std::int64_t> steps; // in place of the experiment's
    int threads = 1;                   // of the world's sense and genome stages
};

const std::map<std::string, devo::experiment::Engine> engine_names = {
    {"vm", devo::experiment::Engine::Vm}, {"cpp", devo::experiment::Engine::Cpp}};

// Loads and binds an experiment; prints its diagnostics; null on any error, with `status` the
// exit status it calls for: a usage error when the only errors are bad --set options.
std::optional<devo::experiment::PreparedExperiment>
load_prepared(const std::string& path, const std::vector<std::string>& sets,
              const std::string& engine, int& status) {
    status = exit_genome_errors;
    devo::experiment::ExperimentLoad load = devo::experiment::load_experiment_file(path);
    if (!load.ok()) {
        std::fputs(devo::render(*load.diagnostics).c_str(), stderr);
        return std::nullopt;
    }
    std::string genome_report;
    auto prepared = devo::experiment::prepare_experiment(*load.experiment, sets, *load.diagnostics,
                                                         genome_report);
    std::fputs(genome_report.c_str(), stderr);
    std::fputs(devo::render(*load.diagnostics).c_str(), stderr);
    if (!prepared) {
        const auto& all = load.diagnostics->all();
        auto bad_set = [](const devo::Diagnostic& d) { return d.code == "bad-set"; };
        if (std::any_of(all.begin(), all.end(), bad_set) &&
            std::all_of(all.begin(), all.end(), [&](const devo::Diagnostic& d) {
                return d.severity != devo::Severity::Error || bad_set(d);
            })) {
            status = exit_usage;
        }
        return std::nullopt;
    }
    std::string error;
    if (!devo::experiment::use_engine(*prepared, engine_names.at(engine), error)) {
        std::fputs(fmt::format("devo: {}: engine {}: {}\n", path, engine, error).c_str(), stderr);
        return std::nullopt;
    }
    return prepared;
}

int run_sim(const SimOptions& options) {
    int status = 0;
    auto prepared = load_prepared(options.experiment, options.sets, options.engine, status);
    if (!prepared) {
        return status;
    }
    std::uint64_t seed = options.seed ? static_cast<std::uint64_t>(*options.seed)
                                      : prepared->experiment.seeds.front();
    if (options.steps) {
        prepared->experiment.steps = *options.steps;
    }
    prepared->world.threads = options.threads;
    int colour_slot = -1;
    if (!options.colour_by.empty()) {
        std::string error;
        colour_slot = devo::experiment::colour_slot(*prepared, options.colour_by, error);
        if (colour_slot < 0) {
            std::fputs(fmt::format("devo: {}\n", error).c_str(), stderr);
            return exit_usage;
        }
    }
    // The outputs are opened before the run, so that an unwritable directory costs nothing.
    std::error_code ec;
    std::filesystem::create_directories(options.out, ec);
    std::string base = fmt::format("{}/{}-seed{}", options.out, prepared->experiment.name, seed);
    // Written under a ".part" name and renamed when complete: a run that fails, or cannot write
    // everything, leaves the last run's files of this name as they were.
    std::vector<std::string> names = {base + ".json", base + ".svg"};
    if (options.trace_every > 0) {
        names.push_back(base + ".trace.jsonl");
    }
    auto part = [](const std::string& name) { return name + ".part"; };
    auto discard = [&] {
        for (const std::string& name : names) {
            std::filesystem::remove(part(name), ec);
        }
    };
    std::ofstream json(part(names[0])), svg(part(names[1])), trace;
    if (options.trace_every > 0) {
        trace.open(part(names[2]));
    }
    if (ec || !json || !svg || (options.trace_every > 0 && !trace)) {
        std::fputs(fmt::format("devo: cannot write to {}: {}\n", options.out,
                               ec ? ec.message() : std::string(std::strerror(errno)))
                       .c_str(),
                   stderr);
        discard();
        return exit_genome_errors;
    }
    devo::experiment::RunObserver observer;
    observer.timed = true;
    if (options.trace_every > 0) {
        trace << devo::experiment::trace_header(*prepared, seed);
        observer.every = options.trace_every;
        observer.observe = [&](const devo::sim::World& w, std::int64_t step) {
            trace << devo::experiment::trace_line(*prepared, w, step);
        };
    }
    if (isatty(fileno(stderr)) != 0) { // a progress line on a terminal
        observer.progress = [&](std::int64_t step) {
            std::fputs(fmt::format("  step {} of {}\r", step, prepared->experiment.steps).c_str(),
                       stderr);
        };
    }
    std::unique_ptr<devo::sim::World> world;
    devo::experiment::RunResult run;
    try {
        run = devo::experiment::run_experiment(*prepared, seed, world, observer);
    } catch (const devo::experiment::PlacementError& error) {
        std::fputs(fmt::format("devo: {}\n", error.what()).c_str(), stderr);
        discard();
        return exit_genome_errors;
    }
    if (observer.progress) {
        std::fputs("\r\x1b[K", stderr); // clear the progress line
    }
    json << devo::experiment::summary_json(*prepared, *world, run);
    svg << devo::experiment::picture_svg(*prepared, *world, colour_slot);
    json.close();
    svg.close();
    trace.close();
    if (!json || !svg || (options.trace_every > 0 && !trace)) {
        std::fputs(fmt::format("devo: cannot write to {}\n", options.out).c_str(), stderr);
        discard();
        return exit_genome_errors;
    }
    for (const std::string& name : names) {
        std::filesystem::rename(part(name), name, ec);
        if (ec) {
            std::fputs(fmt::format("devo: cannot write {}: {}\n", name, ec.message()).c_str(),
                       stderr);
            discard();
            return exit_genome_errors;
        }
    }
    for (const auto& c : run.checks) {
        std::fputs(
            fmt::format("  {} {}: {}\n", c.passed ? "pass" : "FAIL", c.what, c.detail).c_str(),
            stdout);
    }
    std::fputs(
        fmt::format("{} seed {}: {} after {} steps ({:.2f} s){}; wrote {}.json{} and .svg\n",
                    prepared->experiment.name, seed, run.passed ? "passed" : "FAILED", run.steps,
                    run.seconds,
                    run.settled_at ? fmt::format(", settled at step {}", *run.settled_at) : "",
                    base, options.trace_every > 0 ? ", .trace.jsonl" : "")
            .c_str(),
        stdout);
    return 0; // the run happened; whether its expectations held is reported, `devo test` asserts
}

// devo test: every experiment over its seeds (or seeds 1..`seed_count`, when given, in place of
// every block's); a line per expectation block and a final tally.
int run_tests(const std::vector<std::string>& paths, const std::string& engine, int jobs,
              std::optional<std::int64_t> seed_count) {
    std::vector<std::string> files;
    for (const std::string& path : paths) {
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) {
            const std::size_t before = files.size();
            for (const auto& entry : std::filesystem::directory_iterator(path, ec)) {
                if (entry.path().extension() == ".experiment") {
                    files.push_back(entry.path().string());
                }
            }
            if (files.size() == before) {
                std::fputs(fmt::format("devo: {} holds no .experiment files{}\n",
                                       path == "." ? "the current directory" : path,
                                       path == "." ? "; name experiments or a directory of them, "
                                                     "e.g. devo test genomes/"
                                                   : "")
                               .c_str(),
                           stderr);
                return exit_usage;
            }
        } else {
            files.push_back(path);
        }
    }
    std::sort(files.begin(), files.end());
    int passed = 0, failed = 0;
    for (const std::string& file : files) {
        int status = 0;
        auto prepared = load_prepared(file, {}, engine, status);
        if (!prepared) {
            ++failed;
            std::fputs(fmt::format("FAIL {}: does not load\n", file).c_str(), stdout);
            continue;
        }
        if (seed_count) {
            devo::experiment::use_first_seeds(*prepared, *seed_count);
        }
        devo::experiment::TestRun run = devo::experiment::run_seeds(*prepared, jobs);
        // A seed that could not be placed fails every block it is in; the first is shown.
        if (!run.first_placement_error.empty()) {
            std::fputs(fmt::format("devo: {}\n", run.first_placement_error).c_str(), stderr);
        }
        for (const devo::experiment::BlockTally& block : run.blocks) {
            (block.ok() ? passed : failed) += 1;
            std::fputs((devo::experiment::describe_block(*prepared, block) + "\n").c_str(), stdout);
            std::fflush(stdout);
        }
    }
    std::fputs(fmt::format("{} passed, {} failed\n", passed, failed).c_str(), stdout);
    return failed == 0 && passed > 0 ? 0 : exit_genome_errors;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"devo: genome language, compiler and runtime for morphogenetic robot swarms"};
    app.require_subcommand(1);
    // The version, and the agent-core headers the generated-C++ engine would compile against.
    app.set_version_flag(
        "--version",
        fmt::format("devo {}\ngenerated-C++ engine: agent-core headers in {}/runtime/core",
                    DEVO_VERSION, devo::CppEngine::include_dir({})));

    CheckOptions check;
    CLI::App* check_command =
        app.add_subcommand("check", "Parse and check genome files; print diagnostics");
    check_command->add_option("files", check.files, "Genome files (.genome)")->required();
    check_command->add_flag("--werror", check.warnings_as_errors, "Treat warnings as errors");
    check_command->add_flag("-q,--quiet", check.quiet, "Print diagnostics only");

    BuildOptions build;
    CLI::App* build_command = app.add_subcommand("build", "Compile a genome");
    build_command->add_option("file", build.file, "Genome file (.genome)");
    build_command->add_option("-o,--output", build.output, "Image file (default: FILE.dvb)");
    build_command->add_option("--emit", build.emit, "Print a stage instead of writing an image")
        ->check(CLI::IsMember({"ast", "ir", "asm", "cpp"}));
    build_command
        ->add_option("--symbol", build.symbol,
                     "Prefix of the symbols of --emit=cpp (default devo_genome)")
        ->check(
            [](const std::string& name) {
                bool ok = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0]));
                for (char c : name) {
                    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
                }
                return ok ? std::string() : std::string("not a C identifier: ") + name;
            },
            "C identifier");
    build_command->add_flag("--stats", build.stats, "Print the genome's static bounds");
    std::vector<std::string> pass_names;
    for (const devo::PassInfo& info : devo::passes()) {
        pass_names.emplace_back(info.name);
    }
    build_command
        ->add_option("--dump-after", build.dump_after,
                     "Print the program after this pass and stop (repeatable; see --passes)")
        ->check(CLI::IsMember(pass_names));
    build_command->add_flag("--passes", build.list_passes, "List the pipeline's passes in order");
    build_command->add_option("--profile", build.profile, "Target whose limits the genome must fit")
        ->check(CLI::IsMember({devo::host_profile().name, devo::psiswarm::profile().name}));

    std::string image_path;
    CLI::App* disasm_command =
        app.add_subcommand("disasm", "List a bytecode image with the genome lines");
    disasm_command->add_option("image", image_path, "Image file (.dvb)")->required();
    CLI::App* verify_command = app.add_subcommand(
        "verify", "Run the bytecode verifier on an image; say why it is refused");
    verify_command->add_option("image", image_path, "Image file (.dvb)")->required();
    CLI::App* isa_command = app.add_subcommand("isa", "Print the instruction set table");

    SimOptions sim;
    CLI::App* sim_command = app.add_subcommand("sim", "Run one simulation of an experiment");
    sim_command->add_option("experiment", sim.experiment, "Experiment file (.experiment)")
        ->required();
    sim_command->add_option("--seed", sim.seed, "Seed (default: the experiment's first)")
        ->check(CLI::Range(std::int64_t{0}, std::int64_t{4294967295}));
    sim_command->add_option("--set", sim.sets, "Override a genome parameter: NAME=VALUE");
    sim_command
        ->add_option("--steps", sim.steps,
                     "Run at most N steps, in place of the experiment's (its overseer may still "
                     "end the run sooner)")
        ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000000}));
    sim_command->add_option("--out", sim.out, "Output directory (JSON summary, trace, SVG picture)")
        ->check(CLI::Validator(
            [](const std::string& dir) { return dir.empty() ? "an empty directory name" : ""; },
            "DIR"));
    sim_command
        ->add_option("--trace-every", sim.trace_every,
                     "Steps between trace lines (0: no trace file); default 10")
        ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40));
    sim_command->add_option("--colour-by", sim.colour_by,
                            "Colour the picture's robots by this state (enum, bool, or int of "
                            "at most 10 values) rather than by role");
    const std::string engine_help =
        "Engine: vm (bytecode, the default) or cpp (generated C++, compiled once and cached)";
    sim_command->add_option("--engine", sim.engine, engine_help)
        ->check(CLI::IsMember({"vm", "cpp"}));
    sim_command
        ->add_option("--threads", sim.threads,
                     "Threads of each step's sense and genome stages (default 1); the run is "
                     "the same on any number")
        ->check(CLI::Range(1, 256));

    std::vector<std::string> test_paths;
    CLI::App* test_command =
        app.add_subcommand("test", "Run experiments' expectations over their seeds");
    test_command->add_option(
        "paths", test_paths,
        "Experiment files or directories of them (default: the current directory)");
    std::string test_engine = "vm";
    test_command->add_option("--engine", test_engine, engine_help)
        ->check(CLI::IsMember({"vm", "cpp"}));
    int test_jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    test_command
        ->add_option("-j,--jobs", test_jobs,
                     "Seeds run in parallel (default: the machine's cores); results do not "
                     "depend on it")
        ->check(CLI::Range(1, 256));
    std::optional<std::int64_t> test_seeds;
    test_command
        ->add_option("--seeds", test_seeds,
                     "Run seeds 1..N in place of every expectation block's seeds (the blocks' "
                     "shares apply to N)")
        ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000}));

    // A first word that is no subcommand (CLI11 would only say that one is required).
    if (argc > 1 && argv[1][0] != '-') {
        std::vector<std::string> names;
        for (const CLI::App* sub : app.get_subcommands({})) {
            names.push_back(sub->get_name());
        }
        if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
            std::fputs(fmt::format("devo: unknown command '{}'{}\nRun 'devo --help' for usage.\n",
                                   argv[1],
                                   devo::did_you_mean_or_list(argv[1], names, "the commands are",
                                                              "there are none"))
                           .c_str(),
                       stderr);
            return exit_usage;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fputs(fmt::format("devo: {}\nRun 'devo --help' for usage.\n", e.what()).c_str(),
                   stderr);
        return exit_usage;
    }

    if (check_command->parsed()) {
        return run_check(check);
    }
    if (build_command->parsed()) {
        return run_build(build);
    }
    if (sim_command->parsed()) {
        return run_sim(sim);
    }
    if (test_command->parsed()) {
        return run_tests(test_paths.empty() ? std::vector<std::string>{"."} : test_paths,
                         test_engine, test_jobs, test_seeds);
    }
    if (isa_command->parsed()) {
        std::fputs(fmt::format("{:<4} {:<16} {:<7} {:>4} {:>6}  {:<16} {}\n", "byte", "opcode",
                               "format", "pops", "pushes", "operands", "meaning")
                       .c_str(),
                   stdout);
        for (int op = 0; op < devo::isa::opcode_count; ++op) {
            const auto& info = devo::isa::opcode_table[op];
            std::string pops = info.pops < 0 ? "n" : std::to_string(info.pops);
            std::fputs(fmt::format("{:<4} {:<16} {:<7} {:>4} {:>6}  {:<16} {}\n",
                                   devo::isa::opcode_bytes[op], devo::isa::opcode_names[op],
                                   devo::isa::format_name(info.format), pops, info.pushes,
                                   devo::isa::kind_name(info.operands),
                                   devo::isa::opcode_meanings[op])
                           .c_str(),
                       stdout);
        }
        return 0;
    }
    if (disasm_command->parsed() || verify_command->parsed()) {
        return run_image_command(image_path, disasm_command->parsed());
    }
    return exit_usage;
}
