#include "fuzz_input_file.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace bodyfit_fuzz
{
namespace
{
char removed_at_exit[4096] = {}; // a plain array, so that it outlives every static destructor

std::filesystem::path scratchFolder()
{
    static const std::filesystem::path folder = [] {
        std::error_code error;
        const std::filesystem::path shm("/dev/shm");
        const std::filesystem::path base =
            std::filesystem::is_directory(shm, error) ? shm : std::filesystem::temp_directory_path();
        const auto path = base / ("bodyfit_fuzz_" + std::to_string(::getpid()));
        std::filesystem::create_directories(path);
        // Removed at exit, so that fuzzing leaves nothing behind in /dev/shm.
        std::snprintf(removed_at_exit, sizeof(removed_at_exit), "%s", path.c_str());
        std::atexit([] { std::error_code ignored; std::filesystem::remove_all(removed_at_exit, ignored); });
        return path;
    }();
    return folder;
}
} // namespace

std::string writeInputFile(const std::uint8_t *data, std::size_t size, const std::string &extension)
{
    const std::string path = (scratchFolder() / ("input" + extension)).string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out)
    {
        std::fprintf(stderr, "fuzz target: cannot write the input to %s\n", path.c_str());
        std::abort();
    }
    return path;
}
std::vector<std::string> commandLineWords(const std::string &program, const std::uint8_t *data, std::size_t size)
{
    std::vector<std::string> words{program};
    if (size == 0)
        return words;
    words.emplace_back();
    for (std::size_t i = 0; i < size; ++i)
    {
        if (data[i] == 0)
            words.emplace_back();
        else
            words.back() += static_cast<char>(data[i]);
    }
    return words;
}
} // namespace bodyfit_fuzz
