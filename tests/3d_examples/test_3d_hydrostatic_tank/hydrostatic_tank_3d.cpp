// 3-D hydrostatic tank: a 0.5 m x 0.5 m tank 1.2 m high, water 1 m deep, settling under gravity
// from body-fitted particles. The CI run (--check, H/dx = 30, 10 s of which 5 s damped) asserts the
// settled state: the bottom's pressure against rho0 g H, a flat surface, no energy gained. At H/30
// in 3-D neither the RMS speed's aim nor the pressure's is met (docs/validation/hydrostatic_tank.md):
// --check's bounds are wider, as set below. The tank, its start and its record are the library's
// (hydrostatic_tank*.h); the scheme is here.
#include "bodyfit_fluids.h"
#include "hydrostatic_tank_report.h"

using namespace bodyfit;

int main(int argc, char *argv[])
try
{
    const HydrostaticTankSetup setup{"hydrostatic_tank_3d", Vecd(0.5, 0.5, 1.2), /*H/dx*/ 30, /*s*/ 10.0, /*RMS bound*/ 2e-3, /*pressure bound*/ 0.015};
    HydrostaticTankCommandLine command_line(setup);
    if (!command_line.parse(argc, argv))
        return 0;
    const HydrostaticTankOptions &options = command_line.options();

    // Bodies: water, walls and the bottom's pressure probes; body-fitted water at rest.
    HydrostaticTank tank(setup, options);
    tank.printEstimate(options);
    if (options.fluid.dry_run)
        return 0;
    tank.startAtRest(options);

    // Relations, then the scheme: gravity, density summation, pressure and density relaxation
    // against the walls, with dual-criteria time steps; the whole fluid damped while settling.
    InnerRelation water_inner(tank.water);
    ContactRelation water_walls(tank.water, {&tank.walls});
    ComplexRelation water_complex(water_inner, water_walls);
    ContactRelation probes_water(tank.probes, {&tank.water});
    FluidTimeStepper stepper(water_complex, tank.stepperOptions(options));
    BodyPartByCell whole_tank(tank.water, "WholeTank", BoxShape("TankInside", Vecd::Zero(), setup.tank_size));
    SimpleDynamics<DampingZone> settling(whole_tank, /*rate, 1/s*/ 20.0);
    stepper.addAdvectionStepAction([&](Real t, Real dt) {
        if (t < options.settle)
            settling.exec(dt);
    });

    // Run, sampling every --sample seconds, then the settled state.
    HydrostaticTankRecord record(tank, probes_water, options);
    for (const double t : sampleTimes(options.fluid))
        if (t > 0.0)
        {
            stepper.advanceTo(t);
            record.sample(t);
        }
    return record.report(stepper, water_complex);
}
catch (...)
{
    return exitStatusOfCurrentException("error");
}
