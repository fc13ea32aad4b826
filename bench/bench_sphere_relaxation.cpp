/**
 * Benchmark (not a test): relaxation of the sphere case for a fixed number of steps.
 * Prints the level-set and particle-generation times, particle-steps per second with 1 and 2
 * threads, the share of each part of the work (neighbour lists, the kernel sums, the close-range
 * repulsion, the level set and missing-neighbour integral, position update, surface bounding,
 * close-pair removal, the diagnostics every --print-every steps and the output files) and the
 * peak resident memory per particle. Each resolution runs in its own process (./bodyfit.sh bench
 * runs R/20 and R/40) so that the peak memory belongs to it alone.
 */
#include "bodyfit.h"
#include "memory_estimate.h"
#include "particle_sorting.h"

#include <array>
#include <cstdio>
#include <functional>
#include <iostream>

using namespace bodyfit;

namespace
{
/** The acceleration sweep taken apart on one configuration: each figure is the seconds of one
 *  sweep, and each adds a part to the one before. */
struct AccelerationParts
{
    double neighbour_search = 0; // the inner neighbours' loop alone: candidates and distances
    double level_set_probe = 0;  // phi and the normal at every particle, alone
    double kernel_sum = 0;       // both, and the kernel gradient of every pair
    double repulsion = 0;        // plus the close-range repulsion
    double full = 0;             // plus the missing-neighbour integral
};

struct Timing
{
    std::size_t particles = 0;
    double level_set_seconds = 0, generation_seconds = 0, relaxation_seconds = 0;
    double diagnostics_seconds = 0, output_seconds = 0;
    RelaxationStepTimes steps;
    std::size_t neighbour_list_builds = 0;
    AccelerationParts parts;
    RelaxationDiagnostics end;
};

/** Seconds per sweep of each of the functions, the best of several rounds that run them in turn,
 *  so that a busy machine slows them alike. */
template <std::size_t N>
std::array<double, N> sweepSeconds(const std::array<std::function<void()>, N> &sweeps)
{
    std::array<double, N> best;
    best.fill(1e300);
    for (int round = 0; round < 9; ++round)
        for (std::size_t k = 0; k < N; ++k)
        {
            Timer timer;
            sweeps[k]();
            best[k] = std::min(best[k], timer.lap());
        }
    return best;
}

AccelerationParts takeApartAcceleration(InnerRelation &inner, const RelaxationStep &relaxation)
{
    SPHBody &body = inner.body();
    const VerletList *pairs = relaxation.neighbourList();
    std::vector<std::size_t> counts(body.particles().size());
    const auto neighbour_search = [&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, counts.size(), particle_grain_size),
                          [&](const tbb::blocked_range<std::size_t> &range) {
                              for (std::size_t i = range.begin(); i != range.end(); ++i)
                              {
                                  std::size_t n = 0;
                                  const auto count = [&](std::size_t, const Vecd &, Real) { ++n; };
                                  if (pairs)
                                      pairs->forEachNeighbor(i, count);
                                  else
                                      inner.forEachNeighbor(i, count);
                                  counts[i] = n;
                              }
                          });
    };
    const LevelSet &level_set = body.shape().levelSet();
    const auto &positions = body.particles().positions();
    std::vector<Real> phi(positions.size());
    const auto level_set_probe = [&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), particle_grain_size),
                          [&](const tbb::blocked_range<std::size_t> &range) {
                              for (std::size_t i = range.begin(); i != range.end(); ++i)
                              {
                                  Vecd normal;
                                  LevelSet::Stencil stencil;
                                  level_set.probe(positions[i], phi[i], normal, &stencil);
                              }
                          });
    };
    InteractionDynamics<RelaxationAcceleration> kernel_sum(inner, false, CloseRangeRepulsion::off()),
        repulsion(inner, false, CloseRangeRepulsion::standard(body.dx())),
        full(inner, true, CloseRangeRepulsion::standard(body.dx()));
    for (auto *sweep : {&kernel_sum, &repulsion, &full})
        sweep->setNeighbourList(pairs);
    const auto seconds = sweepSeconds<5>({neighbour_search, level_set_probe, [&] { kernel_sum.exec(); },
                                          [&] { repulsion.exec(); }, [&] { full.exec(); }});
    return {seconds[0], seconds[1], seconds[2], seconds[3], seconds[4]};
}

Timing relaxSphere(const std::shared_ptr<TriangleMeshShape> &mesh, int resolution, int steps, int threads,
                   int sort_every, int print_every, Real skin, const std::string &output)
{
    const Real radius = 40.0, dx = radius / resolution;
    SPHSystem system(BoundingBox(Vecd::Constant(-1.2 * radius), Vecd::Constant(1.2 * radius)), dx);
    system.setThreads(threads);
    system.setOutputFolder(output);
    Timing timing;
    Timer timer;
    auto sphere = std::make_shared<LevelSetShape>(mesh, dx);
    timing.level_set_seconds = timer.lap();
    SPHBody body(system, "Sphere", sphere);
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, 1);
    timing.generation_seconds = timer.lap();
    InnerRelation inner(body);
    RelaxationOptions options;
    options.neighbour_skin = skin;
    RelaxationStep relaxation(inner, options);
    RelaxationSchedule schedule;
    schedule.steps = steps;
    schedule.measure_every = print_every > 0 ? print_every : std::max(steps, 1);
    schedule.sort_every = sort_every;
    RelaxationObserver silent;
    timer.lap();
    const RelaxationResult result = relaxToEquilibrium(relaxation, inner, schedule, silent);
    timing.diagnostics_seconds = result.measure_seconds;
    timing.relaxation_seconds = timer.lap() - result.measure_seconds;
    const DiagnosticsHistory &history = result.history;
    timing.particles = body.particles().size();
    timing.end = history.rows().back();
    timer.lap();
    writeRelaxationOutput(body, history, "bench_sphere");
    timing.output_seconds = timer.lap();
    timing.steps = relaxation.times();
    timing.neighbour_list_builds = relaxation.neighbourList() ? relaxation.neighbourList()->builds() : steps;
    timing.parts = takeApartAcceleration(inner, relaxation);
    return timing;
}

