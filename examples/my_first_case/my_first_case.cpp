/**
 * My first bodyfit case: body-fitted particles for a surface mesh of your own.
 *
 * The program reads a closed triangle mesh (STL, OBJ or VTP), fills it with particles on a
 * lattice of spacing dx, shakes them, relaxes them against the surface and writes the result
 * (VTP for ParaView, CSV, a reload file and the convergence history) to the output folder.
 * Copy this folder, change the geometry or the steps, and build it against an installed bodyfit.
 */
#include "bodyfit.h"
#include "kernel_sum.h"

#include <iostream>

using namespace bodyfit;
namespace po = boost::program_options;

int main(int argc, char *argv[])
try
{
    RunOptions defaults;
    defaults.steps = 200;
    CommandLine command_line("Relaxes particles inside the surface mesh --mesh at spacing --dx.", defaults);
    std::string mesh_file;
    double dx = 0.0;
    command_line.addOptions()                                                        //
        ("mesh", po::value<std::string>(&mesh_file)->required(), "closed surface mesh (STL, OBJ, VTP)") //
        ("dx", po::value<double>(&dx)->required(), "particle spacing, in the mesh's length unit");
    if (!command_line.parse(argc, argv))
        return 0;
    const RunOptions &run = command_line.options();
    if (!(dx > 0.0))
        throw InputError("--dx must be a positive length, not " + std::to_string(dx));

    // 1. The surface mesh, and a system whose domain holds it with a margin of 4 dx.
    auto mesh = TriangleMeshShape::fromFile(mesh_file);
    SPHSystem system(mesh->boundingBox().expanded(4.0 * dx), dx);
    system.setThreads(run.threads);
    system.setOutputFolder(run.output);

    // 2. The body: its shape is the mesh's narrow-band signed-distance level set.
    SPHBody body(system, "MyBody", std::make_shared<LevelSetShape>(mesh, dx));

    // 3. One particle per lattice cell inside the surface, randomly perturbed.
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, run.seed);
    std::cout << body.particles().size() << " particles at dx = " << dx << "\n";

    // 4. Relaxation: each step finds neighbours, pushes particles apart by the kernel gradient
    //    and bounds them to the surface; diagnostics are printed every --print-every steps.
    InnerRelation inner(body);
    RelaxationStep relaxation(inner);
    const DiagnosticsHistory history = relaxToEquilibrium(relaxation, inner, run, std::cout);

    // 5. A local dynamics of this case's own (kernel_sum.h): how evenly the particles fill the body.
    inner.update();
    InteractionDynamics<KernelSum> kernel_sum(inner);
    kernel_sum.exec();
    ReduceDynamics<InteriorKernelSumError> interior_kernel_sum_error(body);
    const Real kernel_sum_error = interior_kernel_sum_error.exec();

    // 6. Output: the particles and the diagnostics history, then a summary of the run.
    writeRelaxationOutput(body, history, "my_body");
    std::size_t outside = 0;
    for (const Vecd &p : body.particles().positions())
        outside += !mesh->contains(p);
    printRunSummary(std::cout, {{"particles", double(body.particles().size())},
                                {"particles outside the mesh", double(outside)},
                                {"interior max |kernel sum - 1|", kernel_sum_error}},
                    history.rows().front(), history.rows().back());
    printFilesWritten(std::cout);
    return outside == 0 ? 0 : 1;
}
catch (...)
{
    return exitStatusOfCurrentException();
}
