// The front end in one call: read a genome file, parse it, check it, collect diagnostics.
#include "compiler/front_end.h"

#include "compiler/parse.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace devo {

std::unique_ptr<SourceFile> read_source(const std::string& path, std::string& error,
                                        const char* kind) {
    std::error_code ec;
    auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
        error = "no such file";
        return nullptr;
    }
    if (std::filesystem::is_directory(status)) {
        error = fmt::format("is a directory, not {} file", kind);
        return nullptr;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = fmt::format("cannot open: {}", std::strerror(errno));
        return nullptr;
    }
    std::string text;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_source_bytes) {
            error = fmt::format("larger than {} MB; not {}", max_source_bytes >> 20, kind);
            return nullptr;
        }
    }
    if (in.bad()) {
        error = fmt::format("cannot read: {}", std::strerror(errno));
        return nullptr;
    }
    return std::make_unique<SourceFile>(path, std::move(text));
}

namespace {

FrontEndResult run(std::unique_ptr<SourceFile> source) {
    FrontEndResult result;
    result.source = std::move(source);
    result.diagnostics = std::make_unique<Diagnostics>(*result.source);
    result.genome = parse_genome(*result.source, *result.diagnostics);
    if (result.genome) {
        result.checked = check_genome(*result.genome, *result.diagnostics);
    }
    return result;
}

} // namespace

FrontEndResult check_text(std::string name, std::string text) {
    return run(std::make_unique<SourceFile>(std::move(name), std::move(text)));
}

FrontEndResult check_file(const std::string& path) {
    std::string error;
    auto source = read_source(path, error);
    if (!source) {
        FrontEndResult result;
        result.source = std::make_unique<SourceFile>(path, "");
        result.diagnostics = std::make_unique<Diagnostics>(*result.source);
        result.diagnostics->error({}, "unreadable-file", "{}", error);
        return result;
    }
    return run(std::move(source));
}

} // namespace devo
