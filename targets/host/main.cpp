// The devo command line: one subcommand per job (check now; build, sim and test to come).
#include "compiler/bytecode.h"
#include "compiler/front_end.h"
#include "compiler/lower.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>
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
        devo::FrontEndResult result = devo::check_file(file);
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

struct BuildOptions {
    std::string file;
    std::string output;
    std::string emit;
};

int run_build(const BuildOptions& options) {
    devo::FrontEndResult result = devo::check_file(options.file);
    std::fputs(devo::render(*result.diagnostics).c_str(), stderr);
    if (!result.ok()) {
        return exit_genome_errors;
    }
    devo::ir::Module module =
        devo::lower_genome(*result.genome, result.checked, result.source->text());
    if (options.emit == "ir") {
        std::fputs(devo::ir::dump(module).c_str(), stdout);
        return 0;
    }
    std::vector<std::uint8_t> image = devo::encode_image(module);
    auto program = std::make_unique<devo::core::Program>();
    devo::core::VerifyError error =
        devo::core::load_program(image.data(), static_cast<std::uint32_t>(image.size()), *program);
    if (!error.ok()) {
        std::fputs(fmt::format("devo: internal error: the compiler produced an image the verifier "
                               "refuses: {} (function {}, offset {})\n",
                               error.reason, error.function, error.offset)
                       .c_str(),
                   stderr);
        return exit_genome_errors;
    }
    if (options.emit == "asm") {
        std::fputs(devo::disassemble(*program).c_str(), stdout);
        return 0;
    }
    std::fputs(fmt::format("devo: --emit={} is not available yet\n", options.emit).c_str(), stderr);
    return exit_usage;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"devo: genome language, compiler and runtime for morphogenetic robot swarms"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "devo 0.1.0");

    CheckOptions check;
    CLI::App* check_command =
        app.add_subcommand("check", "Parse and check genome files; print diagnostics");
    check_command->add_option("files", check.files, "Genome files (.genome)")->required();
    check_command->add_flag("--werror", check.warnings_as_errors, "Treat warnings as errors");
    check_command->add_flag("-q,--quiet", check.quiet, "Print diagnostics only");

    BuildOptions build;
    CLI::App* build_command = app.add_subcommand("build", "Compile a genome");
    build_command->add_option("file", build.file, "Genome file (.genome)")->required();
    build_command->add_option("--emit", build.emit, "Print a stage instead of writing an image")
        ->check(CLI::IsMember({"ast", "ir", "asm"}));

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
    return exit_usage;
}
