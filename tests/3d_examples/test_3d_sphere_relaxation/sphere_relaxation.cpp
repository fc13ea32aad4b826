/**
 * Sphere convergence case (CAD-BPG paper, section 3.1).
 *
 * A sphere of radius R = 40, read from the STL file the project's generator made, is filled with
 * lattice particles at dx = R / resolution, shaken by a random 0.25 dx perturbation and relaxed
 * into a body-fitted, isotropic distribution. Run with --help for the options; the regression
 * test adds --check to assert the quality figures.
 */
#include "bodyfit.h"

#include <cmath>
#include <iostream>

using namespace bodyfit;

int main(int argc, char *argv[])
try
{
    // Options: --resolution 20 gives about 33 k particles, 40 about 268 k, 80 about 2.1 M.
    RunOptions defaults;
    defaults.resolution = 20;
    defaults.steps = 200;
    CommandLine command_line("Relaxes particles in a sphere of radius 40 (R/dx = --resolution).", defaults);
    bool check = false, no_correction = false;
    command_line.addOptions()("check", boost::program_options::bool_switch(&check),
                              "exit non-zero unless the relaxed particles meet the quality bounds")(
        "no-level-set-correction", boost::program_options::bool_switch(&no_correction),
        "relax by Eq. 4 alone, without the level-set term for the missing outside neighbours");
    if (!command_line.parse(argc, argv))
        return 0;
    const RunOptions &run = command_line.options();

    // 1. The system: domain, spacing, threads and output folder.
    const Real radius = 40.0;
    const Real dx = radius / run.resolution;
    SPHSystem system(BoundingBox(Vecd::Constant(-1.2 * radius), Vecd::Constant(1.2 * radius)), dx);
    system.setThreads(run.threads);
    system.setOutputFolder(run.output);

    // 2. The surface mesh and its narrow-band level set.
    Timer timer;
    auto sphere_mesh = TriangleMeshShape::fromStlFile(assetPath("sphere_R40.stl"));
    auto sphere = std::make_shared<LevelSetShape>(sphere_mesh, dx);
    const double level_set_seconds = timer.lap();

    // 3. Lattice particles inside the body, randomly perturbed.
    SPHBody body(system, "Sphere", sphere);
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, run.seed);
    const double generation_seconds = timer.lap();

    // 4.-6. Relaxation: repulsion, time step, position update, surface bounding, new neighbours.
    InnerRelation inner(body);
    RelaxationOptions relaxation_options;
    relaxation_options.level_set_correction = !no_correction;
    RelaxationStep relaxation(inner, relaxation_options);
    DiagnosticsHistory history;
    history.add(measureRelaxation(inner, 0, 0.0));
    std::cout << body.particles().size() << " particles at dx = " << dx << "\n"
              << RelaxationDiagnostics::tableHeader() << "\n"
              << history.rows().back().tableRow() << "\n";
    int step = 0;
    while (step < run.steps)
    {
        relaxation.exec();
        ++step;
        const bool converged = run.tolerance > 0.0 && relaxation.interiorResidual() < run.tolerance;
        if (step % run.print_every == 0 || step == run.steps || converged)
        {
            history.add(measureRelaxation(inner, step, relaxation.lastTimeStep()));
            std::cout << history.rows().back().tableRow() << "\n";
        }
        if (converged)
            break;
    }
    const double relaxation_seconds = timer.lap();

    // Output: history, particles as VTP (ParaView), CSV and a reload file.
    const RelaxationDiagnostics &start = history.rows().front();
    const RelaxationDiagnostics &end = history.rows().back();
    history.writeCsv(system.outputPath("sphere_history.csv"));
    writeParticlesVtp(system.outputPath("sphere_particles.vtp"), body.particles());
    writeParticlesCsv(system.outputPath("sphere_particles.csv"), body.particles());
    writeReloadFile(system.outputPath("sphere_particles.reload"), body.particles());

    const double expected = 4.0 / 3.0 * M_PI * std::pow(run.resolution, 3);
    std::size_t outside_sphere = 0;
    for (const Vecd &p : body.particles().positions())
        outside_sphere += p.norm() > radius || !sphere_mesh->contains(p);
    printRunSummary(std::cout, {{"particles", double(body.particles().size())},
                                {"expected (4/3 pi R^3 / dx^3)", expected},
                                {"relaxation steps", double(step)},
                                {"level set [s]", level_set_seconds},
                                {"particle generation [s]", generation_seconds},
                                {"relaxation [s]", relaxation_seconds},
                                {"particle-steps per second", body.particles().size() * step / relaxation_seconds},
                                {"particles outside the sphere", double(outside_sphere)}},
                    start, end);

    if (check)
    {
        QualityCheck quality;
        quality.expectNear("particle count / expected", body.particles().size() / expected, 1.0, 0.02);
        quality.expectAtMost("particles outside the sphere", outside_sphere, 0);
        quality.expectAtMost("D_avg / dx", end.surface_distance, 0.02);
        quality.expectAtMost("spacing std / mean", end.spacing_relative_std, 0.08);
        quality.expectAtLeast("minimum spacing / dx", end.spacing_min, 0.7);
        quality.expectAtMost("interior residual", end.residual_interior, 0.01);
        quality.expectAtMost("interior residual / random start's", end.residual_interior / start.residual_interior, 0.1);
        return quality.report(std::cout);
    }
    return 0;
}
catch (const InputError &error)
{
    std::cerr << "error: " << error.what() << "\n";
    return 2;
}
catch (const std::exception &error)
{
    std::cerr << "internal error: " << error.what() << "\n";
    return 3;
}
