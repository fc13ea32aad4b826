// A symmetry plane: half a symmetric set-up, its walls made symmetric (mirrorSolidAcross) and its
// fluid's mirror image kept by FluidMirror, steps as the whole set-up does, particle for particle.
#include "box_shape.h"
#include "box_tank_shape.h"
#include "fluid_particles.h"
#include "fluid_time_stepper.h"
#include "lattice_generator.h"
#include "rigid_solid.h"
#include "symmetry_plane.h"
#include "weakly_compressible_fluid.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

using namespace bodyfit;

namespace
{
constexpr Real dx = 0.05, wall = 3 * dx, g = 9.81, column_height = 0.3;
const Vecd tank_size(1.0, 0.2, 0.6);
const SymmetryPlane plane{0, 0.5, 1.0}; // x = 0.5, the half x >= 0.5 kept

/** A column of water x in [0.3, 0.7] collapsing in a closed box tank, symmetric about x = 0.5:
 *  whole, or its half x >= 0.5 (the domain then begins as far before the plane as the whole
 *  one's before the tank, so both lattices have a cell face on the plane). */
struct CollapsingColumn
{
    explicit CollapsingColumn(bool half)
        : system(domain(half), dx), water(system, "Water", waterShape(half)), walls(system, "Walls", wallShape(half)),
          images(system, "WaterMirror")
    {
        system.setThreads(1);
        water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", 1000.0, 10.0 * speed(), 0.0));
        walls.setMaterial(std::make_shared<RigidSolid>("wall", 1000.0));
        generateLatticeParticles(water);
        generateLatticeParticles(walls);
        initializeFluidParticles(water);
        initializeWallParticles(walls);
        if (half)
            mirrorSolidAcross(walls, plane, wall);
    }
    static Real speed() { return 2.0 * std::sqrt(g * column_height); }
    static BoundingBox domain(bool half)
    {
        const Real margin = wall + 2 * dx;
        Vecd lower = Vecd::Constant(-margin), upper = tank_size.array() + margin;
        if (half)
            lower[0] = plane.at - margin;
        return BoundingBox(lower, upper);
    }
    static std::shared_ptr<LevelSetShape> waterShape(bool half)
    {
        const Vecd lower(half ? plane.at : 0.3, 0.0, 0.0), upper(0.7, tank_size[1], column_height);
        return std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("Column", lower, upper), dx);
    }
    static std::shared_ptr<LevelSetShape> wallShape(bool half)
    {
        auto tank = std::make_shared<CompositeShape>("Tank");
        tank->add(boxTankShape("Box", Vecd::Zero(), tank_size, wall));
        if (half)
            tank->intersect(std::make_shared<BoxShape>("NearSide", Vecd(plane.at - wall, -1.0, -1.0), Vecd::Constant(2.0)));
        return std::make_shared<LevelSetShape>(tank, dx);
    }
    static FluidTimeStepperOptions options(bool kernel_correction = false)
    {
        FluidTimeStepperOptions o;
        o.kernel_gradient_correction = kernel_correction;
        o.gravity = -g * Vecd::Unit(2), o.reference_speed = speed();
        o.sort_every = 5; // the images are chosen again after every sorting
        return o;
    }
    SPHSystem system;
    FluidBody water;
    SolidBody walls;
    FluidBody images;
};

/** The largest distance from a particle of `half` to the nearest of `whole`'s (brute force). */
Real largestMismatch(const std::vector<Vecd> &half, const std::vector<Vecd> &whole)
{
    Real largest = 0.0;
    for (const Vecd &p : half)
    {
        Real nearest = std::numeric_limits<Real>::max();
        for (const Vecd &q : whole)
            nearest = std::min(nearest, (p - q).norm());
        largest = std::max(largest, nearest);
    }
    return largest;
}

/** The column after `time` s, the half with or without its mirror image. */
std::vector<Vecd> collapsed(bool half, bool mirrored, Real time, std::vector<Vecd> *velocities = nullptr,
                            bool kernel_correction = false)
{
    CollapsingColumn column(half);
    InnerRelation inner(column.water);
    std::vector<SPHBody *> contacts = {&column.walls};
    std::unique_ptr<FluidMirror> mirror;
    if (half && mirrored)
    {
        mirror = std::make_unique<FluidMirror>(column.water, column.images, plane);
        contacts.push_back(&column.images);
    }
    ContactRelation water_contacts(column.water, contacts);
    ComplexRelation complex(inner, water_contacts);
    FluidTimeStepper stepper(complex, CollapsingColumn::options(kernel_correction));
    if (mirror)
        stepper.addMirror(*mirror);
    stepper.advanceTo(time);
    EXPECT_GT(stepper.statistics().advection_steps, 10u); // so that the sorting ran
    if (velocities)
        *velocities = column.water.particles().getVariable<Vecd>("Velocity");
    return column.water.particles().positions();
}
} // namespace

