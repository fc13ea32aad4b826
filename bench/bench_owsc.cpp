// OWSC benchmark: the lattice run of the OWSC case (the library's OwscBodies and simulate(), as
// test_2d_owsc runs them; dx = 0.03 m by default: the paper's spacing and SPHinXsys's 2-D OWSC case) with 1
// and 2 threads; bench_owsc_3d is the same program on the 3-D tank (--resolution 2: dx = 0.06 m). Reports the wall time of the time stepping (set-up and output excluded, as in
// SPHinXsys's figure), acoustic particle-steps per second over all particles, the share of the
// wall time Simbody takes, the shares of the scheme's parts, and the peak resident bytes per
// particle. In 3-D, --half-tank runs the half tank with its mirror image: its rate is also given
// per particle of the whole tank, whose flow it computes.
#include "lattice_generator.h"
#include "memory_estimate.h"
#include "owsc_run.h"

#include <boost/program_options.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace bodyfit;
using namespace bodyfit::owsc;
namespace po = boost::program_options;

int main(int argc, char *argv[])
try
{
    int resolution = 4;
    double end_time = 13.0, settle = 1.0;
    std::string thread_list = "1,2", output = "output/bench_owsc";
    bool half_tank = false;
    po::options_description options("bench_owsc: the 2-D OWSC case's time stepping, timed");
    options.add_options()("help", "this text")                                                                    //
        ("resolution", po::value(&resolution)->default_value(resolution), "particles across the flap (4: dx = 0.03 m)") //
        ("end-time", po::value(&end_time)->default_value(end_time), "physical seconds, settling included")       //
        ("settle", po::value(&settle)->default_value(settle), "seconds of settling before the waves")              //
        ("threads", po::value(&thread_list)->default_value(thread_list), "thread counts, comma-separated")        //
        ("output", po::value(&output)->default_value(output), "folder for the runs' CSV files");
    if constexpr (Dimensions == 3)
        options.add_options()("half-tank", po::bool_switch(&half_tank), "the half tank in front of the centre plane, with its mirror image");
    po::variables_map values;
    po::store(po::parse_command_line(argc, argv, options), values);
    po::notify(values);
    if (values.count("help"))
    {
        std::cout << options << "\n";
        return 0;
    }
    if (resolution < 2 || !(settle >= 0.0) || !(end_time > settle))
        throw InputError("--resolution must be at least 2 and --end-time above --settle >= 0");
    std::filesystem::create_directories(output);
    std::stringstream threads_in(thread_list);
    for (std::string item; std::getline(threads_in, item, ',');)
    {
        const int threads = std::stoi(item);
        const OwscGeometry geometry(OwscGeometry::flap_thickness / resolution, true, half_tank);
        OwscBodies bodies(geometry, 10.0 * std::sqrt(geometry.g * geometry.depth), 1.0e-3, threads);
        for (SPHBody *body : bodies.particleBodies())
            generateLatticeParticles(*body);
        RunSettings settings;
        settings.end_time = end_time, settings.settle = settle;
        RunFiles files;
        files.csv = output + "/owsc_" + item + "_threads.csv";
        const OwscRecord record = simulate(bodies, settings, files);
        const double particles = double(bodies.water.particles().size() + bodies.solidParticles());
        const FluidStepStatistics &st = record.statistics;
        std::cout << std::setprecision(4) << threads << " thread(s): " << particles << " particles" << (half_tank ? " (half tank)" : "")
                  << ", " << st.acoustic_steps << " acoustic steps to " << end_time << " s in " << st.seconds << " s wall ("
                  << particles * st.acoustic_steps / st.seconds << " particle-steps/s"
                  << (half_tank ? ", " + std::to_string(std::lround(2.0 * particles * st.acoustic_steps / st.seconds)) + " per particle of the whole tank" : "")
                  << "), Simbody "
                  << 100.0 * record.simbody_seconds / st.seconds << " %, peak "
                  << peakResidentMemoryBytes() / particles << " bytes per particle\n";
        const FluidStepShares &s = st.shares;
        const auto share = [&](double seconds) { return 100.0 * seconds / st.seconds; };
        std::cout << std::setprecision(3) << "  shares of the wall time: pressure relaxation " << share(s.pressure_relaxation)
                  << " %, density relaxation " << share(s.density_relaxation) << " %, density summation "
                  << share(s.density_summation) << " %, neighbour lists " << share(s.neighbour_lists) << " %, time steps "
                  << share(s.time_steps) << " %, other terms " << share(s.other_terms) << " %, piston, flap and damping "
                  << share(s.actions) << " %\n";
    }
    return 0;
}
catch (const std::exception &e)
{
    std::cerr << "error: " << e.what() << "\n";
    return 2;
}
