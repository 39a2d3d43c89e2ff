// libFuzzer target: any bytes through the whole front end (screen, lex, parse, check, render).
#include "compiler/pipeline.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    devo::CompiledGenome result = devo::check_text("fuzz.genome", std::move(text));
    std::string rendered = devo::render(*result.diagnostics);
    if (!result.ok() && rendered.find("error:") == std::string::npos) {
        __builtin_trap(); // a refused genome must always say why
    }
    return 0;
}
