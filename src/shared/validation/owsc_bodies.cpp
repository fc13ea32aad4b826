#include "owsc_bodies.h"
#include "atomic_file.h"
#include "body_output.h"
#include "fluid_particles.h"
#include "lattice_generator.h"
#include "multi_body_relaxation.h"
#include "owsc_shapes.h"
#include "particle_output.h"
#include "particle_reload.h"
#include "rigid_solid.h"
#include "weakly_compressible_fluid.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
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
      sensors(system, "FlapSensors", nullptr, smoothing_ratio), c0_(c0), viscosity_(viscosity),
      smoothing_ratio_(smoothing_ratio), threads_(threads)
{
    system.setThreads(threads);
    if (g.flap)
        flap_ = std::make_unique<SolidBody>(system, "Flap", levelSetOf(g, OwscShapes{g}.flapShape()), smoothing_ratio);
    water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", g.rho0, c0, viscosity));
    for (SolidBody *solid : solids())
        solid->setMaterial(std::make_shared<RigidSolid>("wall", g.rho0));
    sensors.particles().resize(g.flap ? flap_sensors.size() : 0);
    for (std::size_t k = 0; k < sensors.particles().size(); ++k)
        sensors.particles().positions()[k] = g.point(g.flap_front, g.depth + flap_sensors[k].y, flap_sensors[k].z);
}

namespace
{
/** What made a folder's body-fitted particles: reused only when it is the same. */
std::string fittingKey(const OwscGeometry &g, const FittingSettings &fitting, Real smoothing_ratio)
{
    std::ostringstream key;
    key << std::setprecision(17) << "dx " << g.dx << "\nflap " << g.flap << "\nsmoothing_ratio " << smoothing_ratio
        << "\nrelax_steps " << fitting.relax_steps << "\nperturbation " << fitting.perturbation << "\nseed " << fitting.seed
        << "\n";
    return key.str();
}

std::string fileText(const std::string &path)
{
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
} // namespace

void OwscBodies::generate(InitialParticles kind, const std::string &folder, const FittingSettings &fitting)
{
    for (SPHBody *body : particleBodies())
        generateLatticeParticles(*body);
    if (kind == InitialParticles::lattice)
        return;
    const auto path = [&](SPHBody *body) { return folder + "/" + body->name() + ".reload"; };
    const std::string key_path = folder + "/fitting.txt", key = fittingKey(geometry, fitting, smoothing_ratio_);
    bool have_all = !fitting.regenerate && fileText(key_path) == key;
    for (SPHBody *body : particleBodies())
        have_all = have_all && std::filesystem::exists(path(body));
    if (!have_all)
    {
        createDirectories(folder);
        std::filesystem::remove(key_path); // the folder's files are not whole again until it is rewritten
        OwscBodies fitted(geometry, c0_, viscosity_, threads_, smoothing_ratio_);
        std::uint64_t seed = fitting.seed;
        for (SPHBody *body : fitted.particleBodies())
        {
            generateLatticeParticles(*body);
            perturbPositions(body->particles(), fitting.perturbation * geometry.dx, seed++);
        }
        RelaxationOptions no_removal; // the water's mass must stay rho0 times its area
        no_removal.close_pair_interval = 0;
        MultiBodyRelaxation relaxation(fitted.particleBodies(), no_removal);
        for (int step = 0; step < fitting.relax_steps; ++step)
            relaxation.exec();
        for (SPHBody *body : fitted.particleBodies())
            writeReloadFile(path(body), body->particles(), reloadIdentityOf(*body));
        AtomicFileWriter key_file(key_path);
        key_file.stream() << key;
        key_file.commit();
        std::cout << "  body-fitted particles: " << fitting.relax_steps << " relaxation steps, written to " << folder << "\n";
    }
    // Relaxation keeps every particle and its lattice volume: a file that does not is not ours.
    const Real cell_volume = std::pow(geometry.dx, Dimensions);
    for (SPHBody *body : particleBodies())
    {
        const std::size_t lattice_count = body->particles().size();
        reloadParticles(*body, path(body));
        const std::string problem = "'" + path(body) + "' (body-fitted particles of " + body->name() + ") ";
        if (body->particles().size() != lattice_count)
            throw InputError(problem + "holds " + std::to_string(body->particles().size()) + " particles, the body's lattice " +
                             std::to_string(lattice_count) + ": it was changed or made otherwise; run with --regenerate");
        for (const Real volume : body->particles().volumes())
            if (!(std::abs(volume / cell_volume - 1.0) <= 1e-9))
                throw InputError(problem + "holds a particle volume of " + std::to_string(volume) + ", not the lattice's " +
                                 std::to_string(cell_volume) + ": it was changed or made otherwise; run with --regenerate");
    }
}

void OwscBodies::initialize()
{
    initializeFluidParticles(water);
    for (SolidBody *solid : solids())
        initializeWallParticles(*solid);
}

std::size_t OwscBodies::solidParticles()
{
    std::size_t count = 0;
    for (SolidBody *solid : solids())
        count += solid->particles().size();
    return count;
}
} // namespace bodyfit::owsc
