// 2-D dam break (Buchner 2002, as Marrone et al. 2011 computed it), the scheme written out: a
// water column H = 0.6 m high and 2H wide collapses in a closed tank 5.366 H long and 3H high
// (DamBreakSetup, DamBreakBodies). Weakly-compressible SPH with the Riemann solver's dissipation
// only (no viscous term, so free-slip walls, as in SPHinXsys's dam break) and dual-criteria time
// stepping: each advection step sums the density, then acoustic steps relax pressure and density.
// Recorded every --sample: the surge front and the pressure at De Courcy et al.'s four far-wall
// sensors (DamBreakRecorder), which --check reads against the experiments (DamBreakBounds).
// --time-stepper runs the same terms through FluidTimeStepper instead, to the same bits.
#include "bodyfit_fluids.h"
#include "dam_break_recorder.h"

#include <algorithm>
#include <optional>

using namespace bodyfit;

int main(int argc, char *argv[])
try
{
    FluidCaseCommandLine command_line("Dam break (Marrone et al. 2011): a water column H = 0.6 m high, 2H wide, "
                                      "collapsing in a tank 5.366 H long (H/dx = --resolution).",
                                      40, "output/test_2d_dambreak", 8.0, "t sqrt(g/H)");
    bool cell_search = false, time_stepper = false;
    command_line.addOptions()                                                                                   //
        ("cell-search", boost::program_options::bool_switch(&cell_search), "the water's own neighbours from its cells, not its pair list") //
        ("time-stepper", boost::program_options::bool_switch(&time_stepper), "advance with FluidTimeStepper, not the loop written out here");
    if (!command_line.parse(argc, argv))
        return 0;
    const RunOptions &run = command_line.options();
    const FluidCaseOptions &fluid_options = command_line.fluidOptions();

    DamBreakBodies bodies(DamBreakSetup(run.resolution, 3.0), run.threads);
    const DamBreakSetup &setup = bodies.setup;
    FluidBody &water = bodies.water;
    const FluidRunEstimate estimate = bodies.printEstimate("test_2d_dambreak", fluid_options.end_time);
    if (fluid_options.dry_run)
        return 0;
    estimate.requireMemory();

    InnerRelation water_inner(water);
    ContactRelation water_walls(water, {&bodies.walls});
    requireWeakCompressibility(water.material<WeaklyCompressibleFluid>(), setup.frontSpeed());
    requireFluidInsideWalls(water_walls);
    if (!cell_search)
        water.keepPairList();

    SimpleDynamics<GravityAcceleration> gravity(water, setup.gravity());
    InteractionWithUpdate<DensitySummation> density_summation(water_inner, water_walls);
    Dynamics1Level<PressureRelaxationRiemann> pressure_relaxation(water_inner, water_walls);
    Dynamics1Level<DensityRelaxationRiemann> density_relaxation(water_inner, water_walls);
    ReduceDynamics<AdvectionTimeStep> advection_step(water, setup.frontSpeed());
    ReduceDynamics<AcousticTimeStep> acoustic_step(water);
    ReduceDynamics<FluidHealthCheck> health_check(water);
    ComplexRelation water_complex(water_inner, water_walls);
    FluidTimeStepperOptions options; // the same scheme in one call
    options.gravity = setup.gravity(), options.reference_speed = setup.frontSpeed(), options.viscosity = false;
    options.pair_list = !cell_search;
    std::optional<FluidTimeStepper> stepper;
    if (time_stepper)
        stepper.emplace(water_complex, options);

    bodies.system.setOutputFolder(run.output);
    DamBreakRecorder recorder(bodies, "test_2d_dambreak");
    FluidStepStatistics statistics;
    Real time = 0.0;
    Timer timer;
    for (const double t : sampleTimes(fluid_options))
    {
        const Real end = t * setup.timeScale();
        if (stepper)
            stepper->advanceTo(end);
        while (!stepper && time < end * (1.0 - 1e-12)) // one advection step
        {
            if (stopRequested()) // SIGINT or SIGTERM: end here, the files whole
                throwIfStopRequested("at t = " + std::to_string(time) + " s");
            health_check.setStep(statistics.advection_steps, time);
            health_check.exec();
            water_inner.update();
            const Real advection_dt = std::min(advection_step.exec(), end - time);
            gravity.exec();
            density_summation.exec();
            for (Real relaxed = 0.0; relaxed < advection_dt * (1.0 - 1e-12); ++statistics.acoustic_steps)
            {
                const Real dt = std::min(acoustic_step.exec(), advection_dt - relaxed);
                pressure_relaxation.exec(dt);
                density_relaxation.exec(dt);
                relaxed += dt;
                time += dt;
                statistics.particle_acoustic_steps += double(water.particles().size());
            }
            if (++statistics.advection_steps % 100 == 0)
                water.sortParticlesByCell(); // neighbours close in memory
        }
        recorder.sample(t);
    }
    statistics.seconds = timer.lap();
    return recorder.report(DamBreakBounds{}, stepper ? stepper->statistics() : statistics, fluid_options.check);
}
catch (...)
{
    return exitStatusOfCurrentException("error");
}
