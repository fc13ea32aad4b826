#include "command_line.h"

#include <cmath>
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
        ("seed", po::value<std::uint64_t>(&run_.seed)->default_value(defaults.seed),              //
         "seed of the random initial perturbation")                                               //
        ("output,o", po::value<std::string>(&run_.output)->default_value(defaults.output),        //
         "output folder")                                                                         //
        ("print-every", po::value<int>(&run_.print_every)->default_value(defaults.print_every),  //
         "print diagnostics every N steps");
}

bool CommandLine::parse(int argc, char *argv[])
{
    try
    {
        po::store(po::parse_command_line(argc, argv, options_), values_);
        if (values_.count("help"))
        {
            std::cout << options_ << "\n";
            return false;
        }
        po::notify(values_);
    }
    catch (const po::error &e)
    {
        throw InputError(std::string(e.what()) + " (see --help)");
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
        return 2;
    }
    catch (const std::exception &error)
    {
        std::cerr << other_prefix << ": " << error.what() << "\n";
    }
    catch (...)
    {
        std::cerr << other_prefix << ": unknown exception\n";
    }
    return 3;
}
} // namespace bodyfit
