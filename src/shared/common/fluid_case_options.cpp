#include "fluid_case_options.h"
#include "stop_request.h"

#include <cmath>
#include <sstream>

namespace bodyfit
{
namespace po = boost::program_options;

namespace
{
RunOptions runDefaults(int resolution, const std::string &output)
{
    RunOptions defaults;
    defaults.resolution = resolution;
    defaults.output = output;
    return defaults;
}
} // namespace

FluidCaseCommandLine::FluidCaseCommandLine(const std::string &program_description, int resolution,
                                           const std::string &output, double end_time, const std::string &time_unit,
                                           double sample)
    : CommandLine(program_description, runDefaults(resolution, output))
{
    fluid_.end_time = end_time, fluid_.sample = sample;
    addOptions()                                                                                           //
        ("check", po::bool_switch(&fluid_.check), "exit 1 unless the results meet the case's bounds")     //
        ("dry-run", po::bool_switch(&fluid_.dry_run), "print particle counts, memory and estimated steps, then exit") //
        ("end-time", po::value<double>(&fluid_.end_time)->default_value(fluid_.end_time), ("end time, in " + time_unit).c_str()) //
        ("sample", po::value<double>(&fluid_.sample)->default_value(fluid_.sample), ("output interval, in " + time_unit).c_str());
}

bool FluidCaseCommandLine::check(int argc, char *argv[])
{
    if (!CommandLine::parse(argc, argv))
        return false;
    requireValidFluidCaseOptions(fluid_);
    checkCaseOptions();
    return true;
}

bool FluidCaseCommandLine::parse(int argc, char *argv[])
{
    if (!check(argc, argv))
        return false;
    if (!fluid_.dry_run)
        lock_ = std::make_unique<OutputFolderLock>(options().output);
    stopOnSignal();
    return true;
}

void requireValidFluidCaseOptions(const FluidCaseOptions &options)
{
    std::ostringstream message;
    message.precision(6);
    if (!(options.end_time > 0.0) || !std::isfinite(options.end_time))
        message << "--end-time must be positive and finite, got " << options.end_time;
    else if (!(options.sample > 0.0) || !(options.sample <= options.end_time))
        message << "--sample must lie in (0, --end-time], got " << options.sample;
    else if (options.end_time / options.sample > FluidCaseOptions::max_samples)
        message << "--sample is too small: --end-time / --sample gives " << options.end_time / options.sample
                << " samples, more than " << FluidCaseOptions::max_samples;
    if (!message.str().empty())
        throw InputError(message.str());
}

std::vector<double> sampleTimes(const FluidCaseOptions &options)
{
    requireValidFluidCaseOptions(options);
    const long samples = std::lround(std::floor(options.end_time / options.sample + 1e-9));
    std::vector<double> times;
    for (long k = 0; k <= samples; ++k)
        times.push_back(std::min(k * options.sample, options.end_time));
    if (times.back() < options.end_time * (1.0 - 1e-12))
        times.push_back(options.end_time);
    return times;
}
} // namespace bodyfit
