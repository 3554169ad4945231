// Replays fuzz corpora through a fuzz target without libFuzzer (any compiler): each file given,
// or each file in each directory given, is one input. The default test suite runs it over the
// kept corpora (seconds), so a fixed crash stays fixed.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

int main(int argc, char **argv)
{
    namespace fs = std::filesystem;
    std::size_t inputs = 0;
    for (int a = 1; a < argc; ++a)
    {
        std::vector<fs::path> files;
        if (fs::is_directory(argv[a]))
        {
            for (const auto &entry : fs::directory_iterator(argv[a]))
                if (entry.is_regular_file())
                    files.push_back(entry.path());
        }
        else
            files.emplace_back(argv[a]);
        for (const fs::path &file : files)
        {
            std::ifstream in(file, std::ios::binary);
            const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
            ++inputs;
        }
    }
    std::printf("replayed %zu inputs\n", inputs);
    return inputs > 0 ? 0 : 1;
}
