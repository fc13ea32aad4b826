// 2-D dam break in air (Rezavand, Zhang & Hu, JCP 404, 2020, as SPHinXsys's two-phase dam break
// computes it): the dam-break column of water (rho0 = 1000) collapses in a closed tank 5.366 H long
// and 2H high whose rest is air (rho0 = 1, density ratio 1000), both phases at the same sound speed,
// ten times the front speed 2 sqrt(gH). The method's interface terms: the heavy phase sees its
// interface as a free surface (the water's terms sweep its inner relation and the walls; the air's
// pressure there is three orders below the water's), and the light phase sees the water as a moving
// wall through the two-phase Riemann solver (the air's terms sweep the walls and the water, which
// FluidInteraction treats as another fluid by what it is). The air is enclosed: its density summation
// is not bounded below, and the transport-velocity correction keeps its arrangement even. Recorded
// every --sample: the water's front and its far-wall pressures (read against the experiments as in
// the single-phase case), and the air's pressure at the same sensors.
#include "bodyfit_fluids.h"
#include "dam_break_setup.h"
#include "dam_break_validation.h"
#include "surge_front.h"

#include <algorithm>
#include <iomanip>
#include <iostream>

using namespace bodyfit;

int main(int argc, char *argv[])
try
{
    FluidCaseCommandLine command_line("Dam break in air: a water column H = 0.6 m high, 2H wide, collapsing in an air-filled "
                                      "tank 5.366 H long and 2H high (H/dx = --resolution).",
                                      40, "output/test_2d_two_phase_dambreak", 6.0, "t sqrt(g/H)");
    if (!command_line.parse(argc, argv))
        return 0;
    const RunOptions &run = command_line.options();
    const FluidCaseOptions &fluid_options = command_line.fluidOptions();

    // The tank, the water column and the air around it, with the far-wall sensors in each phase.
    const DamBreakSetup setup(run.resolution, 2.0);
    const Real H = setup.H, U = setup.frontSpeed(), dx = setup.dx, rho0_air = 1.0;
    SPHSystem system(setup.domain(), dx);
    system.setThreads(run.threads);
    FluidBody water(system, "Water", setup.columnShape(), setup.h_ratio);
    water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", setup.rho0, setup.soundSpeed(), 0.0));
    auto air_shape = std::make_shared<CompositeShape>("Air");
    air_shape->add(std::make_shared<BoxShape>("Tank", Vecd::Zero(), setup.tank));
    air_shape->subtract(std::make_shared<BoxShape>("Column", Vecd::Zero(), setup.column));
    FluidBody air(system, "Air", std::make_shared<LevelSetShape>(air_shape, dx), setup.h_ratio);
    air.setMaterial(std::make_shared<WeaklyCompressibleFluid>("air", rho0_air, setup.soundSpeed(), 0.0));
    SolidBody walls(system, "Walls", setup.tankShape(), setup.h_ratio);
    walls.setMaterial(std::make_shared<RigidSolid>("wall", setup.rho0));
    ObserverBody water_sensors(system, "WaterSensors", nullptr, setup.h_ratio), air_sensors(system, "AirSensors", nullptr, setup.h_ratio);
    for (SPHBody *body : {static_cast<SPHBody *>(&water), static_cast<SPHBody *>(&air), static_cast<SPHBody *>(&walls)})
        generateLatticeParticles(*body);
    generateParticlesAt(water_sensors, setup.sensorPoints());
    generateParticlesAt(air_sensors, setup.sensorPoints());
    const std::size_t particles = water.particles().size() + air.particles().size() + walls.particles().size();
    const FluidRunEstimate estimate(particles, fluid_options.end_time * setup.timeScale(), setup.soundSpeed(), U, setup.h_ratio * dx);
    std::cout << "test_2d_two_phase_dambreak: H/dx = " << run.resolution << ", " << water.particles().size() << " water, "
              << air.particles().size() << " air and " << walls.particles().size() << " wall particles, about "
              << std::llround(estimate.acoustic_steps) << " acoustic steps, about " << std::setprecision(3) << estimate.bytes / 1e6 << " MB\n";
    if (fluid_options.dry_run)
        return 0;
    estimate.requireMemory();
    initializeFluidParticles(water);
    initializeFluidParticles(air);
    initializeWallParticles(walls);

    // Relations: the water with the walls; the air with the walls and the water.
    InnerRelation water_inner(water), air_inner(air);
    ContactRelation water_walls(water, {&walls}), air_contacts(air, {&walls, &water});
    ContactRelation water_probes(water_sensors, {&water}), air_probes(air_sensors, {&air});
    requireWeakCompressibility(water.material<WeaklyCompressibleFluid>(), U);
    requireFluidInsideWalls(water_walls);
    requireFluidInsideWalls(air_contacts);

    // Each phase's terms, on its own relations.
    SimpleDynamics<GravityAcceleration> water_gravity(water, setup.gravity()), air_gravity(air, setup.gravity());
    InteractionWithUpdate<DensitySummation> water_density(water_inner, water_walls, FluidSurface::free);
    InteractionWithUpdate<DensitySummation> air_density(air_inner, air_contacts, FluidSurface::enclosed);
    InteractionWithUpdate<TransportVelocityCorrection> air_transport(air_inner, air_contacts);
    Dynamics1Level<PressureRelaxationRiemann> water_pressure(water_inner, water_walls), air_pressure(air_inner, air_contacts);
    Dynamics1Level<DensityRelaxationRiemann> water_continuity(water_inner, water_walls), air_continuity(air_inner, air_contacts);
    ReduceDynamics<AdvectionTimeStep> water_advection_step(water, U), air_advection_step(air, U);
    ReduceDynamics<AcousticTimeStep> water_acoustic_step(water), air_acoustic_step(air);
    // The air pockets the splash closes in are compressed by it: the air's breakdown bound is 50 %.
    ReduceDynamics<FluidHealthCheck> water_health(water), air_health(air, 0.5);
    ReduceDynamics<SurgeFront> surge_front(water, 0.0, 2.0 * dx);
    InteractionDynamics<PressureProbe> water_wall_pressure(water_probes, "Pressure"), air_wall_pressure(air_probes, "Pressure");

    // The dual-criteria loop over both phases: each step is the shorter of the two.
    system.setOutputFolder(run.output);
    TimeSeriesCsv csv(system.outputPath("test_2d_two_phase_dambreak.csv"),
                      {"time", "front", "P1", "P2", "P3", "P4", "P1_air", "P2_air", "P3_air", "P4_air"});
    DamBreakRecord record;
    FluidStepStatistics statistics;
    Real time = 0.0, peak_air_pressure = 0.0;
    Timer timer;
    for (const double t : sampleTimes(fluid_options))
    {
        const Real end = t * setup.timeScale();
        while (time < end * (1.0 - 1e-12)) // one advection step
        {
            if (stopRequested())
                throwIfStopRequested("at t = " + std::to_string(time) + " s");
            water_health.setStep(statistics.advection_steps, time), air_health.setStep(statistics.advection_steps, time);
            water_health.exec(), air_health.exec();
            water_inner.update(), air_inner.update();
            const Real advection_dt = std::min({water_advection_step.exec(), air_advection_step.exec(), end - time});
            water_gravity.exec(), air_gravity.exec();
            water_density.exec(), air_density.exec();
            air_transport.exec();
            for (Real relaxed = 0.0; relaxed < advection_dt * (1.0 - 1e-12); ++statistics.acoustic_steps)
            {
                const Real dt = std::min({water_acoustic_step.exec(), air_acoustic_step.exec(), advection_dt - relaxed});
                water_pressure.exec(dt), air_pressure.exec(dt);
                water_continuity.exec(dt), air_continuity.exec(dt);
                relaxed += dt, time += dt;
                statistics.particle_acoustic_steps += double(water.particles().size() + air.particles().size());
            }
            if (++statistics.advection_steps % 100 == 0)
                water.sortParticlesByCell(), air.sortParticlesByCell();
        }
        water.updateCellLinkedList(), air.updateCellLinkedList();
        const Real front = surge_front.exec() + 0.5 * dx;
        water_wall_pressure.exec(), air_wall_pressure.exec();
        record.add(t, front / H, water_wall_pressure.values(), setup.rho0 * setup.g * H);
        std::vector<Real> row = {end, front};
        row.insert(row.end(), water_wall_pressure.values().begin(), water_wall_pressure.values().end());
        row.insert(row.end(), air_wall_pressure.values().begin(), air_wall_pressure.values().end());
        csv.writeRow(row);
        for (const Real p : air_wall_pressure.values())
            peak_air_pressure = std::max(peak_air_pressure, std::abs(p));
    }
    statistics.seconds = timer.lap();

    // The water against the experiments, as the single-phase case; the air: none lost, and its
    // pressure on the far wall within its own acoustic scale rho_air c0 U, which is 1/1000 of the
    // water's (the method's reason to leave it out of the water's terms).
    const Real air_scale = rho0_air * setup.soundSpeed() * U;
    std::cout << std::setprecision(4) << "  air: " << air.particlesLost() << " particles lost, largest pressure at the far-wall sensors "
              << peak_air_pressure << " Pa (rho_air c0 U = " << air_scale << " Pa, the water's rho g H = " << setup.rho0 * setup.g * H << " Pa)\n";
    int status = reportDamBreak(system, water, "test_2d_two_phase_dambreak", DamBreakBounds{}, record, statistics, particles,
                                setup.length / H, fluid_options.check);
    if (fluid_options.check && (air.particlesLost() > 0 || !(peak_air_pressure <= air_scale)))
    {
        std::cout << "  CHECK FAILED: the air lost " << air.particlesLost() << " particles, or its far-wall pressure exceeds rho_air c0 U\n";
        status = 1;
    }
    return status;
}
catch (...)
{
    return exitStatusOfCurrentException("error");
}
