#include "fluid_particles.h"
#include "weakly_compressible_fluid.h"

#include <algorithm>
#include <cmath>

namespace bodyfit
{
namespace
{
void atRest(std::vector<Real> &values) { std::fill(values.begin(), values.end(), 0.0); }
void atRest(std::vector<Vecd> &values) { std::fill(values.begin(), values.end(), Vecd::Zero()); }
} // namespace

void initializeFluidParticles(SPHBody &fluid)
{
    const auto &material = fluid.material<WeaklyCompressibleFluid>();
    BaseParticles &particles = fluid.particles();
    if (particles.size() == 0)
        throw InputError("fluid body '" + fluid.name() + "' has no particles");
    const Real rho0 = material.referenceDensity();
    auto &mass = particles.registerVariable<Real>("Mass", 0.0);
    auto &density = particles.registerVariable<Real>("Density", rho0);
    // At rest whatever ran before: relaxation leaves its own "Acceleration" behind.
    atRest(particles.registerVariable<Real>("Pressure", 0.0));
    atRest(particles.registerVariable<Real>("DensityChangeRate", 0.0));
    atRest(particles.registerVariable<Vecd>("Velocity", Vecd::Zero()));
    atRest(particles.registerVariable<Vecd>("Acceleration", Vecd::Zero()));
    atRest(particles.registerVariable<Vecd>("PriorAcceleration", Vecd::Zero()));
    const auto &volume = particles.volumes();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!(volume[i] > 0.0) || !std::isfinite(volume[i]))
            throw InputError("fluid body '" + fluid.name() + "': particle " + std::to_string(i) +
                             " has no volume, so no mass");
        mass[i] = rho0 * volume[i];
        density[i] = rho0;
    }
}

void initializeWallParticles(SPHBody &wall)
{
    const LevelSetShape &shape = wall.shape();
    BaseParticles &particles = wall.particles();
    if (particles.size() == 0)
        throw InputError("wall body '" + wall.name() + "' has no particles");
    atRest(particles.registerVariable<Vecd>("Velocity", Vecd::Zero()));
    atRest(particles.registerVariable<Vecd>("Acceleration", Vecd::Zero()));
    auto &normal = particles.registerVariable<Vecd>("NormalDirection", Vecd::Zero());
    const auto &positions = particles.positions();
    // The exact shape's normal where it knows one: the level set's is undefined near the middle
    // of a wall a few dx thick, which the second layer of wall particles can reach.
    const Real band = 4.0 * wall.dx();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        Vecd n;
        shape.exactShape().signedDistanceAndNormalWithin(positions[i], band, n);
        normal[i] = n.squaredNorm() > 0.25 ? Vecd(n.normalized()) : shape.normal(positions[i]);
    }
}

WallVariables::WallVariables(SPHBody &wall, const std::string &needed_by)
    : volume(wall.particles().volumes()), velocity(wall.particles().getVariable<Vecd>("Velocity", needed_by)),
      acceleration(wall.particles().getVariable<Vecd>("Acceleration", needed_by)),
      normal(wall.particles().getVariable<Vecd>("NormalDirection", needed_by))
{
}
} // namespace bodyfit
