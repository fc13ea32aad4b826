// The bodies of the OWSC tank: water, the tank (bed, far wall and the flap's base), the piston and
// the flap, each a body of its own so that the moving ones rebuild only their own cell-linked
// lists; and the pressure sensors on the flap's front face. Initial particles either on the plain
// lattice, or body-fitted: all four relaxed together (the water against the walls, the piston and
// the flap, each solid against its own surface), written once to reload files and read back.
#pragma once

#include "fluid_particles.h"
#include "multi_body_relaxation.h"
#include <owsc_shapes.h> // the dimension's own, found on the case's include path
#include "rigid_solid.h"
#include "weakly_compressible_fluid.h"

#include <filesystem>
#include <memory>
#include <iostream>

namespace owsc
{
enum class InitialParticles
{
    lattice,
    fitted
};
inline std::string nameOf(InitialParticles kind) { return kind == InitialParticles::lattice ? "lattice" : "fitted"; }

/** The paper's sensors on the front face (Table 2), y from the still-water level, z from the
 *  flap's centre (3-D only). */
struct FlapSensor
{
    std::string name;
    Real y, z;
};
inline const std::vector<FlapSensor> flap_sensors = {
    {"PS01", -0.046, -0.468}, {"PS03", 0.050, 0.364}, {"PS05", -0.300, 0.364}, {"PS13", 0.025, 0.052}};

struct FittingSettings
{
    int relax_steps = 500;
    Real perturbation = 0.25; // of dx, before relaxing
    std::uint64_t seed = 1;
    bool regenerate = false;  // relax again even if the reload files exist
};

class OwscBodies
{
  public:
    /** h / dx, SPHinXsys's. */
    static constexpr Real default_smoothing_ratio = 1.3;

    OwscBodies(const OwscGeometry &g, Real c0, Real viscosity, int threads, Real smoothing_ratio = default_smoothing_ratio)
        : geometry(g), system(g.domain(), g.dx),
          water(system, "Water", levelSet(OwscShapes{g}.waterShape()), smoothing_ratio),
          tank(system, "Tank", levelSet(OwscShapes{g}.tankShape()), smoothing_ratio),
          piston(system, "Piston", levelSet(OwscShapes{g}.pistonShape()), smoothing_ratio),
          sensors(system, "FlapSensors", nullptr, smoothing_ratio)
    {
        system.setThreads(threads);
        if (g.flap)
            flap_ = std::make_unique<SolidBody>(system, "Flap", levelSet(OwscShapes{g}.flapShape()), smoothing_ratio);
        water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", g.rho0, c0, viscosity));
        for (SolidBody *solid : solids())
            solid->setMaterial(std::make_shared<RigidSolid>("wall", g.rho0));
        sensors.particles().resize(g.flap ? flap_sensors.size() : 0);
        for (std::size_t k = 0; k < sensors.particles().size(); ++k)
            sensors.particles().positions()[k] = g.point(g.flap_front, g.depth + flap_sensors[k].y, flap_sensors[k].z);
    }

    /** The flap; nullptr in the empty tank. */
    SolidBody *flap() { return flap_.get(); }
    std::vector<SolidBody *> solids()
    {
        std::vector<SolidBody *> all = {&tank, &piston};
        if (flap_)
            all.push_back(flap_.get());
        return all;
    }
    std::vector<SPHBody *> particleBodies()
    {
        std::vector<SPHBody *> all = {&water};
        for (SolidBody *solid : solids())
            all.push_back(solid);
        return all;
    }

    /** Lattice particles, or body-fitted ones from `folder` (made there first when missing). */
    void generate(InitialParticles kind, const std::string &folder, const FittingSettings &fitting)
    {
        for (SPHBody *body : particleBodies())
            generateLatticeParticles(*body);
        if (kind == InitialParticles::lattice)
            return;
        const auto path = [&](SPHBody *body) { return folder + "/" + body->name() + ".reload"; };
        bool have_all = !fitting.regenerate;
        for (SPHBody *body : particleBodies())
            have_all = have_all && std::filesystem::exists(path(body));
        if (!have_all)
        {
            std::filesystem::create_directories(folder);
            std::uint64_t seed = fitting.seed;
            for (SPHBody *body : particleBodies())
                perturbPositions(body->particles(), fitting.perturbation * geometry.dx, seed++);
            RelaxationOptions no_removal; // the water's mass must stay rho0 times its area
            no_removal.close_pair_interval = 0;
            MultiBodyRelaxation relaxation(particleBodies(), no_removal);
            for (int step = 0; step < fitting.relax_steps; ++step)
                relaxation.exec();
            for (SPHBody *body : particleBodies())
                writeReloadFile(path(body), body->particles(), reloadIdentityOf(*body));
            std::cout << "  body-fitted particles: " << fitting.relax_steps << " relaxation steps, written to " << folder << "\n";
        }
        for (SPHBody *body : particleBodies())
            reloadParticles(*body, path(body));
    }
    /** Fluid and wall state at rest. */
    void initialize()
    {
        initializeFluidParticles(water);
        for (SolidBody *solid : solids())
            initializeWallParticles(*solid);
    }
    std::size_t solidParticles()
    {
        std::size_t count = 0;
        for (SolidBody *solid : solids())
            count += solid->particles().size();
        return count;
    }

    OwscGeometry geometry;
    SPHSystem system;
    FluidBody water;
    SolidBody tank, piston;
    ObserverBody sensors;

  private:
    std::unique_ptr<SolidBody> flap_;
    std::shared_ptr<LevelSetShape> levelSet(std::shared_ptr<const Shape> shape) const
    {
        return std::make_shared<LevelSetShape>(shape, geometry.dx);
    }
};
} // namespace owsc