void printShares(const char *label, const Timing &t)
{
    const double whole = t.relaxation_seconds + t.diagnostics_seconds + t.output_seconds;
    const RelaxationStepTimes &s = t.steps;
    // The acceleration's own time split in the proportions of the sweeps taken apart.
    const AccelerationParts &p = t.parts;
    const double scale = p.full > 0 ? s.acceleration / p.full : 0.0;
    const auto share = [&](double seconds) { return 100.0 * seconds / whole; };
    std::printf("  shares, %s (of %.3f s: steps, diagnostics and output):\n", label, whole);
    std::printf("    neighbour lists (displacement check, cell + Verlet builds; %zu builds)  %5.1f %%\n",
                t.neighbour_list_builds, share(s.neighbours));
    std::printf("    neighbour search in the acceleration (candidates, distances)       %5.1f %%\n",
                share(scale * p.neighbour_search));
    std::printf("    kernel gradient sum                                                %5.1f %%\n",
                share(scale * (p.kernel_sum - p.neighbour_search - p.level_set_probe)));
    std::printf("    level set probe (phi, normal) in the acceleration                  %5.1f %%\n",
                share(scale * p.level_set_probe));
    std::printf("    close-range repulsion                                              %5.1f %%\n",
                share(scale * (p.repulsion - p.kernel_sum)));
    std::printf("    missing-neighbour integral                                         %5.1f %%\n",
                share(scale * (p.full - p.repulsion)));
    std::printf("    position update                                                    %5.1f %%\n",
                share(s.position_update));
    std::printf("    surface bounding                                                   %5.1f %%\n",
                share(s.surface_bounding));
    std::printf("    close-pair removal                                                 %5.1f %%\n",
                share(s.close_pairs));
    std::printf("    diagnostics                                                        %5.1f %%\n",
                share(t.diagnostics_seconds));
    std::printf("    output files                                                       %5.1f %%\n",
                share(t.output_seconds));
}
} // namespace

int main(int argc, char *argv[])
try
{
    RunOptions defaults;
    defaults.resolution = 20;
    defaults.steps = 100;
    defaults.output = "output/bench_sphere";
    CommandLine command_line("Benchmark of the sphere relaxation (R/dx = --resolution).", defaults);
    int sort_every = 0;
    Real skin = RelaxationOptions().neighbour_skin;
    command_line.addOptions()("sort-every", boost::program_options::value<int>(&sort_every),
                              "sort the particles along a Morton curve every this many steps (0: never)") //
        ("neighbour-skin", boost::program_options::value<Real>(&skin)->default_value(skin),
         "skin of the relaxation's Verlet list in dx (0: the cell list at every step)");
    if (!command_line.parse(argc, argv))
        return 0;
    const RunOptions &run = command_line.options();

    Timer timer;
    auto mesh = TriangleMeshShape::fromFile(assetPath("sphere_R40.stl"));
    const double read_seconds = timer.lap();
    const Timing one = relaxSphere(mesh, run.resolution, run.steps, 1, sort_every, run.print_every, skin, run.output);
    const Timing two = relaxSphere(mesh, run.resolution, run.steps, 2, sort_every, run.print_every, skin, run.output);
    const double peak = peakResidentMemoryBytes();

    std::printf("sphere R/%d: %zu particles, %d steps, Morton sort every %d steps (0: never), Verlet skin %.3g dx, "
                "diagnostics every %d steps\n",
                run.resolution, two.particles, run.steps, sort_every, skin, run.print_every);
    std::printf("  read STL (81920 triangles)        %10.3f s\n", read_seconds);
    std::printf("  level set (1 / 2 threads)         %10.3f s %10.3f s\n", one.level_set_seconds, two.level_set_seconds);
    std::printf("  particle generation (1 / 2)       %10.3f s %10.3f s\n", one.generation_seconds, two.generation_seconds);
    std::printf("  relaxation (1 / 2 threads)        %10.3f s %10.3f s\n", one.relaxation_seconds, two.relaxation_seconds);
    std::printf("  diagnostics (1 / 2 threads)       %10.3f s %10.3f s\n", one.diagnostics_seconds, two.diagnostics_seconds);
    std::printf("  output files (1 / 2 threads)      %10.3f s %10.3f s\n", one.output_seconds, two.output_seconds);
    std::printf("  seconds per step (1 / 2 threads)  %10.4f   %10.4f\n", one.relaxation_seconds / run.steps,
                two.relaxation_seconds / run.steps);
    std::printf("  particle-steps per second (1 / 2) %10.3g   %10.3g\n",
                one.particles * double(run.steps) / one.relaxation_seconds,
                two.particles * double(run.steps) / two.relaxation_seconds);
    std::printf("  peak resident memory              %10.1f MB, %.0f bytes per particle\n", peak / 1e6,
                peak / two.particles);
    printShares("1 thread", one);
    printShares("2 threads", two);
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
