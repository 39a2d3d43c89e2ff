// The compiler's one pipeline: every pass in order, each dumpable (devo build --dump-after).
#include "compiler/pipeline.h"

#include "compiler/ast_dump.h"
#include "compiler/bytecode.h"
#include "compiler/lower.h"
#include "compiler/parse.h"

#include <fmt/format.h>

#include <array>

namespace devo {

namespace {

constexpr std::array<PassInfo, 8> pass_table = {{
    {Pass::Parse, "parse", "source -> AST: the ANTLR4 parser, syntax errors as diagnostics"},
    {Pass::Check, "check", "names, types and limits checked; the AST annotated"},
    {Pass::Lower, "lower", "checked AST -> genome IR: slot layout, tables, code per entry"},
    {Pass::FuseInstructions, "fuse-instructions",
     "IR: the commonest pairs as one superinstruction each, NOT before a jump flipped"},
    {Pass::ThreadJumps, "thread-jumps", "IR: a jump to a jump goes straight to where it leads"},
    {Pass::FuseCompareJumps, "fuse-compare-jumps",
     "IR: compare with a small constant and branch, in one instruction"},
    {Pass::Encode, "encode", "IR -> bytecode image"},
    {Pass::Verify, "verify", "the image loaded and verified: the program the engines run"},
}};

// Runs an IR rewrite on every function of the module.
void each_function(ir::Module& module, void (*rewrite)(ir::Function&)) {
    for (ir::Function& function : module.functions) {
        rewrite(function);
    }
}

// Runs one pass on `c`; false if it reported an error.
bool run_pass(Pass pass, CompiledGenome& c) {
    switch (pass) {
    case Pass::Parse:
        c.genome = parse_genome(*c.source, *c.diagnostics);
        return c.genome.has_value();
    case Pass::Check:
        c.checked = check_genome(*c.genome, *c.diagnostics);
        return !c.diagnostics->has_errors();
    case Pass::Lower:
        c.module = lower_genome(*c.genome, c.checked, c.source->text());
        return true;
    case Pass::FuseInstructions:
        each_function(c.module, ir::fuse_instructions);
        return true;
    case Pass::ThreadJumps:
        each_function(c.module, ir::thread_jumps);
        return true;
    case Pass::FuseCompareJumps:
        each_function(c.module, ir::fuse_compare_jumps);
        return true;
    case Pass::Encode:
        c.image = encode_image(c.module);
        return true;
    case Pass::Verify: {
        auto program = std::make_unique<core::Program>();
        core::VerifyError error = core::load_program(
            c.image.data(), static_cast<std::uint32_t>(c.image.size()), *program);
        if (!error.ok()) { // the compiler's own bug: say so, with the verifier's words
            c.diagnostics->error({}, "internal",
                                 "the compiler produced an image the verifier refuses: {} "
                                 "(function {}, byte {})",
                                 error.reason, error.function, error.offset);
            return false;
        }
        c.program = std::move(program);
        return true;
    }
    }
    return false;
}

// The image as rows of 16 hex bytes, each row led by its offset.
std::string hex_rows(const std::vector<std::uint8_t>& image) {
    std::string out;
    for (std::size_t row = 0; row < image.size(); row += 16) {
        out += fmt::format("{:06x}:", row);
        for (std::size_t i = row; i < std::min(row + 16, image.size()); ++i) {
            out += fmt::format(" {:02x}", image[i]);
        }
        out += '\n';
    }
    return out;
}

} // namespace

std::span<const PassInfo> passes() {
    return pass_table;
}

const PassInfo* find_pass(std::string_view name) {
    for (const PassInfo& info : pass_table) {
        if (name == info.name) {
            return &info;
        }
    }
    return nullptr;
}

CompiledGenome compile(std::unique_ptr<SourceFile> source, const PipelineOptions& options) {
    CompiledGenome c;
    c.source = std::move(source);
    c.diagnostics = std::make_unique<Diagnostics>(*c.source);
    for (const PassInfo& info : pass_table) {
        if (!run_pass(info.pass, c)) {
            break;
        }
        c.last = info.pass;
        if (options.after_pass) {
            options.after_pass(info.pass, c);
        }
        if (info.pass == options.stop_after) {
            break;
        }
    }
    return c;
}

CompiledGenome compile_text(std::string name, std::string text, const PipelineOptions& options) {
    return compile(std::make_unique<SourceFile>(std::move(name), std::move(text)), options);
}

CompiledGenome compile_file(const std::string& path, const PipelineOptions& options) {
    std::string error;
    std::unique_ptr<SourceFile> source = read_source(path, error);
    if (!source) {
        CompiledGenome c;
        c.source = std::make_unique<SourceFile>(path, "");
        c.diagnostics = std::make_unique<Diagnostics>(*c.source);
        c.diagnostics->error({}, "unreadable-file", "{}", error);
        return c;
    }
    return compile(std::move(source), options);
}

CompiledGenome check_file(const std::string& path) {
    PipelineOptions front_end;
    front_end.stop_after = Pass::Check;
    return compile_file(path, front_end);
}

CompiledGenome check_text(std::string name, std::string text) {
    PipelineOptions front_end;
    front_end.stop_after = Pass::Check;
    return compile_text(std::move(name), std::move(text), front_end);
}

std::string dump_after(Pass pass, const CompiledGenome& c) {
    switch (pass) {
    case Pass::Parse:
    case Pass::Check:
        return dump_ast(*c.genome);
    case Pass::Lower:
    case Pass::FuseInstructions:
    case Pass::ThreadJumps:
    case Pass::FuseCompareJumps:
        return ir::dump(c.module);
    case Pass::Encode:
        return hex_rows(c.image);
    case Pass::Verify:
        return disassemble(*c.program);
    }
    return {};
}

} // namespace devo
