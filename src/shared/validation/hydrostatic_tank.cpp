#include "hydrostatic_tank.h"
#include "number_text.h"
#include "box_shape.h"
#include "composite_shape.h"
#include "fluid_input_checks.h"
#include "fluid_particles.h"
#include "lattice_generator.h"
#include "level_set_shape.h"
#include "rigid_solid.h"
#include "weakly_compressible_fluid.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace bodyfit
{
namespace po = boost::program_options;

namespace
{
const std::map<std::string, PressureGradientNormalisation> normalisations = {
    {"none", PressureGradientNormalisation::none},
    {"lattice", PressureGradientNormalisation::lattice},
    {"arrangement", PressureGradientNormalisation::arrangement}};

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

std::shared_ptr<LevelSetShape> tankWalls(const Vecd &tank_size, Real dx)
{
    const Real wall = 4.0 * dx;
    auto tank = std::make_shared<CompositeShape>("Tank");
    tank->add(std::make_shared<BoxShape>("Outer", Vecd::Constant(-wall), tank_size.array() + wall));
    tank->subtract(std::make_shared<BoxShape>("Inner", Vecd::Zero(), tank_size));
    return std::make_shared<LevelSetShape>(tank, dx);
}

Vecd waterTop(const Vecd &tank_size)
{
    return tank_size - (tank_size[Dimensions - 1] - HydrostaticTank::depth) * Vecd::Unit(Dimensions - 1);
}
} // namespace

HydrostaticTankCommandLine::HydrostaticTankCommandLine(const HydrostaticTankSetup &setup)
    : FluidCaseCommandLine("Hydrostatic tank: water 1 m deep settling under gravity (H/dx = --resolution).",
                           setup.resolution, "output/" + setup.name, setup.end_time, "s", 0.5)
{
    HydrostaticTankOptions &o = options_;
    o.settle = 0.5 * setup.end_time;
    addOptions()                                                                                           //
        ("settle", po::value<double>(&o.settle)->default_value(o.settle), "seconds of damping the whole fluid") //
        ("perturbation", po::value<double>(&o.fitting.perturbation)->default_value(o.fitting.perturbation),
         "random displacement of the lattice in dx before relaxing")                                          //
        ("relax-steps", po::value<int>(&o.fitting.relax_steps)->default_value(o.fitting.relax_steps),
         "relaxation steps of water and walls together (0: start from the lattice)")                         //
        ("regenerate", po::bool_switch(&o.fitting.regenerate),
         "relax the body-fitted particles again even if their files exist")                                   //
        ("skin", po::value<double>(&o.skin)->default_value(o.skin),
         "neighbour skin in dx (0: rebuild the cell lists every advection step)")                             //
        ("c0-factor", po::value<double>(&o.c0_factor)->default_value(o.c0_factor), "c0 / sqrt(gH)")           //
        ("gradient-normalisation", po::value<std::string>(&o.normalisation)->default_value(o.normalisation),
         "divide the pressure term by the gradient consistency of the particles' arrangement, of the lattice, or "
         "none (arrangement|lattice|none)") //
        ("riemann-limiter", po::value<bool>(&o.riemann_limiter)->default_value(o.riemann_limiter),
         "limit the Riemann solver's velocity-jump dissipation as the flows do (its particle noise is then left "
         "undamped, and for some arrangements grows after the settling)");
}

void HydrostaticTankCommandLine::checkCaseOptions()
{
    HydrostaticTankOptions &o = options_;
    o.run = FluidCaseCommandLine::options(), o.fluid = fluidOptions();
    o.fitting.seed = o.run.seed;
    if (!(o.fluid.end_time > o.settle) || !(o.settle >= 0.0) || !(o.skin >= 0.0) || !std::isfinite(o.skin) ||
        o.fitting.relax_steps < 0)
        throw InputError("--end-time must exceed --settle >= 0, --skin and --relax-steps must be finite and >= 0");
    if (!(o.fitting.perturbation >= 0.0 && o.fitting.perturbation <= 0.5))
        throw InputError("--perturbation must lie in [0, 0.5] (of dx; more moves particles past their neighbours), got " +
                         shortNumber(o.fitting.perturbation));
    if (o.fitting.relax_steps == 0 && !values()["perturbation"].defaulted())
        throw InputError("--perturbation perturbs the lattice before the relaxation, and --relax-steps 0 starts from the "
                         "lattice itself: give --relax-steps, or leave --perturbation out");
    if (!(o.c0_factor > 0.0 && o.c0_factor <= 100.0))
        throw InputError("--c0-factor must lie in (0, 100] (c0 / sqrt(gH); above 100 the acoustic steps are far smaller "
                         "than weak compressibility needs), got " + shortNumber(o.c0_factor));
    if (!normalisations.count(o.normalisation))
        throw InputError("--gradient-normalisation must be arrangement, lattice or none, not '" + o.normalisation + "'");
    if (o.fluid.check && o.fluid.end_time < o.settle + 1.5)
        throw InputError("--check needs --end-time at least 1.5 s after --settle (the energy is watched from 1 s after)");
}

HydrostaticTank::HydrostaticTank(const HydrostaticTankSetup &s, const HydrostaticTankOptions &options)
    : setup(s), dx(depth / options.run.resolution), water_top(waterTop(s.tank_size)),
      system(BoundingBox(Vecd::Constant(-4.0 * dx - 2 * dx), s.tank_size.array() + 4.0 * dx + 2 * dx), dx),
      water(system, "Water", std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("Water", Vecd::Zero(), water_top), dx),
            smoothing_ratio),
      walls(system, "Walls", tankWalls(s.tank_size, dx), smoothing_ratio), probes(system, "BottomProbe", nullptr, smoothing_ratio)
{
    system.setThreads(options.run.threads);
    water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", rho0, options.c0_factor * speedScale(), viscosity));
    walls.setMaterial(std::make_shared<RigidSolid>("wall", rho0));
    generateLatticeParticles(water);
    generateLatticeParticles(walls);
    std::vector<Vecd> points{0.5 * water_top - 0.5 * depth * Vecd::Unit(Dimensions - 1)};
    const std::vector<Vecd> grid = bottomGrid(s.tank_size, dx, water.kernel().cutoffRadius());
    if (grid.empty())
        throw InputError("--resolution " + std::to_string(options.run.resolution) + ": the tank is narrower than the two "
                         "kernel reaches (" + std::to_string(2.0 * water.kernel().cutoffRadius()) + " m) that keep the "
                         "bottom's probes from its side walls; take a finer --resolution");
    points.insert(points.end(), grid.begin(), grid.end());
    // Read a kernel's reach above the bottom, where the probe's support lies wholly in the water,
    // and carried down to it by the interpolated height (HydrostaticTankRecord); on the bottom
    // itself the support is cut by the wall.
    for (Vecd &point : points)
        point[Dimensions - 1] = water.kernel().cutoffRadius();
    probes.particles().resize(points.size());
    std::copy(points.begin(), points.end(), probes.particles().positions().begin());
}

