#include "command_line.h"

#include "option_error_message.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <new>
#include <iostream>

namespace bodyfit
{
namespace po = boost::program_options;

CommandLine::CommandLine(const std::string &program_description, const RunOptions &defaults)
    : options_(program_description + "\n\nOptions"), run_(defaults)
{
    options_.add_options()                                                                        //
        ("help,h", "print this help and exit")                                                    //
        ("resolution,r", po::value<int>(&run_.resolution)->default_value(defaults.resolution),    //
         "resolution: cells across the case's characteristic length")                             //
        ("steps,n", po::value<int>(&run_.steps)->default_value(defaults.steps),                   //
         "relaxation steps at most")                                                              //
        ("tolerance", po::value<double>(&run_.tolerance)->default_value(defaults.tolerance),      //
         "stop once the mean interior consistency residual |sum V grad W| dx is below this (0: off)") //
        ("threads,t", po::value<int>(&run_.threads)->default_value(defaults.threads),             //
         "worker threads (0: all cores)")                                                         //
        ("seed", po::value<std::string>(&seed_text_)->default_value(std::to_string(defaults.seed)), //
         "seed of the random initial perturbation (a whole number >= 0)")                        //
        ("output,o", po::value<std::string>(&run_.output)->default_value(defaults.output),        //
         "output folder")                                                                         //
        ("print-every", po::value<int>(&run_.print_every)->default_value(defaults.print_every),  //
         "print diagnostics every N steps");
}

bool CommandLine::parse(int argc, char *argv[])
{
    try
    {
        // No positional options: a stray word is an error, not silently ignored.
        po::store(po::command_line_parser(argc, argv).options(options_).positional({}).run(), values_);
        if (values_.count("help"))
        {
            std::cout << options_ << "\n";
            return false;
        }
        po::notify(values_);
    }
    catch (const po::error &e)
    {
        throw InputError(optionErrorMessage(e) + " (see --help)");
    }
    if (run_.resolution < 1 || run_.resolution > 100000)
        throw InputError("--resolution must be between 1 and 100000, got " + std::to_string(run_.resolution));
    if (run_.steps < 0)
        throw InputError("--steps must not be negative, got " + std::to_string(run_.steps));
    if (!(run_.tolerance >= 0.0) || !std::isfinite(run_.tolerance))
        throw InputError("--tolerance must be a finite number >= 0");
    if (run_.threads < 0)
        throw InputError("--threads must be 0 (all cores) or positive, got " + std::to_string(run_.threads));
    if (run_.print_every < 1)
        throw InputError("--print-every must be at least 1");
    if (run_.output.empty())
        throw InputError("--output must name a folder");
    errno = 0;
    char *end = nullptr;
    const unsigned long long seed = std::strtoull(seed_text_.c_str(), &end, 10);
    if (seed_text_.empty() || seed_text_.find_first_not_of("0123456789") != std::string::npos || *end != '\0' || errno == ERANGE)
        throw InputError("--seed must be a whole number >= 0 (below 2^64), got '" + seed_text_ + "'");
    run_.seed = seed;
    return true;
}

int exitStatusOfCurrentException(const std::string &other_prefix)
{
    try
    {
        throw;
    }
    catch (const InputError &error)
    {
        std::cerr << "error: " << error.what() << "\n";
        return exit_status::bad_input;
    }
    catch (const NumericalBreakdown &breakdown)
    {
        std::cerr << "breakdown: " << breakdown.what() << "\n";
        return exit_status::breakdown;
    }
    catch (const RunInterrupted &interrupted)
    {
        std::cerr << "interrupted: " << interrupted.what() << "\n";
        return 128 + interrupted.signalNumber();
    }
    catch (const std::bad_alloc &)
    {
        std::cerr << "error: out of memory: the run needs more than this machine has; take a coarser resolution\n";
        return exit_status::bad_input;
    }
    catch (const std::exception &error)
    {
        std::cerr << other_prefix << ": " << error.what() << "\n";
    }
    catch (...)
    {
        std::cerr << other_prefix << ": unknown exception\n";
    }
    return exit_status::internal_error;
}
} // namespace bodyfit
