// Fluid benchmark: the dam break of the dam-break cases (DamBreakBodies; H/80 in 2-D, H/40 in 3-D
// by default) run through FluidTimeStepper with 1 and 2 threads (no skin, the fluid's pair list
// unless --cells). Reports acoustic particle-steps per second (all particles, fluid and wall, times
// acoustic steps, over the wall time of the steps), peak resident bytes per particle, and the
// share of the time each part of the scheme takes (FluidStepShares).
#include "dam_break_bodies.h"
#include "bodyfit_fluids.h"
#include "memory_estimate.h"
#include "option_error_message.h"

#include <iomanip>
#include <iostream>
#include <sstream>

using namespace bodyfit;
namespace po = boost::program_options;

namespace
{
struct Measurement
{
    double particles = 0;
    FluidStepStatistics statistics;
};

/** The dam break through FluidTimeStepper, the cases' own pipeline, which times its parts. */
Measurement runDamBreak(int resolution, int threads, Real end_time, bool pair_list)
{
    DamBreakBodies bodies(DamBreakSetup(resolution, Dimensions == 2 ? 3.0 : 2.0, 0.6), threads);
    const DamBreakSetup &setup = bodies.setup;
    InnerRelation water_inner(bodies.water);
    ContactRelation water_walls(bodies.water, {&bodies.walls});
    ComplexRelation complex(water_inner, water_walls);
    FluidTimeStepperOptions options;
    options.gravity = setup.gravity();
    options.reference_speed = setup.frontSpeed();
    options.viscosity = false;
    options.pair_list = pair_list;
    FluidTimeStepper stepper(complex, options);
    stepper.advanceTo(end_time * setup.timeScale());
    return {double(bodies.particles()), stepper.statistics()};
}
} // namespace

int main(int argc, char *argv[])
try
{
    const bool two_d = Dimensions == 2;
    int resolution = two_d ? 80 : 40;
    double end_time = two_d ? 8.0 : 0.5;
    std::string thread_list = "1,2";
    bool cells = false;
    po::options_description options("bench_fluid: the dam break's WCSPH steps, timed");
    options.add_options()("help", "this text")                                                          //
        ("resolution", po::value<int>(&resolution)->default_value(resolution), "cells per column height H") //
        ("end-time", po::value<double>(&end_time)->default_value(end_time), "end time, in t sqrt(g/H)")   //
        ("threads", po::value<std::string>(&thread_list)->default_value(thread_list), "thread counts, comma-separated") //
        ("cells", po::bool_switch(&cells), "the fluid's own neighbours from its cells, not its pair list");
    po::variables_map values;
    try
    {
        po::store(po::parse_command_line(argc, argv, options), values);
        po::notify(values);
    }
    catch (const po::error &e)
    {
        throw InputError(optionErrorMessage(e));
    }
    if (values.count("help"))
    {
        std::cout << options << "\n";
        return 0;
    }
    if (resolution < 4 || resolution > 2000 || !(end_time > 0.0))
        throw InputError("--resolution must lie in [4, 2000] and --end-time be positive");
    std::vector<int> threads;
    std::stringstream list(thread_list);
    for (std::string item; std::getline(list, item, ',');)
    {
        try
        {
            threads.push_back(std::stoi(item));
        }
        catch (const std::exception &)
        {
            throw InputError("--threads: '" + item + "' is not a number");
        }
        if (threads.back() < 1)
            throw InputError("--threads: thread counts must be at least 1");
    }

    std::cout << Dimensions << "-D dam break, H/" << resolution << ", to t sqrt(g/H) = " << end_time << "\n";
    for (int n : threads)
    {
        const Measurement m = runDamBreak(resolution, n, end_time, !cells);
        const FluidStepStatistics &st = m.statistics;
        const double peak = peakResidentMemoryBytes();
        std::cout << std::setprecision(3) << "threads " << n << ": " << m.particles << " particles, "
                  << st.acoustic_steps << " acoustic steps, " << st.seconds << " s, "
                  << m.particles * st.acoustic_steps / st.seconds << " particle-steps/s, peak "
                  << peak / 1e6 << " MB = " << std::setprecision(4) << peak / m.particles << " B per particle\n";
        const FluidStepShares &s = st.shares;
        for (const auto &[name, seconds] : {std::pair<const char *, double>{"pressure relaxation", s.pressure_relaxation},
                                            {"density relaxation", s.density_relaxation},
                                            {"density summation (and gravity)", s.density_summation},
                                            {"neighbour lists and sorting", s.neighbour_lists},
                                            {"time steps and health check", s.time_steps},
                                            {"other terms", s.other_terms}})
            std::cout << "    " << std::setw(40) << std::left << name << std::right << std::setprecision(3)
                      << std::setw(8) << 100.0 * seconds / st.seconds << " %\n";
    }
    return 0;
}
catch (const InputError &e)
{
    std::cerr << "error: " << e.what() << "\n";
    return 2;
}
