// The command line every asset generator shares: PROGRAM OUTPUT [--option value]... [--help].
// Each make_*_stl.cpp declares its named options on a GeneratorArguments and hands the mesh
// writing to runGenerator, so parsing, messages and exit codes are the same in all of them.
#pragma once

#include "bodyfit_error.h"

#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace bodyfit::generators
{
class GeneratorArguments
{
  public:
    GeneratorArguments(std::string program, std::string usage)
        : program_(std::move(program)), usage_(std::move(usage))
    {
    }

    // An option writes into the caller's variable, so the variable's initial value is the
    // default and the caller reads the parsed value straight from it.
    void option(const std::string &name, int &value) { options_.push_back({name, &value, nullptr}); }
    void option(const std::string &name, double &value) { options_.push_back({name, nullptr, &value}); }

    // Parses argv into the declared options and the single OUTPUT path. Returns false when
    // --help was asked for (the usage is then printed and nothing should be written); throws
    // InputError for anything it cannot accept, in the order the arguments come.
    bool parse(int argc, char **argv)
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string argument = argv[i];
            if (argument == "--help" || argument == "-h")
            {
                std::cout << usage_;
                return false;
            }
            if (const Option *declared = find(argument))
            {
                if (i + 1 >= argc)
                    throw InputError(argument + " needs a value");
                const std::string text = argv[++i];
                if (declared->whole)
                    *declared->whole = parseWhole(argument, text);
                else
                    *declared->real = parseReal(argument, text);
            }
            else if (argument.rfind("--", 0) == 0)
                throw InputError("unknown option '" + argument + "'");
            else if (output_path_.empty())
                output_path_ = argument;
            else
                throw InputError("only one OUTPUT file may be given, got '" + output_path_ + "' and '" + argument +
                                 "'");
        }
        if (output_path_.empty())
            throw InputError("no OUTPUT file given");
        return true;
    }

    const std::string &outputPath() const { return output_path_; }
    const std::string &program() const { return program_; }
    const std::string &usage() const { return usage_; }

  private:
    struct Option
    {
        std::string name;
        int *whole;   // exactly one of these two is set
        double *real;
    };

    const Option *find(const std::string &name) const
    {
        for (const Option &option : options_)
            if (option.name == name)
                return &option;
        return nullptr;
    }

    // The whole text must be the number: "12x" or "1.5" for a count is an error, not 12 or 1.
    static int parseWhole(const std::string &option, const std::string &text)
    {
        std::size_t used = 0;
        int value = 0;
        try
        {
            value = std::stoi(text, &used);
        }
        catch (const std::exception &)
        {
            used = 0;
        }
        if (used != text.size() || text.empty())
            throw InputError(option + " needs a whole number, got '" + text + "'");
        return value;
    }

    static double parseReal(const std::string &option, const std::string &text)
    {
        std::size_t used = 0;
        double value = 0.0;
        try
        {
            value = std::stod(text, &used);
        }
        catch (const std::exception &)
        {
            used = 0;
        }
        if (used != text.size() || text.empty())
            throw InputError(option + " needs a number, got '" + text + "'");
        return value;
    }

    std::string program_;
    std::string usage_;
    std::vector<Option> options_;
    std::string output_path_;
};

// The whole of a generator's main after its options are declared: parses the command line, then
// calls generate with the OUTPUT path. Bad input, from the arguments or from the mesh builder, is
// reported as "<program>: <message>" followed by the usage, and gives EXIT_FAILURE.
inline int runGenerator(GeneratorArguments &arguments, int argc, char **argv,
                        const std::function<void(const std::string &output_path)> &generate)
{
    try
    {
        if (arguments.parse(argc, argv))
            generate(arguments.outputPath());
        return EXIT_SUCCESS;
    }
    catch (const InputError &error)
    {
        std::cerr << arguments.program() << ": " << error.what() << "\n" << arguments.usage();
        return EXIT_FAILURE;
    }
}
} // namespace bodyfit::generators
