// The bodies of the OWSC tank: water, the tank (bed, far wall and the flap's base), the piston and
// the flap, each a body of its own so that the moving ones rebuild only their own cell-linked
// lists; and the pressure sensors on the flap's front face. Initial particles either on the plain
// lattice, or body-fitted: all four relaxed together (the water against the walls, the piston and
// the flap, each solid against its own surface), written once to reload files and read back.
#pragma once

#include "fitted_start.h"
#include "level_set_shape.h"
#include "owsc_geometry.h"
#include "sph_body.h"

#include <memory>
#include <string>
#include <vector>

namespace bodyfit::owsc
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

class OwscBodies
{
  public:
    /** h / dx, SPHinXsys's. */
    static constexpr Real default_smoothing_ratio = 1.3;

    OwscBodies(const OwscGeometry &g, Real c0, Real viscosity, int threads, Real smoothing_ratio = default_smoothing_ratio);

    /** The body of the water's mirror image in the centre plane; nullptr but in the half tank. */
    FluidBody *waterImages() { return water_images_.get(); }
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

    /** Lattice particles, or body-fitted ones of all four bodies from `folder` (fitOrReload). */
    void generate(InitialParticles kind, const std::string &folder, const FittingSettings &fitting);
    /** Fluid and wall state at rest; in the half tank, the solids' particles beyond the centre
     *  plane the images of those in front of it. */
    void initialize();
    std::size_t solidParticles();

    OwscGeometry geometry;
    SPHSystem system;
    FluidBody water;
    SolidBody tank, piston;
    ObserverBody sensors;

  private:
    std::unique_ptr<SolidBody> flap_;
    std::unique_ptr<FluidBody> water_images_;
};
} // namespace bodyfit::owsc
