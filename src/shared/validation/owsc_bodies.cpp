#include "owsc_bodies.h"
#include "fluid_particles.h"
#include "lattice_generator.h"
#include "owsc_shapes.h"
#include "rigid_solid.h"
#include "weakly_compressible_fluid.h"

#include <cmath>
#include <iostream>
#include <sstream>

namespace bodyfit::owsc
{
namespace
{
std::shared_ptr<LevelSetShape> levelSetOf(const OwscGeometry &g, std::shared_ptr<const Shape> shape)
{
    return std::make_shared<LevelSetShape>(shape, g.dx);
}
} // namespace

OwscBodies::OwscBodies(const OwscGeometry &g, Real c0, Real viscosity, int threads, Real smoothing_ratio)
    : geometry(g), system(g.domain(), g.dx),
      water(system, "Water", levelSetOf(g, OwscShapes{g}.waterShape()), smoothing_ratio),
      tank(system, "Tank", levelSetOf(g, OwscShapes{g}.tankShape()), smoothing_ratio),
      piston(system, "Piston", levelSetOf(g, OwscShapes{g}.pistonShape()), smoothing_ratio),
      sensors(system, "FlapSensors", nullptr, smoothing_ratio)
{
    system.setThreads(threads);
    if (g.flap)
        flap_ = std::make_unique<SolidBody>(system, "Flap", levelSetOf(g, OwscShapes{g}.flapShape()), smoothing_ratio);
    water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", g.rho0, c0, viscosity));
    if (g.half)
        water_images_ = std::make_unique<FluidBody>(system, "WaterMirror", nullptr, smoothing_ratio);
    for (SolidBody *solid : solids())
        solid->setMaterial(std::make_shared<RigidSolid>("wall", g.rho0));
    sensors.particles().resize(g.flap ? flap_sensors.size() : 0);
    // In the half tank a sensor in the other half reads what its image in this half does.
    for (std::size_t k = 0; k < sensors.particles().size(); ++k)
        sensors.particles().positions()[k] =
            g.point(g.flap_front, g.depth + flap_sensors[k].y, g.half ? std::abs(flap_sensors[k].z) : flap_sensors[k].z);
}

void OwscBodies::generate(InitialParticles kind, const std::string &folder, const FittingSettings &fitting)
{
    for (SPHBody *body : particleBodies())
        generateLatticeParticles(*body);
    if (kind == InitialParticles::lattice)
        return;
    std::ostringstream set_up;
    set_up << "owsc flap " << bool(geometry.flap) << (geometry.half ? " half tank" : "");
    if (fitOrReload(particleBodies(), folder, fitting, set_up.str()))
        std::cout << "  body-fitted particles: " << fitting.relax_steps << " relaxation steps, written to " << folder << "\n";
}

void OwscBodies::initialize()
{
    initializeFluidParticles(water);
    for (SolidBody *solid : solids())
    {
        initializeWallParticles(*solid);
        if (geometry.half) // after the normals, which the images take mirrored
            mirrorSolidAcross(*solid, geometry.centrePlane(), geometry.wall);
    }
}

std::size_t OwscBodies::solidParticles()
{
    std::size_t count = 0;
    for (SolidBody *solid : solids())
        count += solid->particles().size();
    return count;
}
} // namespace bodyfit::owsc
