/**
 * Benchmark (not a test): relaxation of the sphere case for a fixed number of steps.
 * Prints the level-set and particle-generation times, particle-steps per second with 1 and 2
 * threads, and the peak resident memory per particle. Each resolution runs in its own process
 * (./bodyfit.sh bench runs R/20 and R/40) so that the peak memory belongs to it alone.
 */
#include "bodyfit.h"
#include "memory_estimate.h"
#include "particle_sorting.h"

#include <cstdio>
#include <iostream>

using namespace bodyfit;

namespace
{
struct Timing
{
    std::size_t particles = 0;
    double level_set_seconds = 0, generation_seconds = 0, relaxation_seconds = 0;
    RelaxationDiagnostics end;
};

Timing relaxSphere(const std::shared_ptr<TriangleMeshShape> &mesh, int resolution, int steps, int threads,
                   int sort_every)
{
    const Real radius = 40.0, dx = radius / resolution;
    SPHSystem system(BoundingBox(Vecd::Constant(-1.2 * radius), Vecd::Constant(1.2 * radius)), dx);
    system.setThreads(threads);
    Timing timing;
    Timer timer;
    auto sphere = std::make_shared<LevelSetShape>(mesh, dx);
    timing.level_set_seconds = timer.lap();
    SPHBody body(system, "Sphere", sphere);
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, 1);
    timing.generation_seconds = timer.lap();
    InnerRelation inner(body);
    RelaxationStep relaxation(inner);
    timer.lap();
    for (int step = 0; step < steps; ++step)
    {
        if (sort_every > 0 && step % sort_every == 0)
            sortParticlesAlongMortonCurve(body);
        relaxation.exec();
    }
    timing.relaxation_seconds = timer.lap();
    timing.particles = body.particles().size();
    timing.end = measureRelaxation(inner, steps, relaxation.lastTimeStep());
    return timing;
}
} // namespace

int main(int argc, char *argv[])
try
{
    RunOptions defaults;
    defaults.resolution = 20;
    defaults.steps = 100;
    CommandLine command_line("Benchmark of the sphere relaxation (R/dx = --resolution).", defaults);
    int sort_every = 0;
    command_line.addOptions()("sort-every", boost::program_options::value<int>(&sort_every),
                              "sort the particles along a Morton curve every this many steps (0: never)");
    if (!command_line.parse(argc, argv))
        return 0;
    const RunOptions &run = command_line.options();

    Timer timer;
    auto mesh = TriangleMeshShape::fromFile(assetPath("sphere_R40.stl"));
    const double read_seconds = timer.lap();
    const Timing one = relaxSphere(mesh, run.resolution, run.steps, 1, sort_every);
    const Timing two = relaxSphere(mesh, run.resolution, run.steps, 2, sort_every);
    const double peak = peakResidentMemoryBytes();

    std::printf("sphere R/%d: %zu particles, %d steps, Morton sort every %d steps (0: never)\n", run.resolution,
                two.particles, run.steps, sort_every);
    std::printf("  read STL (81920 triangles)        %10.3f s\n", read_seconds);
    std::printf("  level set (1 / 2 threads)         %10.3f s %10.3f s\n", one.level_set_seconds, two.level_set_seconds);
    std::printf("  particle generation (1 / 2)       %10.3f s %10.3f s\n", one.generation_seconds, two.generation_seconds);
    std::printf("  relaxation (1 / 2 threads)        %10.3f s %10.3f s\n", one.relaxation_seconds, two.relaxation_seconds);
    std::printf("  seconds per step (1 / 2 threads)  %10.4f   %10.4f\n", one.relaxation_seconds / run.steps,
                two.relaxation_seconds / run.steps);
    std::printf("  particle-steps per second (1 / 2) %10.3g   %10.3g\n",
                one.particles * double(run.steps) / one.relaxation_seconds,
                two.particles * double(run.steps) / two.relaxation_seconds);
    std::printf("  peak resident memory              %10.1f MB, %.0f bytes per particle\n", peak / 1e6,
                peak / two.particles);
    std::printf("  quality after %d steps: D_avg %.4f dx against the mesh (%.4f on the level set), interior "
                "residual %.4f, spacing std/mean %.4f, min %.3f dx\n",
                run.steps, two.end.surface_distance_exact, two.end.surface_distance, two.end.residual_interior,
                two.end.spacing_relative_std, two.end.spacing_min);
    std::printf("  (reference, SPHinXsys on this machine at R/20: 2.7e5 particle-steps/s with 2 threads, "
                "266 MB peak = 7.9 kB per particle)\n");
    return 0;
}
catch (const std::exception &error)
{
    std::cerr << "error: " << error.what() << "\n";
    return 2;
}
