#include "hydrostatic_tank_case.h"
#include "arrangement_gradient_consistency.h"
#include "atomic_file.h"
#include "body_part.h"
#include "box_shape.h"
#include "command_line.h"
#include "composite_shape.h"
#include "fluid_particles.h"
#include "fluid_run_estimate.h"
#include "lattice_generator.h"
#include "level_set_shape.h"
#include "particle_output.h"
#include "contact_relation.h"
#include "inner_relation.h"
#include "run_summary.h"
#include "sph_body.h"
#include "weakly_compressible_fluid.h"
#include "written_files.h"
#include "fluid_case_options.h"
#include "damping_zone.h"
#include "fluid_energy.h"
#include "fluid_input_checks.h"
#include "fluid_probe.h"
#include "fluid_time_stepper.h"
#include "free_surface_elevation.h"
#include "lattice_gradient_consistency.h"
#include "multi_body_relaxation.h"
#include "rigid_solid.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

namespace bodyfit
{
namespace po = boost::program_options;

namespace
{
std::string shortText(double value)
{
    std::ostringstream text;
    text << value;
    return text.str();
}

/** The lowest and highest of the top particle heights in columns `width` wide (the free surface). */
std::pair<Real, Real> surfaceHeightRange(const BaseParticles &particles, Real width)
{
    std::map<std::vector<long>, Real> top;
    for (const Vecd &p : particles.positions())
    {
        std::vector<long> column;
        for (int d = 0; d + 1 < Dimensions; ++d)
            column.push_back(std::lround(std::floor(p[d] / width)));
        Real &height = top.emplace(column, p[Dimensions - 1]).first->second;
        height = std::max(height, p[Dimensions - 1]);
    }
    const auto by_height = [](const auto &a, const auto &b) { return a.second < b.second; };
    const auto [low, high] = std::minmax_element(top.begin(), top.end(), by_height);
    return {low->second, high->second};
}

/** Points on the tank's bottom (height 0), a grid of spacing dx kept `margin` from the side walls
 *  (where the kernel sum misses the fluid the wall stands for). */
std::vector<Vecd> bottomGrid(const Vecd &tank_size, Real dx, Real margin)
{
    std::vector<Vecd> points;
    const int n = int(std::floor((tank_size[0] - 2.0 * margin) / dx + 1e-9)) + 1;
    const int n_across = Dimensions == 3 ? int(std::floor((tank_size[1] - 2.0 * margin) / dx + 1e-9)) + 1 : 1;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n_across; ++b)
        {
            Vecd point = Vecd::Zero();
            point[0] = margin + a * dx;
            if constexpr (Dimensions == 3)
                point[1] = margin + b * dx;
            points.push_back(point);
        }
    return points;
}

/** The free-surface elevations the wave probe (FreeSurfaceElevation) reads above the bottom grid:
 *  their level (mean), lowest, highest, and the largest distance of one from the level. */
struct ProbedSurface
{
    Real level, low, high, largest_deviation;
};

/** Reads the fluid's cell-linked list, which must be current. */
ProbedSurface probeSurface(SPHBody &fluid, const Vecd &tank_size, Real dx, Real margin)
{
    std::vector<Real> elevations;
    for (const Vecd &point : bottomGrid(tank_size, dx, margin))
        elevations.push_back(FreeSurfaceElevation(fluid, point).measure());
    const auto [low, high] = std::minmax_element(elevations.begin(), elevations.end());
    const Real level = std::accumulate(elevations.begin(), elevations.end(), 0.0) / Real(elevations.size());
    return {level, *low, *high, std::max(level - *low, *high - level)};
}

} // namespace

