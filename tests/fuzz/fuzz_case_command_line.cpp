// A fluid case's command line (the OWSC's: the shared fluid options and the case's own) through
// OwscCommandLine::check, which touches no file: the input is split at NUL bytes into argv[1..].
#include "bodyfit_error.h"
#include "fuzz_input_file.h"
#include "owsc_case.h"

#include <iostream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    std::vector<std::string> words = bodyfit_fuzz::commandLineWords("test_owsc", data, size);
    std::vector<char *> argv;
    for (auto &word : words)
        argv.push_back(word.data());
    argv.push_back(nullptr);
    std::cout.setstate(std::ios::failbit); // --help's text
    try
    {
        bodyfit::owsc::OwscCommandLine command_line("fuzz_owsc", 4, 13.0, "calibrated");
        command_line.check(static_cast<int>(words.size()), argv.data());
    }
    catch (const bodyfit::InputError &)
    {
    }
    std::cout.clear();
    return 0;
}
