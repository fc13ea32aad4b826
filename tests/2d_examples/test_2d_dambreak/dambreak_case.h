// The dam break of Buchner (2002) as computed by Marrone et al. (CMAME 200, 2011), in any
// dimension (the bodies: dambreak_setup.h). No viscous term: the Riemann solver's dissipation is
// the only one, as in SPHinXsys's dam break, so every wall is free-slip. Recorded every
// `--sample`: the surge front (the leading edge of the fluid particles within 2 dx of the floor)
// and the pressure at the far-wall sensors, probed by kernel interpolation (FluidProbe).
#pragma once

#include "bodyfit.h"
#include "dambreak_record.h"
#include "dambreak_report.h"
#include "dambreak_setup.h"
#include "fluid_probe.h"
#include "fluid_time_stepper.h"
#include "surge_front.h"
#include "time_series_csv.h"

#include <cmath>
#include <iomanip>
#include <iostream>

namespace dambreak
{
namespace po = boost::program_options;

/** The memory --dry-run expects: the process without particles and the bytes per particle (fluid
 *  and wall), rounded up from the peak resident memory bench_fluid measures. */
constexpr double base_bytes = 6.0e6, bytes_per_particle = 400.0;

inline int run(int argc, char *argv[], const CaseSetup &setup, const CaseBounds &bounds)
try
{
    RunOptions defaults;
    defaults.resolution = setup.resolution;
    defaults.output = "output/" + setup.name;
    CommandLine command_line("Dam break (Marrone et al. 2011): a water column H = 0.6 m high, 2H wide, collapsing "
                             "in a tank 5.366 H long (H/dx = --resolution).", defaults);
    bool check = false, dry_run = false, cell_search = false;
    double end_time = setup.end_time, sample = 0.01;
    command_line.addOptions()                                                                           //
        ("check", po::bool_switch(&check), "exit 1 unless front, impact time and pressure plateaus meet the bounds") //
        ("dry-run", po::bool_switch(&dry_run), "print particle counts, memory and estimated steps, then exit") //
        ("end-time", po::value<double>(&end_time)->default_value(end_time), "end time, in t sqrt(g/H)") //
        ("sample", po::value<double>(&sample)->default_value(sample), "output interval, in t sqrt(g/H)") //
        ("cell-search", po::bool_switch(&cell_search), "the water's own neighbours from its cells in every loop, not from its pair list");
    if (!command_line.parse(argc, argv))
        return 0;
    const RunOptions &run = command_line.options();
    if (!(end_time > 0.0) || !std::isfinite(end_time) || !(sample > 0.0) || !(sample <= end_time))
        throw InputError("--end-time must be positive and --sample in (0, --end-time]");

    DamBreakBodies bodies(setup, run.resolution, run.threads);
    const DamBreakGeometry &geometry = bodies.geometry;
    const Real H = geometry.H, dx = geometry.dx, t_ref = geometry.timeScale();
    FluidBody &water = bodies.water;
    const std::size_t particles = bodies.particles();
    // Acoustic steps at c0 + the front speed, and the shorter last one of each advection step.
    const Real h = 1.3 * dx, u = geometry.frontSpeed();
    const Real steps_estimate = end_time * t_ref * (11.0 * u / (0.6 * h) + 0.5 * u / (0.25 * h));
    std::cout << setup.name << ": H/dx = " << run.resolution << ", tank " << geometry.length / H << " H long, "
              << water.particles().size() << " water and " << bodies.walls.particles().size()
              << " wall particles, about " << std::llround(steps_estimate) << " acoustic steps to t sqrt(g/H) = "
              << end_time << ", about " << std::setprecision(3) << (base_bytes + particles * bytes_per_particle) / 1e6 << " MB\n";
    if (dry_run)
        return 0;

    bodies.initialize();
    InnerRelation water_inner(water);
    ContactRelation water_walls(water, {&bodies.walls});
    ComplexRelation water_complex(water_inner, water_walls);
    ContactRelation sensors_water(bodies.sensors, {&water});
    FluidTimeStepperOptions options;
    options.gravity = -geometry.g * Vecd::Unit(Dimensions - 1);
    options.reference_speed = geometry.frontSpeed();
    options.viscosity = false;
    options.pair_list = !cell_search;
    FluidTimeStepper stepper(water_complex, options);
    ReduceDynamics<SurgeFront> surge_front(water, 0.0, 2.0 * dx);
    InteractionDynamics<PressureProbe> wall_pressure(sensors_water, "Pressure");

    SPHSystem &system = bodies.system;
    system.setOutputFolder(run.output);
    TimeSeriesCsv csv(system.outputPath(setup.name + ".csv"), {"time", "front", "P1", "P2", "P3", "P4"});
    DamBreakRecord record;
    const long samples = std::lround(std::floor(end_time / sample + 1e-9));
    for (long k = 0; k <= samples; ++k)
    {
        const Real t = std::min<Real>(k * sample, end_time);
        stepper.advanceTo(t * t_ref);
        water.updateCellLinkedList(); // the probes read the particles where they are now
        const Real front = surge_front.exec() + 0.5 * dx; // the leading particle's edge
        wall_pressure.exec();
        record.time.push_back(t);
        record.front.push_back(front / H);
        std::vector<Real> row = {t * t_ref, front};
        for (int s = 0; s < 4; ++s)
        {
            row.push_back(wall_pressure.value(s));
            record.pressure[s].push_back(wall_pressure.value(s) / (geometry.rho0 * geometry.g * H));
        }
        csv.writeRow(row);
    }
    return reportAndCheck(system, water, setup, bounds, record, stepper, particles, geometry.length / H, check);
}
catch (...)
{
    return exitStatusOfCurrentException("error");
}
} // namespace dambreak