void HydrostaticTank::printEstimate(const HydrostaticTankOptions &options) const
{
    const Real c0 = options.c0_factor * speedScale();
    const FluidRunEstimate estimate(water.particles().size() + walls.particles().size(), options.fluid.end_time, c0,
                                    speedScale(), water.kernel().smoothingLength());
    std::cout << setup.name << ": dx = " << dx << " m, " << water.particles().size() << " water and "
              << walls.particles().size() << " wall particles, c0 = " << c0 << " m/s, about "
              << std::llround(estimate.acoustic_steps) << " acoustic steps for " << options.fluid.end_time << " s, about "
              << estimate.bytes / 1e6 << " MB, about " << std::llround(estimate.seconds() / 60.0) << " min on 2 cores\n";
    estimate.requireMemory();
}

void HydrostaticTank::startAtRest(const HydrostaticTankOptions &options)
{
    requireWeakCompressibility(water.material<WeaklyCompressibleFluid>(), speedScale()); // before relaxing
    system.setOutputFolder(options.run.output);
    if (options.fitting.relax_steps > 0)
    {
        std::ostringstream set_up;
        set_up << std::setprecision(17) << "hydrostatic tank " << setup.tank_size.transpose();
        const std::string folder = options.run.output + "/fitted_particles_dx" + std::to_string(dx);
        if (fitOrReload({&water, &walls}, folder, options.fitting, set_up.str()))
            std::cout << "  body-fitted particles: " << options.fitting.relax_steps << " relaxation steps, written to "
                      << folder << "\n";
    }
    // rho/rho0 = 1 + a (H - y'), a = g / c0^2, with the mass below kept.
    const Real u_ref = speedScale(), a = g / (options.c0_factor * options.c0_factor * u_ref * u_ref);
    for (Vecd &p : water.particles().positions())
        p[Dimensions - 1] = std::log((1.0 + a * depth) / (1.0 + a * (depth - p[Dimensions - 1]))) / a;
    initializeFluidParticles(water);
    initializeWallParticles(walls);
    if (options.skin > 0.0)
        water.setNeighbourSkin(options.skin * dx);
}

FluidTimeStepperOptions HydrostaticTank::stepperOptions(const HydrostaticTankOptions &options) const
{
    FluidTimeStepperOptions stepper;
    stepper.gravity = gravity();
    stepper.reference_speed = speedScale();
    stepper.gradient_normalisation = normalisations.at(options.normalisation);
    stepper.riemann_limiter = options.riemann_limiter;
    return stepper;
}
} // namespace bodyfit
