// The devo command line: one subcommand per job (check now; build, sim and test to come).
#include "compiler/front_end.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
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
    return exit_usage;
}