/** Steps the whole column and its half with the image to `time`; expects the half's particles to
 *  be the whole's on its side, after a collapse that moved them by much more than rounding.
 *  Returns the whole's particles on the half's side. */
static std::vector<Vecd> expectTheHalfStepsAsTheWhole(Real time, bool kernel_correction)
{
    std::vector<Vecd> whole_velocity, half_velocity;
    const std::vector<Vecd> whole = collapsed(false, false, time, &whole_velocity, kernel_correction);
    const std::vector<Vecd> half = collapsed(true, true, time, &half_velocity, kernel_correction);
    EXPECT_EQ(2 * half.size(), whole.size());
    std::vector<Vecd> whole_kept; // the whole column's particles on the half's side
    for (const Vecd &p : whole)
        if (plane.distance(p) > 0.0)
            whole_kept.push_back(p);
    EXPECT_EQ(whole_kept.size(), half.size());
    // The column has collapsed: its particles moved by much more than rounding...
    Real fastest = 0.0;
    for (const Vecd &v : half_velocity)
        fastest = std::max(fastest, v.norm());
    EXPECT_GT(fastest, 0.5);
    // ...and the half's are the whole's, to rounding (the sums over the images run in another
    // order than over the whole's particles) grown over the steps.
    EXPECT_LT(largestMismatch(half, whole_kept), 1e-6 * dx);
    EXPECT_LT(largestMismatch(whole_kept, half), 1e-6 * dx);
    return whole_kept;
}

TEST(SymmetryPlane, TheHalfTankWithItsMirrorImageStepsAsTheWholeTankDoes)
{
    const Real time = 0.12;
    const std::vector<Vecd> whole_kept = expectTheHalfStepsAsTheWhole(time, false);
    // Without the image the particles at the plane see a void there and move otherwise, by
    // more than a spacing.
    const std::vector<Vecd> unmirrored = collapsed(true, false, time);
    EXPECT_GT(largestMismatch(unmirrored, whole_kept), 0.5 * dx);
}

// The corrected pressure term reads each neighbour's own correction matrix: an image's is its
// source's, mirrored.
TEST(SymmetryPlane, TheHalfTankStepsAsTheWholeTankDoesUnderTheKernelGradientCorrection)
{
    expectTheHalfStepsAsTheWhole(0.12, true);
}

TEST(SymmetryPlane, SolidsMirroredAcrossThePlaneAreSymmetric)
{
    CollapsingColumn whole(false), half(true);
    const auto &positions = half.walls.particles().positions();
    const auto &normals = half.walls.particles().getVariable<Vecd>("NormalDirection");
    std::size_t beyond = 0;
    for (std::size_t i = 0; i < positions.size(); ++i)
    {
        if (plane.distance(positions[i]) >= 0.0)
            continue;
        ++beyond;
        EXPECT_GE(plane.distance(positions[i]), -wall);
        // The image's source is in front of the plane, with the mirrored normal.
        const Vecd source = plane.mirrorPoint(positions[i]);
        bool found = false;
        for (std::size_t j = 0; j < positions.size() && !found; ++j)
            found = (positions[j] - source).norm() < 1e-12 && (normals[j] - plane.mirrorVector(normals[i])).norm() < 1e-12;
        EXPECT_TRUE(found) << "wall particle " << i << " at " << positions[i].transpose();
    }
    EXPECT_GT(beyond, 0u);
}

TEST(SymmetryPlane, AFluidBeyondThePlaneOrADomainShortOfItIsRefused)
{
    CollapsingColumn whole(false);
    initializeFluidParticles(whole.water);
    const auto message = [&](const SymmetryPlane &p) {
        try
        {
            FluidMirror mirror(whole.water, whole.images, p);
        }
        catch (const InputError &error)
        {
            return std::string(error.what());
        }
        return std::string();
    };
    EXPECT_NE(message(plane).find("lies beyond the symmetry plane x = 0.5"), std::string::npos) << message(plane);
    const SymmetryPlane at_the_domain{0, -0.2, 1.0};
    EXPECT_NE(message(at_the_domain).find("less than the kernel's reach"), std::string::npos) << message(at_the_domain);
    EXPECT_NE(message({3, 0.5, 1.0}).find("is not one of the 3 axes"), std::string::npos);

    CollapsingColumn half(true);
    FluidMirror mirror(half.water, half.images, plane);
    InnerRelation inner(half.water);
    ContactRelation walls_only(half.water, {&half.walls});
    ComplexRelation complex(inner, walls_only);
    FluidTimeStepper stepper(complex, CollapsingColumn::options());
    try
    {
        stepper.addMirror(mirror);
        ADD_FAILURE() << "a mirror the fluid does not see was accepted";
    }
    catch (const InputError &error)
    {
        EXPECT_NE(std::string(error.what()).find("is not among the bodies of its contact relation"), std::string::npos);
    }
}
