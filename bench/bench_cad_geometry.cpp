/**
 * Benchmark (not a test): level-set construction and relaxation on the paper's complex geometries
 * at their case resolutions. Prints, per geometry: reading and repair time, level-set build time
 * and memory (band blocks only), the missing-neighbour integral's set-up time and memory, particle
 * count and particle-steps per second with 2 threads.
 *   bench_cad_geometry --geometry heart|stent_ps [--steps N]
 */
#include "bodyfit.h"
#include "memory_estimate.h"

#include <cstdio>
#include <iostream>
#include <map>

using namespace bodyfit;
namespace po = boost::program_options;

namespace
{
struct Geometry
{
    const char *file;
    Real dx;
    int refinement;
};
// The case resolutions of tests/3d_examples (heart: 100 / 150, stent: 3.2 / 128).
const std::map<std::string, Geometry> geometries = {{"heart", {"heart.stl", 100.0 / 150, 1}},
                                                    {"stent_ps", {"stent_palmaz_schatz.stl", 3.2 / 128, 2}}};
} // namespace

int main(int argc, char *argv[])
try
{
    RunOptions defaults;
    defaults.steps = 50;
    CommandLine command_line("Benchmark of level set and relaxation on a CAD geometry.", defaults);
    std::string name = "heart";
    command_line.addOptions()("geometry", po::value<std::string>(&name)->default_value(name), "heart or stent_ps");
    if (!command_line.parse(argc, argv))
        return 0;
    const auto found = geometries.find(name);
    if (found == geometries.end())
        throw InputError("--geometry must be heart or stent_ps, got '" + name + "'");
    const Geometry &g = found->second;
    const RunOptions &run = command_line.options();

    Timer timer;
    auto mesh = TriangleMeshShape::fromFile(assetPath(g.file));
    const double read_seconds = timer.lap();
    SPHSystem system(mesh->boundingBox().expanded(4.0 * g.dx), g.dx);
    system.setThreads(run.threads);
    auto level_set = std::make_shared<LevelSetShape>(mesh, g.dx, g.refinement);
    const double level_set_seconds = timer.lap();
    SPHBody body(system, name, level_set);
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * g.dx, run.seed);
    const double generation_seconds = timer.lap();
    InnerRelation inner(body);
    RelaxationStep relaxation(inner);
    const double integral_seconds = timer.lap();
    const MissingNeighbourIntegral *integral = relaxation.acceleration().missingNeighbours();
    for (int step = 0; step < run.steps; ++step)
        relaxation.exec();
    const double relaxation_seconds = timer.lap();
    const double particles = double(body.particles().size());

    std::printf("%s (%s): %zu triangles, dx = %.4g, level-set spacing dx/%d\n", name.c_str(), g.file,
                mesh->numberOfTriangles(), g.dx, g.refinement);
    std::printf("  read and repair the mesh      %10.3f s\n", read_seconds);
    std::printf("  level set                     %10.3f s, %.1f MB (%zu of %zu blocks in the band)\n", level_set_seconds,
                level_set->levelSet().memoryBytes() / 1e6, level_set->levelSet().numberOfBandBlocks(),
                level_set->levelSet().numberOfBlocks());
    std::printf("  missing-neighbour integral    %10.3f s, %.1f MB (quadrature spacing dx/%.0f)\n", integral_seconds,
                integral ? integral->memoryBytes() / 1e6 : 0.0, integral ? g.dx / integral->quadratureSpacing() : 0.0);
    std::printf("  particle generation           %10.3f s, %.0f particles\n", generation_seconds, particles);
    std::printf("  relaxation, %d steps          %10.3f s, %.3g particle-steps per second (%d threads)\n", run.steps,
                relaxation_seconds, particles * run.steps / relaxation_seconds, system.threads());
    std::printf("  peak resident memory          %10.1f MB, %.0f bytes per particle\n", peakResidentMemoryBytes() / 1e6,
                peakResidentMemoryBytes() / particles);
    return 0;
}
catch (const std::exception &error)
{
    std::cerr << "error: " << error.what() << "\n";
    return 2;
}
