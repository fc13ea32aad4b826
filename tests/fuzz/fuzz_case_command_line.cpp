// A fluid case's command line (the OWSC's: the shared fluid options and the case's own) through
// OwscCommandLine::check, which touches no file: the input is split at NUL bytes into argv[1..].
#include "bodyfit_error.h"
#include "owsc_case.h"

#include <iostream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    std::vector<std::string> words{"test_owsc"};
    words.emplace_back();
    for (std::size_t i = 0; i < size; ++i)
    {
        if (data[i] == 0)
            words.emplace_back();
        else
            words.back() += static_cast<char>(data[i]);
    }
    if (size == 0)
        words.pop_back();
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
