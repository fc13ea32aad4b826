#include "cad_body_case.h"
#include "thin_feature_detection.h"

#include <cmath>
#include <iostream>

namespace bodyfit
{
namespace po = boost::program_options;

namespace
{
int relaxCadBody(const CadBodyCase &c, const RunOptions &run, bool check, const QualityBounds &bounds)
{
    const Real dx = c.characteristic_length / run.resolution;

    // 1. The surface mesh, repaired as needed; what was wrong with it, and what is too thin.
    Timer timer;
    auto mesh = TriangleMeshShape::fromFile(assetPath(c.mesh_file));
    std::cout << c.name << ": " << mesh->numberOfTriangles() << " triangles, dx = " << dx << "\n";
    for (const std::string &warning : mesh->repairReport().warnings())
        std::cout << "mesh: " << warning << "\n";
    const std::string thin = thinRegionWarning(findThinRegions(*mesh, dx, 4.0 * dx), dx);
    if (!thin.empty())
        std::cout << thin << "\n";

    // 2. The system around it and the level set, finer than dx where parts are thin.
    SPHSystem system(mesh->boundingBox().expanded(4.0 * dx), dx);
    system.setThreads(run.threads);
    system.setOutputFolder(run.output);
    SPHBody body(system, c.name, std::make_shared<LevelSetShape>(mesh, dx, c.level_set_refinement));
    const double level_set_seconds = timer.lap();

    // 3. Lattice particles inside, randomly perturbed by a quarter of dx.
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, run.seed);
    const double generation_seconds = timer.lap();
    std::cout << body.particles().size() << " particles\n";

    // 4.-6. Relaxation.
    InnerRelation inner(body);
    RelaxationStep relaxation(inner);
    const DiagnosticsHistory history = relaxToEquilibrium(relaxation, inner, run, std::cout);
    const double relaxation_seconds = timer.lap();

    writeRelaxationOutput(body, history, c.name);
    writeSliceSvg(system.outputPath(c.name + "_slice.svg"), body, mesh->surface(), c.slice);

    // The particles against the mesh itself, not the level set they were relaxed with.
    const RelaxationDiagnostics &start = history.rows().front(), &end = history.rows().back();
    const double particles = double(body.particles().size());
    const double expected = mesh->enclosedVolume() / latticeCellVolume(dx);
    std::size_t outside = 0;
    for (const Vecd &p : body.particles().positions())
        outside += !mesh->contains(p);
    printRunSummary(std::cout,
                    {{"particles", particles},
                     {"removed as too close to another", double(relaxation.removedParticles())},
                     {"expected (mesh volume / dx^3)", expected},
                     {"relaxation steps", double(end.step)},
                     {"level set [s]", level_set_seconds},
                     {"particle generation [s]", generation_seconds},
                     {"relaxation [s]", relaxation_seconds},
                     {"particle-steps per second", particles * end.step / relaxation_seconds},
                     {"particles outside the mesh", double(outside)}},
                    start, end);
    printFilesWritten(std::cout);
    if (!check)
        return 0;

    QualityCheck quality;
    quality.expectNear("particle count / expected", particles / expected, 1.0, bounds.count_tolerance);
    quality.expectAtMost("particles outside the mesh", double(outside), 0.0);
    quality.expectAtMost("D_avg / dx against the mesh", end.surface_distance_exact, bounds.max_surface_distance);
    quality.expectAtMost("spacing std / mean", end.spacing_relative_std, bounds.max_spacing_deviation);
    quality.expectAtLeast("minimum spacing / dx", end.spacing_min, bounds.min_spacing);
    return quality.report(std::cout);
}
} // namespace

int runCadBodyCase(const CadBodyCase &c, int argc, char *argv[])
try
{
    RunOptions defaults;
    defaults.resolution = c.resolution;
    defaults.steps = 200;
    defaults.output = "output/" + c.name;
    CommandLine command_line(c.description + "\n(dx = " + std::to_string(c.characteristic_length) +
                                 " / --resolution; --coarse uses " + std::to_string(c.coarse_resolution) + ")",
                             defaults);
    bool check = false, coarse = false;
    command_line.addOptions()("check", po::bool_switch(&check), "exit 1 unless the particles meet the quality bounds")(
        "coarse", po::bool_switch(&coarse), "the regression test's resolution");
    if (!command_line.parse(argc, argv))
        return 0;
    RunOptions run = command_line.options();
    if (coarse)
        run.resolution = c.coarse_resolution;
    return relaxCadBody(c, run, check, coarse ? c.coarse_bounds : c.bounds);
}
catch (...)
{
    return exitStatusOfCurrentException();
}
} // namespace bodyfit
