// The bodyfit command's arguments through parseCommandLine: the input is split at NUL bytes into
// argv[1..] (argv[0] is "bodyfit"), so seeds are command lines with NULs between the words.
// Only the parsing runs; a command that parses is not executed.
#include "bodyfit_error.h"
#include "fuzz_input_file.h"
#include "cli_options.h"

#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    std::vector<std::string> words = bodyfit_fuzz::commandLineWords("bodyfit", data, size);
    std::vector<const char *> argv;
    for (const auto &word : words)
        argv.push_back(word.c_str());
    argv.push_back(nullptr);
    try
    {
        bodyfit_cli::parseCommandLine(static_cast<int>(words.size()), argv.data());
    }
    catch (const bodyfit::InputError &)
    {
    }
    return 0;
}
