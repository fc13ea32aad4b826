// 2-D OWSC (Wei et al. 2015, the seed paper's section 3.3): regular waves from a piston on a flap
// hinged by Simbody, run from lattice and from body-fitted initial particles at the same spacing,
// each written as a CSV, both on one SVG figure per signal. By hand: the paper's spacing
// (--resolution 4, dx = 0.03 m) for 1 s of settling and 12 s of waves; CI runs --resolution 3
// (dx = 0.04 m) with --check. The tank, its bodies and one run are the library's (owsc_*.h).
#include "bodyfit_fluids.h"
#include "owsc_case.h"

using namespace bodyfit;
using namespace bodyfit::owsc;

int main(int argc, char *argv[])
try
{
    const std::string name = "test_2d_owsc";
    OwscCommandLine command_line(name, /*resolution*/ 4, /*end time, s*/ 13.0, /*stroke*/ "calibrated");
    if (!command_line.parse(argc, argv))
        return 0;
    const OwscCaseOptions &options = command_line.options();

    // The tank at the case's spacing, and the wave: the stroke calibrated in the empty tank first.
    const OwscGeometry geometry(options.dx(), options.with_flap);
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
