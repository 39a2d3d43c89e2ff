// Test and benchmark support: the files of a kind in a directory, as the parameterised tests list
// them (sorted, so test names and order do not depend on the file system).
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace devo::testing {

// The stems of the files in `dir` whose extension is `extension` (with its dot), sorted.
inline std::vector<std::string> file_stems(const std::filesystem::path& dir,
                                           const std::string& extension) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() == extension) {
            names.push_back(entry.path().stem().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

// Every genome the engine tests run: the shipped ones (`genomes/`) and those written for the
// instructions the shipped ones do not use (`tests/core/genomes/`), under `source_dir`, sorted.
inline std::vector<std::filesystem::path> test_genome_files(const std::string& source_dir) {
    std::vector<std::filesystem::path> paths;
    for (const char* folder : {"/genomes", "/tests/core/genomes"}) {
        for (const auto& entry : std::filesystem::directory_iterator(source_dir + folder)) {
            if (entry.path().extension() == ".genome") {
                paths.push_back(entry.path());
            }
        }
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

} // namespace devo::testing