int runHydrostaticTankCase(int argc, char *argv[], const HydrostaticTankSetup &setup)
try
{
    FluidCaseCommandLine command_line("Hydrostatic tank: water 1 m deep settling under gravity (H/dx = --resolution).",
                                      setup.resolution, "output/" + setup.name, setup.end_time, "s", 0.5);
    bool riemann_limiter = false;
    std::string normalisation = "arrangement";
    double settle = 0.5 * setup.end_time, perturbation = 0.25, skin = 0.0, c0_factor = 10.0;
    int relax_steps = 500;
    command_line.addOptions()                                                                          //
        ("settle", po::value<double>(&settle)->default_value(settle), "seconds of damping the whole fluid") //
        ("perturbation", po::value<double>(&perturbation)->default_value(perturbation),
         "random displacement of the lattice in dx before relaxing")                               //
        ("relax-steps", po::value<int>(&relax_steps)->default_value(relax_steps),
         "relaxation steps of water and walls together (0: start from the lattice)")              //
        ("skin", po::value<double>(&skin)->default_value(skin),
         "neighbour skin in dx (0: rebuild the cell lists every advection step)")                      //
        ("c0-factor", po::value<double>(&c0_factor)->default_value(c0_factor), "c0 / sqrt(gH)") //
        ("gradient-normalisation", po::value<std::string>(&normalisation)->default_value(normalisation),
         "divide the pressure term by the gradient consistency of the particles' arrangement, of the lattice, or "
         "none (arrangement|lattice|none)") //
        ("riemann-limiter", po::value<bool>(&riemann_limiter)->default_value(riemann_limiter),
         "limit the Riemann solver's velocity-jump dissipation as the flows do (its particle noise is then left "
         "undamped, and for some arrangements grows after the settling)");
    if (!command_line.parse(argc, argv))
        return 0;
    const RunOptions &run = command_line.options();
    const FluidCaseOptions &fluid = command_line.fluidOptions();
    const bool check = fluid.check, dry_run = fluid.dry_run;
    const double end_time = fluid.end_time;
    if (!(end_time > settle) || !(settle >= 0.0) || !(skin >= 0.0) || !std::isfinite(skin) || relax_steps < 0)
        throw InputError("--end-time must exceed --settle >= 0, --skin and --relax-steps must be finite and >= 0");
    if (!(perturbation >= 0.0 && perturbation <= 0.5))
        throw InputError("--perturbation must lie in [0, 0.5] (of dx; more moves particles past their neighbours), got " +
                         shortText(perturbation));
    if (relax_steps == 0 && !command_line.values()["perturbation"].defaulted())
        throw InputError("--perturbation perturbs the lattice before the relaxation, and --relax-steps 0 starts from the "
                         "lattice itself: give --relax-steps, or leave --perturbation out");
    if (!(c0_factor > 0.0 && c0_factor <= 100.0))
        throw InputError("--c0-factor must lie in (0, 100] (c0 / sqrt(gH); above 100 the acoustic steps are far smaller "
                         "than weak compressibility needs), got " + shortText(c0_factor));
    const std::map<std::string, PressureGradientNormalisation> normalisations = {
        {"none", PressureGradientNormalisation::none},
        {"lattice", PressureGradientNormalisation::lattice},
        {"arrangement", PressureGradientNormalisation::arrangement}};
    if (!normalisations.count(normalisation))
        throw InputError("--gradient-normalisation must be arrangement, lattice or none, not '" + normalisation + "'");
    if (check && end_time < settle + 1.5)
        throw InputError("--check needs --end-time at least 1.5 s after --settle (the energy is watched from 1 s after)");

    const Real depth = 1.0, g = 9.81, rho0 = 1000.0, dx = depth / run.resolution, wall = 4.0 * dx;
    const Real u_ref = std::sqrt(g * depth);
    const Vecd up = Vecd::Unit(Dimensions - 1), gravity = -g * up;
    const Vecd water_top = setup.tank_size - (setup.tank_size[Dimensions - 1] - depth) * up;
    SPHSystem system(BoundingBox(Vecd::Constant(-wall - 2 * dx), setup.tank_size.array() + wall + 2 * dx), dx);
    system.setThreads(run.threads);

    auto tank = std::make_shared<CompositeShape>("Tank");
    tank->add(std::make_shared<BoxShape>("Outer", Vecd::Constant(-wall), setup.tank_size.array() + wall));
    tank->subtract(std::make_shared<BoxShape>("Inner", Vecd::Zero(), setup.tank_size));
    const auto water_shape = std::make_shared<BoxShape>("Water", Vecd::Zero(), water_top);
    FluidBody water(system, "Water", std::make_shared<LevelSetShape>(water_shape, dx), 1.3);
    SolidBody walls(system, "Walls", std::make_shared<LevelSetShape>(tank, dx), 1.3);
    ObserverBody probe(system, "BottomProbe", nullptr, 1.3);
    water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", rho0, c0_factor * u_ref, 1.0e-3));
    walls.setMaterial(std::make_shared<RigidSolid>("wall", rho0));
    generateLatticeParticles(water);
    generateLatticeParticles(walls);
    // Pressure probes on the bottom grid, a kernel's reach from the side walls; the first is the
    // bottom's centre.
    std::vector<Vecd> bottom_points{0.5 * water_top - 0.5 * depth * up};
    const std::vector<Vecd> grid = bottomGrid(setup.tank_size, dx, water.kernel().cutoffRadius());
    if (grid.empty())
        throw InputError("--resolution " + std::to_string(run.resolution) + ": the tank is narrower than the two kernel reaches (" +
                         std::to_string(2.0 * water.kernel().cutoffRadius()) + " m) that keep the bottom's probes from its side "
                         "walls; take a finer --resolution");
    bottom_points.insert(bottom_points.end(), grid.begin(), grid.end());
    probe.particles().resize(bottom_points.size());
    std::copy(bottom_points.begin(), bottom_points.end(), probe.particles().positions().begin());
    const FluidRunEstimate estimate(water.particles().size() + walls.particles().size(), end_time, c0_factor * u_ref, u_ref,
                                    water.kernel().smoothingLength());
    std::cout << setup.name << ": dx = " << dx << " m, " << water.particles().size() << " water and "
              << walls.particles().size() << " wall particles, c0 = " << c0_factor * u_ref << " m/s, about "
              << std::llround(estimate.acoustic_steps) << " acoustic steps for " << end_time << " s, about "
              << estimate.bytes / 1e6 << " MB, about " << std::llround(estimate.seconds() / 60.0) << " min on 2 cores\n";
    estimate.requireMemory();
    if (dry_run)
        return 0;
    requireWeakCompressibility(water.material<WeaklyCompressibleFluid>(), u_ref); // before relaxing
    if (relax_steps > 0)
    {
        perturbPositions(water.particles(), perturbation * dx, run.seed);
        perturbPositions(walls.particles(), perturbation * dx, run.seed + 1);
        RelaxationOptions no_removal; // the water's mass must stay rho0 times its volume
        no_removal.close_pair_interval = 0;
        MultiBodyRelaxation relaxation({&water, &walls}, no_removal);
        for (int step = 0; step < relax_steps; ++step)
            relaxation.exec();
    }
    // Hydrostatic compression: rho/rho0 = 1 + a (H - y'), a = g / c0^2, with the mass below kept.
    const Real a = g / (c0_factor * c0_factor * u_ref * u_ref);
    for (Vecd &p : water.particles().positions())
        p[Dimensions - 1] = std::log((1.0 + a * depth) / (1.0 + a * (depth - p[Dimensions - 1]))) / a;

    initializeFluidParticles(water);
    initializeWallParticles(walls);
    if (skin > 0.0)
        water.setNeighbourSkin(skin * dx);
    InnerRelation water_inner(water);
    ContactRelation water_walls(water, {&walls});
    ComplexRelation water_complex(water_inner, water_walls);
    ContactRelation probe_water(probe, {&water});
    FluidTimeStepperOptions options;
    options.gravity = gravity;
    options.reference_speed = u_ref;
    options.gradient_normalisation = normalisations.at(normalisation);
    options.riemann_limiter = riemann_limiter;
    FluidTimeStepper stepper(water_complex, options);
    BodyPartByCell whole_tank(water, "WholeTank", BoxShape("TankInside", Vecd::Zero(), setup.tank_size));
    SimpleDynamics<DampingZone> settling(whole_tank, 20.0);
    stepper.addAdvectionStepAction([&](Real t, Real dt) {
        if (t < settle)
            settling.exec(dt);
    });
    InteractionDynamics<PressureProbe> pressure_probe(probe_water, "Pressure");
    InteractionDynamics<FluidProbe<Vecd>> height_probe(probe_water, "Position");
    ReduceDynamics<FluidMechanicalEnergy> energy(water, gravity);

    // Run, sampling every 0.5 s; the energy after settling must not grow.
    system.setOutputFolder(run.output);
    AtomicFileWriter series(system.outputPath(setup.name + "_series.csv"));
    series.stream() << "time,kinetic,potential,elastic,total,bottom_pressure,bottom_pressure_mean,rms_speed\n"
                    << std::setprecision(10);
    // Watched from 1 s after settling: the largest energy growth and each probe's mean pressure (a
    // single sample carries the acoustic noise, rho0 c0 times the noise speed). A probe's pressure
    // is the Shepard-interpolated one carried down to the bottom by rho0 g times the height it
    // stands for (the kernel-weighted height of the particles it sees).
    const std::size_t probes = bottom_points.size();
    std::vector<Real> p_now(probes, 0.0), p_sums(probes, 0.0);
    Real energy_after_settling = 0.0, largest_energy_growth = 0.0, rms = 0.0;
    int watched = 0;
    for (const double t : sampleTimes(fluid))
    {
        if (t == 0.0)
            continue;
        stepper.advanceTo(t);
        pressure_probe.exec();
        height_probe.exec();
        const FluidEnergyParts e = energy.exec();
        for (std::size_t k = 0; k < probes; ++k)
            p_now[k] = pressure_probe.value(k) + rho0 * g * height_probe.value(k)[Dimensions - 1];
        Real sum_v2 = 0.0;
        for (const Vecd &v : water.particles().getVariable<Vecd>("Velocity"))
            sum_v2 += v.squaredNorm();
        rms = std::sqrt(sum_v2 / water.particles().size());
        series.stream() << t << ',' << e.kinetic << ',' << e.potential << ',' << e.elastic << ',' << e.total() << ','
                        << p_now[0] << ',' << std::accumulate(p_now.begin(), p_now.end(), 0.0) / probes << ',' << rms
                        << '\n';
        if (t < settle + 1.0 - 1e-9)
            continue;
        if (watched++ == 0)
            energy_after_settling = e.total();
        largest_energy_growth = std::max(largest_energy_growth, e.total() - energy_after_settling);
        for (std::size_t k = 0; k < probes; ++k)
            p_sums[k] += p_now[k];
    }
    series.commit();
    writeParticlesVtp(system.outputPath(setup.name + "_water.vtp"), water.particles());

    // Columns two spacings wide: a body-fitted surface layer has a particle in each.
    const auto [surface_low, surface_high] = surfaceHeightRange(water.particles(), 2.0 * dx);
    water.updateCellLinkedList();
    const ProbedSurface probed = probeSurface(water, setup.tank_size, dx, water.kernel().cutoffRadius());
    water_complex.update();
    const Real arrangement_consistency = ReduceDynamics<ArrangementGradientConsistency>(water_complex).exec();
    const Real lattice_consistency = latticeGradientConsistency(water.kernel(), dx);
    std::size_t lost = water.particlesLost();
    for (const Vecd &p : water.particles().positions()) // lost also: through a wall
        lost += !BoundingBox(Vecd::Zero(), setup.tank_size).contains(p);
    std::vector<Real> p_means(probes); // over the samples watched (the end's if none)
    for (std::size_t k = 0; k < probes; ++k)
        p_means[k] = watched > 0 ? p_sums[k] / watched : p_now[k];
    const Real p_exact = rho0 * g * depth, p_centre = p_means[0];
    const Real p_mean = std::accumulate(p_means.begin(), p_means.end(), 0.0) / probes;
    const auto [p_low, p_high] = std::minmax_element(p_means.begin(), p_means.end());
    const Real centre_error = std::abs(p_centre - p_exact) / p_exact, mean_error = std::abs(p_mean - p_exact) / p_exact;
    const Real local_error = std::max(p_exact - *p_low, *p_high - p_exact) / p_exact;
    const FluidStepStatistics &stats = stepper.statistics();
    std::cout << std::setprecision(4) << "  t = " << stepper.time() << " s in " << stats.advection_steps
              << " advection and " << stats.acoustic_steps << " acoustic steps, " << stats.list_builds
              << " cell-list builds, " << stats.seconds << " s wall\n"
              << "  bottom pressure (mean of " << watched << " samples from 1 s after settling, the end's if none; rho0 g H = "
              << p_exact << " Pa): " << p_centre << " Pa at the centre, error " << 100 * centre_error << " %; over "
              << probes << " probes every dx on the bottom, a kernel's reach from the walls, mean " << p_mean
              << " Pa, error " << 100 * mean_error << " %, from " << *p_low << " to " << *p_high << " Pa (at most "
              << 100 * local_error << " % off)\n"
              << "  pressure term divided by " << 1.0 / stepper.pressureGradientScale() << " (" << normalisation
              << " gradient consistency; the arrangement's at the end " << arrangement_consistency << ", the lattice's "
              << lattice_consistency << ")\n"
              << "  RMS speed " << rms << " m/s = " << rms / u_ref << " sqrt(gH) (aim 1e-3: "
              << (rms / u_ref < 1e-3 ? "met" : "not met") << ")\n"
              << "  free surface (wave probes every dx, a kernel's reach from the walls) at " << probed.level
              << " m, every probe within " << probed.largest_deviation / dx << " dx of it (from " << probed.low << " to "
              << probed.high << " m, a range of " << (probed.high - probed.low) / dx << " dx); top particles from "
              << surface_low << " to " << surface_high << " m, within " << (surface_high - surface_low) / dx << " dx\n"
              << "  particles lost " << lost << "; largest energy growth from 1 s after settling "
              << (watched > 0 ? std::to_string(largest_energy_growth) + " J (of " +
                                       std::to_string(energy_after_settling) + " J)"
                                 : std::string("not measured (the run ends within 1 s of the damping)"))
              << "\n";
    printFilesWritten(std::cout);
    if (!check)
        return 0;
    // The settled pressure gradient is rho0 g times the consistency the pressure term is divided
    // by over the arrangement's: the bound is 1 %, at the centre and on average over
    // the bottom, plus what that ratio leaves (nothing with the arrangement's own). The unlimited
    // Riemann dissipation damps the particle noise, which the arrangement's slow rearrangement
    // keeps feeding: the bound is the case's (the aim of 1e-3 sqrt(gH) where it holds),
    // and the total energy, sampled with that noise's kinetic-elastic exchange, may rise by no
    // more than the kinetic energy it allows. The limited dissipation is O(rho0 u^2), nothing for
    // small u: its noise stays, and the bound is three times the case's.
    const Real divided_by = 1.0 / stepper.pressureGradientScale();
    const Real pressure_bound = 0.01 + std::abs(divided_by / arrangement_consistency - 1.0);
    const Real rms_bound = (riemann_limiter ? 3.0 : 1.0) * setup.rms_bound;
    const Real noise_energy = 0.5 * rho0 * water_top.prod() * std::pow(rms_bound * u_ref, 2);
    QualityCheck quality;
    quality.expectAtMost("bottom pressure error at the centre (fraction of rho0 g H)", centre_error, pressure_bound);
    quality.expectAtMost("bottom pressure error, mean over the bottom (fraction of rho0 g H)", mean_error, pressure_bound);
    quality.expectAtMost("RMS speed / sqrt(gH)", rms / u_ref, rms_bound);
    // Flat within 0.1 dx: no probe farther than that from the surface's level.
    quality.expectAtMost("free surface (probed): largest distance from its level / dx", probed.largest_deviation / dx, 0.1);
    quality.expectAtMost("particles lost", double(lost), 0.0);
    quality.expectAtMost("energy growth from 1 s after settling (J)", largest_energy_growth, noise_energy);
    return quality.report(std::cout);
}
catch (...)
{
    return exitStatusOfCurrentException("error");
}
} // namespace bodyfit
