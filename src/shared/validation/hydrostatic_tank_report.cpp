#include "hydrostatic_tank_report.h"
#include "arrangement_gradient_consistency.h"
#include "free_surface_elevation.h"
#include "lattice_gradient_consistency.h"
#include "particle_output.h"
#include "run_summary.h"
#include "written_files.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <string>

namespace bodyfit
{
namespace
{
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

/** The free-surface elevations the wave probe (FreeSurfaceElevation) reads above the bottom
 *  probes (but the first, the centre, which the grid holds too): their level (mean), lowest,
 *  highest, and the largest distance of one from the level. */
struct ProbedSurface
{
    Real level, low, high, largest_deviation;
};

/** Reads the fluid's cell-linked list, which must be current. */
ProbedSurface probeSurface(HydrostaticTank &tank)
{
    std::vector<Real> elevations;
    const auto &points = tank.probes.particles().positions();
    for (std::size_t k = 1; k < points.size(); ++k)
        elevations.push_back(FreeSurfaceElevation(tank.water, points[k]).measure());
    const auto [low, high] = std::minmax_element(elevations.begin(), elevations.end());
    const Real level = std::accumulate(elevations.begin(), elevations.end(), 0.0) / Real(elevations.size());
    return {level, *low, *high, std::max(level - *low, *high - level)};
}
} // namespace

HydrostaticTankRecord::HydrostaticTankRecord(HydrostaticTank &tank, ContactRelation &probes_water,
                                             const HydrostaticTankOptions &options)
    : tank_(tank), options_(options), pressure_(probes_water, "Pressure"), height_(probes_water, "Position"),
      energy_(tank.water, tank.gravity()), series_(tank.system.outputPath(tank.setup.name + "_series.csv")),
      p_now_(tank.probes.particles().size(), 0.0), p_sums_(p_now_.size(), 0.0)
{
    series_.stream() << "time,kinetic,potential,elastic,total,bottom_pressure,bottom_pressure_mean,rms_speed\n"
                     << std::setprecision(10);
}

void HydrostaticTankRecord::sample(Real t)
{
    // A probe's pressure is the Shepard-interpolated one carried down to the bottom by rho0 g
    // times the height it stands for (the kernel-weighted height of the particles it sees).
    pressure_.exec();
    height_.exec();
    const FluidEnergyParts e = energy_.exec();
    const Real rho0 = HydrostaticTank::rho0, g = HydrostaticTank::g;
    const std::size_t probes = p_now_.size();
    for (std::size_t k = 0; k < probes; ++k)
        p_now_[k] = pressure_.value(k) + rho0 * g * height_.value(k)[Dimensions - 1];
    Real sum_v2 = 0.0;
    for (const Vecd &v : tank_.water.particles().getVariable<Vecd>("Velocity"))
        sum_v2 += v.squaredNorm();
    rms_ = std::sqrt(sum_v2 / tank_.water.particles().size());
    series_.stream() << t << ',' << e.kinetic << ',' << e.potential << ',' << e.elastic << ',' << e.total() << ','
                     << p_now_[0] << ',' << std::accumulate(p_now_.begin(), p_now_.end(), 0.0) / probes << ',' << rms_
                     << '\n';
    if (t < options_.settle + 1.0 - 1e-9)
        return;
    if (watched_++ == 0)
        energy_after_settling_ = e.total();
    largest_energy_growth_ = std::max(largest_energy_growth_, e.total() - energy_after_settling_);
    for (std::size_t k = 0; k < probes; ++k)
        p_sums_[k] += p_now_[k];
}

int HydrostaticTankRecord::report(const FluidTimeStepper &stepper, ComplexRelation &water_complex)
{
    series_.commit();
    FluidBody &water = tank_.water;
    const Real dx = tank_.dx, rho0 = HydrostaticTank::rho0, g = HydrostaticTank::g, depth = HydrostaticTank::depth;
    const Real u_ref = tank_.speedScale();
    writeParticlesVtp(tank_.system.outputPath(tank_.setup.name + "_water.vtp"), water.particles());

    // Columns two spacings wide: a body-fitted surface layer has a particle in each.
    const auto [surface_low, surface_high] = surfaceHeightRange(water.particles(), 2.0 * dx);
    water.updateCellLinkedList();
    const ProbedSurface probed = probeSurface(tank_);
    water_complex.update();
    const Real arrangement_consistency = ReduceDynamics<ArrangementGradientConsistency>(water_complex).exec();
    const Real lattice_consistency = latticeGradientConsistency(water.kernel(), dx);
    std::size_t lost = water.particlesLost();
    for (const Vecd &p : water.particles().positions()) // lost also: through a wall
        lost += !BoundingBox(Vecd::Zero(), tank_.setup.tank_size).contains(p);
    const std::size_t probes = p_now_.size();
    std::vector<Real> p_means(probes); // over the samples watched (the end's if none)
    for (std::size_t k = 0; k < probes; ++k)
        p_means[k] = watched_ > 0 ? p_sums_[k] / watched_ : p_now_[k];
    const Real p_exact = rho0 * g * depth, p_centre = p_means[0];
    const Real p_mean = std::accumulate(p_means.begin(), p_means.end(), 0.0) / probes;
    const auto [p_low, p_high] = std::minmax_element(p_means.begin(), p_means.end());
    const Real centre_error = std::abs(p_centre - p_exact) / p_exact, mean_error = std::abs(p_mean - p_exact) / p_exact;
    const Real local_error = std::max(p_exact - *p_low, *p_high - p_exact) / p_exact;
    const FluidStepStatistics &stats = stepper.statistics();
    std::cout << std::setprecision(4) << "  t = " << stepper.time() << " s in " << stats.advection_steps
              << " advection and " << stats.acoustic_steps << " acoustic steps, " << stats.list_builds
              << " cell-list builds, " << stats.seconds << " s wall\n"
              << "  bottom pressure (mean of " << watched_ << " samples from 1 s after settling, the end's if none; rho0 g H = "
              << p_exact << " Pa): " << p_centre << " Pa at the centre, error " << 100 * centre_error << " %; over "
              << probes << " probes every dx on the bottom, a kernel's reach from the walls, mean " << p_mean
              << " Pa, error " << 100 * mean_error << " %, from " << *p_low << " to " << *p_high << " Pa (at most "
              << 100 * local_error << " % off)\n"
              << "  pressure term divided by " << 1.0 / stepper.pressureGradientScale() << " (" << options_.normalisation
              << " gradient consistency; the arrangement's at the end " << arrangement_consistency << ", the lattice's "
              << lattice_consistency << ")\n"
              << "  RMS speed " << rms_ << " m/s = " << rms_ / u_ref << " sqrt(gH) (aim 1e-3: "
              << (rms_ / u_ref < 1e-3 ? "met" : "not met") << ")\n"
              << "  free surface (wave probes every dx, a kernel's reach from the walls) at " << probed.level
              << " m, every probe within " << probed.largest_deviation / dx << " dx of it (from " << probed.low << " to "
              << probed.high << " m, a range of " << (probed.high - probed.low) / dx << " dx); top particles from "
              << surface_low << " to " << surface_high << " m, within " << (surface_high - surface_low) / dx << " dx\n"
              << "  particles lost " << lost << "; largest energy growth from 1 s after settling "
              << (watched_ > 0 ? std::to_string(largest_energy_growth_) + " J (of " +
                                        std::to_string(energy_after_settling_) + " J)"
                                  : std::string("not measured (the run ends within 1 s of the damping)"))
              << "\n";
    printFilesWritten(std::cout);
    if (!options_.fluid.check)
        return 0;
    // The settled pressure gradient is rho0 g times the consistency the pressure term is divided
    // by over the arrangement's: the bound is the case's (the aim of 1 % where it holds), at the
    // centre and on average over the bottom, plus what that ratio leaves (nothing with the
    // arrangement's own). The unlimited Riemann
    // dissipation damps the particle noise, which the arrangement's slow rearrangement keeps
    // feeding: the bound is the case's (the aim of 1e-3 sqrt(gH) where it holds), and the total
    // energy, sampled with that noise's kinetic-elastic exchange, may rise by no more than the
    // kinetic energy it allows. The limited dissipation is O(rho0 u^2), nothing for small u: its
    // noise stays, and the bound is three times the case's.
    const Real divided_by = 1.0 / stepper.pressureGradientScale();
    const Real pressure_bound = tank_.setup.pressure_bound + std::abs(divided_by / arrangement_consistency - 1.0);
    const Real rms_bound = (options_.riemann_limiter ? 3.0 : 1.0) * tank_.setup.rms_bound;
    const Real noise_energy = 0.5 * rho0 * tank_.water_top.prod() * std::pow(rms_bound * u_ref, 2);
    QualityCheck quality;
    quality.expectAtMost("bottom pressure error at the centre (fraction of rho0 g H)", centre_error, pressure_bound);
    quality.expectAtMost("bottom pressure error, mean over the bottom (fraction of rho0 g H)", mean_error, pressure_bound);
    quality.expectAtMost("RMS speed / sqrt(gH)", rms_ / u_ref, rms_bound);
    // Flat within 0.1 dx: no probe farther than that from the surface's level.
    quality.expectAtMost("free surface (probed): largest distance from its level / dx", probed.largest_deviation / dx, 0.1);
    quality.expectAtMost("particles lost", double(lost), 0.0);
    quality.expectAtMost("energy growth from 1 s after settling (J)", largest_energy_growth_, noise_energy);
    return quality.report(std::cout);
}
} // namespace bodyfit
