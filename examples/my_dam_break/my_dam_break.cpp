/**
 * A dam break written from nothing, with a term of its own (docs/fluid_case.md).
 *
 * A water column H = 0.6 m high and 2H wide collapses in a closed tank 5.366 H long; halfway along
 * it, a porous screen (porous_screen.h) drags the water passing through it. Weakly-compressible
 * SPH with dual-criteria time stepping: each advection step sets the prior acceleration (gravity,
 * then the screen's drag) and sums the density; acoustic steps then relax pressure and density.
 * Every --sample: the surge front and the share of the water past the screen, in a CSV.
 */
#include "bodyfit_fluids.h"
#include "porous_screen.h"

#include <algorithm>
#include <iostream>

using namespace bodyfit;

int main(int argc, char *argv[])
try
{
    // 1. Options: the fluid case's own (--resolution, --end-time, --sample, --dry-run, ...) and the screen's.
    FluidCaseCommandLine command_line("A dam break through a porous screen (H/dx = --resolution).", 20,
                                      "output/my_dam_break", 2.0, "s", 0.05);
    double drag_rate = 20.0;
    command_line.addOptions()("screen-drag", boost::program_options::value(&drag_rate)->default_value(drag_rate),
                              "the screen's drag rate mu / (rho K), 1/s (0: no screen)");
    if (!command_line.parse(argc, argv))
        return 0;
    const RunOptions &run = command_line.options();
    const FluidCaseOptions &fluid = command_line.fluidOptions();
    if (!(drag_rate >= 0.0 && drag_rate <= 1000.0))
        throw InputError("--screen-drag must lie in [0, 1000] 1/s, got " + std::to_string(drag_rate));

    // 2. Geometry: the tank's inside from the origin, walls 4 dx thick; the screen 0.2 H thick.
    const Real H = 0.6, g = 9.81, rho0 = 1000.0, dx = H / run.resolution, wall = 4.0 * dx;
    const Vecd tank(5.366 * H, 2.0 * H), column(2.0 * H, H);
    const Real screen_x0 = 3.0 * H, screen_x1 = 3.2 * H;
    const Real U = 2.0 * std::sqrt(g * H), c0 = 10.0 * U; // the fastest flow, and c0 ten times it
    SPHSystem system(BoundingBox(Vecd::Constant(-wall - 2.0 * dx), tank.array() + wall + 2.0 * dx), dx);
    system.setThreads(run.threads);
    system.setOutputFolder(run.output);

    // 3. Bodies: the water and the walls, one particle per lattice cell inside each shape, at rest.
    const auto column_shape = std::make_shared<BoxShape>("Column", Vecd::Zero(), column);
    FluidBody water(system, "Water", std::make_shared<LevelSetShape>(column_shape, dx), 1.3);
    SolidBody walls(system, "Walls", std::make_shared<LevelSetShape>(boxTankShape("Tank", Vecd::Zero(), tank, wall), dx), 1.3);
    water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", rho0, c0, 0.0));
    walls.setMaterial(std::make_shared<RigidSolid>("wall", rho0));
    generateLatticeParticles(water);
    generateLatticeParticles(walls);
    initializeFluidParticles(water);
    initializeWallParticles(walls);
    const FluidRunEstimate estimate(water.particles().size() + walls.particles().size(), fluid.end_time, c0, U, 1.3 * dx);
    std::cout << "my_dam_break: " << water.particles().size() << " water and " << walls.particles().size()
              << " wall particles, about " << std::llround(estimate.acoustic_steps) << " acoustic steps\n";
    if (fluid.dry_run)
        return 0;
    estimate.requireMemory();

    // 4. Relations: the water with itself, and with the walls; the set-up checked.
    InnerRelation water_inner(water);
    ContactRelation water_walls(water, {&walls});
    requireWeakCompressibility(water.material<WeaklyCompressibleFluid>(), U);
    requireFluidInsideWalls(water_walls);

    // 5. Dynamics: the scheme's terms, this case's screen, the time steps and what is recorded.
    SimpleDynamics<GravityAcceleration> gravity(water, Vecd(0.0, -g));
    SimpleDynamics<PorousScreen> screen(water, screen_x0, screen_x1, drag_rate);
    InteractionWithUpdate<DensitySummation> density_summation(water_inner, water_walls);
    Dynamics1Level<PressureRelaxationRiemann> pressure_relaxation(water_inner, water_walls);
    Dynamics1Level<DensityRelaxationRiemann> density_relaxation(water_inner, water_walls);
    ReduceDynamics<AdvectionTimeStep> advection_step(water, U);
    ReduceDynamics<AcousticTimeStep> acoustic_step(water);
    ReduceDynamics<FluidHealthCheck> health_check(water);
    ReduceDynamics<SurgeFront> front(water, 0.0, 0.1 * H);
    ReduceDynamics<WaterBeyond> past_screen(water, screen_x1);

    // 6. The dual-criteria loop, sampled every --sample.
    TimeSeriesCsv csv(system.outputPath("my_dam_break.csv"), {"time", "front", "past_screen"});
    Real time = 0.0;
    std::size_t advection_steps = 0, acoustic_steps = 0;
    for (const double t : sampleTimes(fluid))
    {
        while (time < t * (1.0 - 1e-12)) // one advection step
        {
            if (stopRequested()) // SIGINT or SIGTERM: end here, the files whole
                throwIfStopRequested("at t = " + std::to_string(time) + " s");
            health_check.setStep(advection_steps, time);
            health_check.exec();
            water_inner.update();
            const Real advection_dt = std::min(advection_step.exec(), t - time);
            gravity.exec();
            screen.exec(); // this case's own term, on top of gravity
            density_summation.exec();
            for (Real relaxed = 0.0; relaxed < advection_dt * (1.0 - 1e-12); ++acoustic_steps)
            {
                const Real dt = std::min(acoustic_step.exec(), advection_dt - relaxed);
                pressure_relaxation.exec(dt);
                density_relaxation.exec(dt);
                relaxed += dt;
                time += dt;
            }
            if (++advection_steps % 100 == 0)
                water.sortParticlesByCell();
        }
        csv.writeRow({t, front.exec(), past_screen.exec()});
    }
    std::cout << "t = " << time << " s after " << advection_steps << " advection and " << acoustic_steps
              << " acoustic steps: front at x = " << front.exec() / H << " H, " << 100.0 * past_screen.exec()
              << " % of the water past the screen\n";
    writeParticlesVtp(system.outputPath("water.vtp"), water.particles());
    printFilesWritten(std::cout);
    return 0;
}
catch (...)
{
    return exitStatusOfCurrentException();
}
