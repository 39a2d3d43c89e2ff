// libFuzzer target: any bytes through the experiment loader (YAML, then every check). A refused
// file must say why, with an error; an accepted one must be an experiment the simulator can
// take (a genome named, robots to place, steps and seeds).
#include "experiment/experiment.h"
#include "support/diagnostics.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    devo::SourceFile source("fuzz.experiment",
                            std::string(reinterpret_cast<const char*>(data), size));
    devo::Diagnostics diagnostics(source);
    std::optional<devo::experiment::Experiment> experiment =
        devo::experiment::load_experiment(source, diagnostics);
    std::string rendered = devo::render(diagnostics);
    if (!experiment && rendered.find("error:") == std::string::npos) {
        __builtin_trap(); // a refused experiment must always say why
    }
    if (experiment && (experiment->genome.empty() || experiment->robot_count() <= 0 ||
                       experiment->seeds.empty() || experiment->steps < 0)) {
        __builtin_trap(); // accepted, but nothing the simulator could run
    }
    return 0;
}
