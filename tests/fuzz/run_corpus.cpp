// Runs every file of the given corpus directories through the fuzz target, as a regular test.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    std::size_t inputs = 0;
    for (int i = 1; i < argc; ++i) {
        std::error_code ec;
        std::filesystem::recursive_directory_iterator it(argv[i], ec);
        if (ec) {
            std::fprintf(stderr, "run_corpus: cannot read %s: %s\n", argv[i], ec.message().c_str());
            return 2;
        }
        for (const auto& entry : it) {
            if (!entry.is_regular_file()) {
                continue;
            }
            std::ifstream in(entry.path(), std::ios::binary);
            std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
            ++inputs;
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                   bytes.size());
        }
    }
    std::printf("run_corpus: %zu inputs ran without a crash\n", inputs);
    return inputs == 0 ? 1 : 0;
}
