// The compiler's one pipeline: a genome's source through its named passes to a verified program.
// Every caller (the command line, experiments, tests, benchmarks) compiles through here.
#pragma once

#include "compiler/ast.h"
#include "compiler/check.h"
#include "compiler/ir.h"
#include "runtime/core/program.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace devo {

// The passes, in the order they run.
enum class Pass : std::uint8_t {
    Parse,            // source -> AST (ANTLR4), syntax errors as diagnostics
    Check,            // names, types, limits: the checked AST
    Lower,            // checked AST -> genome IR
    FuseInstructions, // IR: superinstructions for the commonest pairs
    ThreadJumps,      // IR: jumps to jumps go straight to where they lead
    FuseCompareJumps, // IR: compare-with-a-constant and branch in one instruction
    Encode,           // IR -> bytecode image
    Verify,           // image -> loaded program, refused unless the verifier accepts it
};

struct PassInfo {
    Pass pass;
    const char* name; // as --dump-after names it
    const char* does; // one line, for `devo build --passes`
};

// Every pass in order.
std::span<const PassInfo> passes();
// The pass called `name`, or nullptr.
const PassInfo* find_pass(std::string_view name);

// What compiling a genome made. The front end's part (parse, check) is all `devo check` needs.
struct CompiledGenome {
    std::unique_ptr<SourceFile> source; // owned here: diagnostics point into it
    std::unique_ptr<Diagnostics> diagnostics;
    std::optional<ast::Genome> genome;      // after Parse (and Check, which annotates it)
    CheckedGenome checked;                  // after Check
    ir::Module module;                      // after Lower, then rewritten by each IR pass
    std::vector<std::uint8_t> image;        // after Encode
    std::unique_ptr<core::Program> program; // after Verify: the image, loaded and verified
    std::optional<Pass> last;               // the last pass that ran
    // No errors in the passes that ran.
    bool ok() const { return genome && !diagnostics->has_errors(); }
    // Every pass ran without errors: `program` is verified and ready to run.
    bool complete() const { return ok() && program != nullptr; }
};

struct PipelineOptions {
    Pass stop_after = Pass::Verify;
    // Called after each pass that ran (the program as that pass left it).
    std::function<void(Pass, const CompiledGenome&)> after_pass;
};

// Runs the passes in order on `source`, stopping after `stop_after` or at the first pass that
// reports an error (in `diagnostics`).
CompiledGenome compile(std::unique_ptr<SourceFile> source, const PipelineOptions& options = {});
// Reads and compiles the genome file at `path`; an unreadable file is a diagnostic.
CompiledGenome compile_file(const std::string& path, const PipelineOptions& options = {});
// Compiles text already in memory, named `name` in diagnostics.
CompiledGenome compile_text(std::string name, std::string text,
                            const PipelineOptions& options = {});

// The front end alone (Parse, Check): what `devo check` runs.
CompiledGenome check_file(const std::string& path);
CompiledGenome check_text(std::string name, std::string text);

// The program as `pass` left it, as text: the AST, the IR, the image's bytes or the listing.
std::string dump_after(Pass pass, const CompiledGenome& compiled);

} // namespace devo
