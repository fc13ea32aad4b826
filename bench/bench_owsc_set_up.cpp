/**
 * Benchmark (not a test): the 3-D OWSC tank's four bodies (water, tank with its slopes and the
 * flap's base, piston, flap) fitted together as `bodyfit generate` does it (fitBodySet, on the
 * shapes owsc_set_up.h gives the command). Prints each stage's seconds, particle-steps per second,
 * the estimated and the measured peak memory and bytes per particle, each body's diagnostics and
 * the interfaces; --print-command prints the equivalent bodyfit command line instead.
 *   bench_owsc_set_up --resolution 4 --steps 200 --threads 2    (dx = 0.03 m)
 */
#include "body_set_generation.h"
#include "generate.h"
#include "owsc_set_up.h"

#include "asset_path.h"
#include "memory_estimate.h"
#include "option_error_message.h"

#include <boost/program_options.hpp>

#include <cstdio>
#include <iostream>

using namespace bodyfit;
using namespace bodyfit_cli;

int main(int argc, char *argv[])
{
    namespace po = boost::program_options;
    int resolution = 2, steps = 200, threads = 0;
    bool print_command = false;
    po::options_description options("bench_owsc_set_up");
    options.add_options()("help,h", "this text")                                                                 //
        ("resolution,r", po::value<int>(&resolution)->default_value(resolution), "cells across the flap's 0.12 m") //
        ("steps,n", po::value<int>(&steps)->default_value(steps), "relaxation steps")                             //
        ("threads,t", po::value<int>(&threads)->default_value(threads), "worker threads (0: all cores)")          //
        ("print-command", po::bool_switch(&print_command), "print the bodyfit command line of the set-up and exit");
    po::variables_map values;
    try
    {
        po::store(po::parse_command_line(argc, argv, options), values);
        po::notify(values);
        if (values.count("help"))
        {
            std::cout << options;
            return 0;
        }
        if (resolution < 1 || resolution > 16 || steps < 0 || threads < 0)
            throw InputError("--resolution must lie in 1..16, --steps and --threads be >= 0");
        GenerateOptions set_up = owscSetUp(owsc::OwscGeometry(owsc::OwscGeometry::flap_thickness / resolution, true),
                                           assetFolder());
        set_up.steps = steps;
        set_up.threads = threads;
        set_up.output.clear();
        if (print_command)
        {
            std::cout << commandLineOf(set_up) << "\n";
            return 0;
        }
        GenerationObserver quiet;
        const FittedBodySet run = fitBodySet(set_up, quiet);
        std::size_t particles = 0;
        for (const auto &body : run.bodies)
            particles += body->particles().size();
        const double peak = peakResidentMemoryBytes();
        std::printf("OWSC set-up at dx = %g m, %d steps, %d threads: %zu particles in %zu bodies\n", set_up.dx, steps,
                    run.threads, particles, run.bodies.size());
        std::printf("  reading meshes %.3g s, level sets %.3g s, lattices and checks %.3g s, relaxation %.4g s, "
                    "diagnostics %.3g s\n",
                    run.plan.read_seconds, run.level_set_seconds, run.generation_seconds, run.relaxation_seconds,
                    run.measure_seconds);
        std::printf("  particle-steps per second %.4g\n",
                    run.relaxation_seconds > 0 ? double(particles) * steps / run.relaxation_seconds : 0.0);
        std::printf("  peak memory: estimated %.4g MB, measured %.4g MB (%.0f B per particle)\n", run.plan.peakBytes() / 1e6,
                    peak / 1e6, peak / double(particles));
        for (std::size_t k = 0; k < run.bodies.size(); ++k)
        {
            const RelaxationDiagnostics &d = run.diagnostics[k];
            std::printf("  %-7s %9zu particles  D_avg_exact %.4f dx  spacing min %.3f dx  outside %zu\n",
                        run.bodies[k]->name().c_str(), d.particles, d.surface_distance_exact, d.spacing_min,
                        d.particles_outside_exact);
        }
        for (const InterfaceFigures &f : run.interfaces)
            std::printf("  %-7s at %-7s %8zu particles  inside %zu  mean gap %+.4f dx  mean |gap| %.4f dx  closest %.3f dx\n",
                        f.body.c_str(), f.other.c_str(), f.particles, f.inside_other, f.mean_offset, f.mean_abs_offset,
                        f.min_distance);
        for (const std::string &warning : run.warnings)
            std::printf("  warning: %s\n", warning.c_str());
        return 0;
    }
    catch (const po::error &e)
    {
        std::cerr << "bench_owsc_set_up: " << bodyfit::optionErrorMessage(e) << "\n";
        return 2;
    }
    catch (const InputError &e)
    {
        std::cerr << "bench_owsc_set_up: " << e.what() << "\n";
        return 2;
    }
}
