// 3-D OWSC (Wei et al. 2015, the seed paper's section 3.3): the tank 4.58 m wide with the 1.04 m
// flap at its centre, shapes from the generator's STL files (assets/owsc_*.stl), Biesel's stroke.
// At the paper's dx = 0.03 m (--resolution 4) it is about 2 million particles: --dry-run prints the
// counts, memory and time. By hand: --resolution 3 for the 13 s; CI runs a short coarse smoke run.
// The tank, its bodies and one run are the library's (owsc_*.h).
#include "bodyfit_fluids.h"
#include "owsc_case.h"

using namespace bodyfit;
using namespace bodyfit::owsc;

int main(int argc, char *argv[])
try
{
    const std::string name = "test_3d_owsc";
    OwscCommandLine command_line(name, /*resolution*/ 3, /*end time, s*/ 13.0, /*stroke*/ "biesel");
    if (!command_line.parse(argc, argv))
        return 0;
    const OwscCaseOptions &options = command_line.options();

    // The tank at the case's spacing, and the wave: Biesel's stroke unless --stroke says otherwise.
    const OwscGeometry geometry(options.dx(), options.with_flap, options.half_tank);
    const RunSettings settings = strokeSettings(options, geometry);

    // One run per kind of initial particles: the same bodies, lattice or body-fitted.
    OwscRuns runs(options, settings);
    for (const InitialParticles kind : options.initial)
    {
        OwscBodies bodies(geometry, options.c0(), /*viscosity, Pa s*/ 1.0e-3, options.run.threads, settings.smoothing_ratio);
        bodies.system.setOutputFolder(options.run.output);
        bodies.generate(options.fluid.dry_run ? InitialParticles::lattice : kind, options.fittedFolder(), options.fitting);
        if (kind == options.initial.front())
            printEstimate(name, bodies, options, settings);
        if (options.fluid.dry_run)
            return 0;
        runs.add(kind, simulate(bodies, settings, options.runFiles(name, kind, settings)), bodies);
    }
    return runs.report();
}
catch (...)
{
    return exitStatusOfCurrentException("error");
}
