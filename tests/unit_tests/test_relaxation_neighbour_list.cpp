// The relaxation's shortcuts change no result beyond rounding: its Verlet list finds the pairs
// the cell list finds, and surface bounding leaves alone only particles it would not move.
#include "icosphere.h"
#include "lattice_generator.h"
#include "particle_sorting.h"
#include "relaxation_step.h"
#include "triangle_mesh_shape.h"

#include <gtest/gtest.h>

#include <random>

using namespace bodyfit;

namespace
{
struct PerturbedSphere
{
    const Real dx = 1.0;
    SPHSystem system{BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx};
    SPHBody body{system, "sphere",
                 std::make_shared<LevelSetShape>(std::make_shared<TriangleMeshShape>("sphere", makeIcosphere(6.0, 4)), dx)};
    PerturbedSphere()
    {
        generateLatticeParticles(body);
        perturbPositions(body.particles(), 0.25 * dx, 5);
    }
};

std::vector<Vecd> relaxed(Real skin, int steps)
{
    PerturbedSphere sphere;
    InnerRelation inner(sphere.body);
    RelaxationOptions options;
    options.neighbour_skin = skin;
    RelaxationStep relaxation(inner, options);
    for (int step = 0; step < steps; ++step)
        relaxation.exec();
    if (skin > 0.0)
        EXPECT_LT(relaxation.neighbourList()->builds(), std::size_t(steps)); // it served several steps
    return sphere.body.particles().positions();
}
} // namespace

// A pair the list missed would change a particle's step by a whole kernel gradient, some 10^-2 dx;
// the order of the sums changes only the last bits.
TEST(RelaxationNeighbourList, RelaxesAsTheCellListDoes)
{
    const std::vector<Vecd> with_list = relaxed(0.3, 30), with_cells = relaxed(0.0, 30);
    ASSERT_EQ(with_list.size(), with_cells.size());
    Real largest = 0.0;
    for (std::size_t i = 0; i < with_list.size(); ++i)
        largest = std::max(largest, (with_list[i] - with_cells[i]).norm());
    EXPECT_LT(largest, 1e-9);
}

TEST(RelaxationNeighbourList, RejectsANegativeSkin)
{
    PerturbedSphere sphere;
    InnerRelation inner(sphere.body);
    RelaxationOptions options;
    options.neighbour_skin = -0.1;
    EXPECT_THROW(RelaxationStep(inner, options), InputError);
}

// Particles moved by up to `moved` after their phi was probed: bounding with the deep ones left
// alone puts every particle exactly where bounding with every particle probed does.
TEST(SurfaceBounding, SkippingDeepParticlesMovesNoParticleDifferently)
{
    PerturbedSphere sphere;
    BaseParticles &particles = sphere.body.particles();
    auto &phi = particles.registerVariable<Real>("PhiBefore", 0.0);
    const LevelSet &level_set = sphere.body.shape().levelSet();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        Vecd normal;
        level_set.probe(particles.positions()[i], phi[i], normal);
    }
    const Real moved = 0.1 * sphere.dx;
    std::mt19937_64 random(9);
    std::uniform_real_distribution<Real> unit(-1.0, 1.0);
    for (Vecd &p : particles.positions())
        p += moved * Vecd(unit(random), unit(random), unit(random)).normalized();
    const std::vector<Vecd> start = particles.positions();

    SimpleDynamics<SurfaceBounding> bounding(sphere.body);
    bounding.exec();
    const std::vector<Vecd> probing_all = particles.positions();
    particles.positions() = start;
    bounding.skipDeepParticles(&phi, moved);
    bounding.exec();
    EXPECT_TRUE(particles.positions() == probing_all);
    std::size_t moved_by_bounding = 0, skipped = 0;
    for (std::size_t i = 0; i < start.size(); ++i)
    {
        moved_by_bounding += probing_all[i] != start[i];
        skipped += phi[i] < -bounding.surfaceLayerDepth() - 3.0 * moved;
    }
    EXPECT_GT(moved_by_bounding, 100u); // the test bounds a real surface layer
    EXPECT_GT(skipped, start.size() / 3); // and skips most of the interior
}

// Between measurements the acceleration probes the level set only where a particle may have come
// within the kernel's reach of the surface: every particle moves exactly as with all of them
// probed, across a reordering of the particles, and a particle left unprobed holds in Phi an upper
// bound of its phi, below -2h.
TEST(RelaxationAcceleration, ProbingNearTheSurfaceOnlyMovesEveryParticleAsProbingAllDoes)
{
    struct Run
    {
        std::vector<Vecd> positions;
        std::vector<Real> phi, exact_phi;
    };
    const auto run = [](bool near_surface_only) {
        PerturbedSphere sphere;
        InnerRelation inner(sphere.body);
        RelaxationStep relaxation(inner);
        relaxation.probeNearSurfaceOnly(near_surface_only);
        for (int step = 0; step < 40; ++step)
        {
            if (step == 20)
            {
                sortParticlesAlongMortonCurve(sphere.body);
                relaxation.particlesReordered();
            }
            relaxation.exec();
        }
        relaxation.updateConfiguration();
        relaxation.computeAcceleration();
        Run result;
        const BaseParticles &particles = sphere.body.particles();
        result.positions = particles.positions();
        result.phi = particles.getVariable<Real>("Phi");
        for (const Vecd &p : result.positions)
        {
            Real phi;
            Vecd normal;
            LevelSet::Stencil stencil; // as the acceleration probes: the interpolation alone
            sphere.body.shape().levelSet().probe(p, phi, normal, &stencil);
            result.exact_phi.push_back(phi);
        }
        return result;
    };
    const Run all = run(false), near = run(true);
    ASSERT_EQ(all.positions.size(), near.positions.size());
    for (std::size_t i = 0; i < all.positions.size(); ++i)
        ASSERT_EQ(all.positions[i], near.positions[i]) << "particle " << i;
    EXPECT_EQ(all.phi, all.exact_phi);
    const Real reach = 2.0 * 1.05; // 2h in dx
    std::size_t unprobed = 0;
    for (std::size_t i = 0; i < near.phi.size(); ++i)
        if (near.phi[i] != near.exact_phi[i])
        {
            ++unprobed;
            EXPECT_GE(near.phi[i], near.exact_phi[i]) << "particle " << i;
            EXPECT_LT(near.phi[i], -reach) << "particle " << i;
        }
    // Of the sphere's particles (radius 6 dx) about two fifths lie deeper than 2h: most of those
    // are left unprobed in a step once they have settled.
    EXPECT_GT(unprobed, near.phi.size() / 5);
}
