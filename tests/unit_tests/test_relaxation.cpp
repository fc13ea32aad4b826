#include "ball_shape.h"
#include "icosphere.h"
#include "lattice_generator.h"
#include "relaxation_diagnostics.h"
#include "close_pair_removal.h"
#include "relaxation_step.h"
#include "slice_picture.h"
#include "triangle_mesh_shape.h"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <algorithm>
#include <fstream>

using namespace bodyfit;

namespace
{
std::shared_ptr<LevelSetShape> sphereLevelSet(Real radius, Real dx)
{
    return std::make_shared<LevelSetShape>(std::make_shared<TriangleMeshShape>("sphere", makeIcosphere(radius, 4)), dx);
}

std::vector<Vecd> relaxedPositions(int threads, std::uint64_t seed, int steps)
{
    const Real dx = 1.0;
    SPHSystem system(BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx);
    system.setThreads(threads);
    SPHBody body(system, "sphere", sphereLevelSet(6.0, dx));
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, seed);
    InnerRelation inner(body);
    RelaxationStep relaxation(inner);
    for (int step = 0; step < steps; ++step)
        relaxation.exec();
    return body.particles().positions();
}
/** The lattice in a sphere of radius 5 at dx = 0.5, and its particle nearest the centre. */
struct LatticeInSphere
{
    const Real dx = 0.5;
    SPHSystem system{BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx};
    SPHBody body{system, "sphere", sphereLevelSet(5.0, dx)};
    std::size_t centre = 0;

    LatticeInSphere()
    {
        generateLatticeParticles(body);
        const auto &positions = body.particles().positions();
        for (std::size_t i = 0; i < positions.size(); ++i)
            if (positions[i].norm() < positions[centre].norm())
                centre = i;
    }
};
} // namespace

TEST(Relaxation, KernelGradientSumVanishesInsideAPerfectLattice)
{
    const Real dx = 0.5;
    SPHSystem system(BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx);
    SPHBody body(system, "sphere", sphereLevelSet(5.0, dx));
    generateLatticeParticles(body);
    InnerRelation inner(body);
    const RelaxationDiagnostics d = measureRelaxation(inner, 0, 0.0);
    EXPECT_GT(d.interior_particles, 1000u);
    EXPECT_LT(d.residual_interior, 1e-12);
    EXPECT_GT(d.residual_surface, 0.1); // the surface layer misses its outside neighbours
    EXPECT_NEAR(d.spacing_mean, 1.0, 1e-12);
    EXPECT_NEAR(d.spacing_min, 1.0, 1e-12);
    EXPECT_EQ(d.particles_outside, 0u);
}

TEST(Relaxation, DiagnosticsMeasureTheSurfaceLayerAgainstTheExactShape)
{
    // Particles 0.6 dx below the surface of a ball, one 0.2 dx outside it and one at the centre:
    // against the ball itself the layer is 0.1 dx too deep, the outside one 0.7 dx off.
    const Real dx = 0.5, radius = 5.0;
    SPHSystem system(BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx);
    auto ball = std::make_shared<BallShape>("ball", Vecd::Zero(), radius);
    SPHBody body(system, "ball", std::make_shared<LevelSetShape>(ball, dx));
    const std::size_t layer = 400;
    BaseParticles &particles = body.particles();
    particles.resize(layer + 2);
    for (std::size_t i = 0; i < layer; ++i) // a Fibonacci lattice on the sphere
    {
        const Real z = 1.0 - (2.0 * i + 1.0) / layer, r = std::sqrt(1.0 - z * z), angle = 2.39996323 * i;
        particles.positions()[i] = (radius - 0.6 * dx) * Vecd(r * std::cos(angle), r * std::sin(angle), z);
    }
    particles.positions()[layer] = (radius + 0.2 * dx) * Vecd(0.0, 0.6, 0.8);
    particles.positions()[layer + 1] = Vecd::Zero();
    for (Real &v : particles.volumes())
        v = latticeCellVolume(dx);
    InnerRelation inner(body);
    const RelaxationDiagnostics d = measureRelaxation(inner, 0, 0.0);
    EXPECT_EQ(d.surface_particles_exact, layer + 1);
    EXPECT_NEAR(d.surface_distance_exact, (0.1 * layer + 0.7) / (layer + 1), 1e-9);
    EXPECT_EQ(d.particles_outside_exact, 1u);
    EXPECT_EQ(d.surface_misplaced_exact, layer + 1); // every one more than dx/20 off
}

TEST(Relaxation, StableTimeStepTakesADisplacedLatticeParticlePartWayBack)
{
    // One particle in the middle of a lattice, displaced by a tenth of dx: the force on it is
    // -K delta with the stiffness stableTimeStep assumes, and a step at that dt takes it 30 %
    // of the way back, not past its place.
    LatticeInSphere lattice;
    const Real dx = lattice.dx;
    SPHBody &body = lattice.body;
    auto &positions = body.particles().positions();
    const std::size_t centre = lattice.centre;
    const Vecd delta(0.1 * dx, 0.0, 0.0);
    const Vecd home = positions[centre];
    positions[centre] += delta;
    InnerRelation inner(body);
    inner.update();
    InteractionDynamics<RelaxationAcceleration> acceleration(inner, true);
    acceleration.exec();
    const Vecd a = body.particles().getVariable<Vecd>("Acceleration")[centre];
    const Real dt = RelaxationTimeStep::stableTimeStep(body.kernel(), dx);
    const Real stiffness = 0.6 / (dt * dt); // dt^2 K / 2 = 0.3
    EXPECT_NEAR(a.x(), -stiffness * delta.x(), 0.05 * stiffness * delta.x());
    EXPECT_LT(std::abs(a.y()) + std::abs(a.z()), 1e-9 * std::abs(a.x()));
    const Vecd after = positions[centre] + 0.5 * dt * dt * a;
    EXPECT_NEAR((after - home).x(), 0.7 * delta.x(), 0.05 * delta.x());
}

TEST(Relaxation, CloseRangeRepulsionPushesAClosePairApartAndLeavesTheLatticeAlone)
{
    // The middle particle of a lattice moved 0.35 dx towards its +x neighbour: 0.65 dx from it,
    // 1.35 dx from the -x one, over 0.85 dx from the rest. The repulsion adds 2 V A (1 - 0.65 /
    // 0.85)^2 / dx^4 = 3.54 / dx along -x to the kernel's push, and nothing at all elsewhere.
    LatticeInSphere lattice;
    const Real dx = lattice.dx;
    const std::size_t centre = lattice.centre;
    lattice.body.particles().positions()[centre] += Vecd(0.35 * dx, 0.0, 0.0);
    InnerRelation inner(lattice.body);
    inner.update();
    const auto accelerations = [&](CloseRangeRepulsion repulsion) {
        InteractionDynamics<RelaxationAcceleration> acceleration(inner, true, repulsion);
        acceleration.exec();
        return std::vector<Vecd>(lattice.body.particles().getVariable<Vecd>("Acceleration"));
    };
    const std::vector<Vecd> kernel_only = accelerations(CloseRangeRepulsion::off());
    const std::vector<Vecd> with_repulsion = accelerations(CloseRangeRepulsion::standard(dx));
    const Real expected = 2.0 * 32.0 * std::pow(1.0 - 0.65 / 0.85, 2) / dx;
    EXPECT_NEAR(expected * dx, 3.54, 0.01);
    const Vecd added = with_repulsion[centre] - kernel_only[centre];
    EXPECT_NEAR(added.x(), -expected, 1e-9 * expected);
    EXPECT_LT(std::abs(added.y()) + std::abs(added.z()), 1e-9 * expected);
    EXPECT_LT(kernel_only[centre].x(), 0.0);
    EXPECT_GT(-added.x(), 4.0 * -kernel_only[centre].x()); // the kernel alone barely resists
    std::size_t changed = 0;
    for (std::size_t i = 0; i < kernel_only.size(); ++i)
        changed += (with_repulsion[i] - kernel_only[i]).norm() > 0.0;
    EXPECT_EQ(changed, 2u); // the pair, and nothing else
}

TEST(Relaxation, LatticeFillsTheSphereWithTheExpectedCount)
{
    const Real dx = 0.5, radius = 5.0;
    SPHSystem system(BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx);
    SPHBody body(system, "sphere", sphereLevelSet(radius, dx));
    generateLatticeParticles(body);
    const double expected = 4.0 / 3.0 * M_PI * std::pow(radius / dx, 3);
    EXPECT_NEAR(body.particles().size() / expected, 1.0, 0.03);
    for (std::size_t i = 0; i < body.particles().size(); ++i)
    {
        ASSERT_LT(body.particles().positions()[i].norm(), radius);
        ASSERT_DOUBLE_EQ(body.particles().volumes()[i], dx * dx * dx);
    }
}

namespace
{
/** A few particles placed by hand near the surface of a sphere of radius 5 at dx = 0.5. */
struct ParticlesNearASphere
{
    const Real dx = 0.5, radius = 5.0;
    SPHSystem system{BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx};
    SPHBody body{system, "sphere", sphereLevelSet(radius, dx)};
    explicit ParticlesNearASphere(std::size_t count) { body.particles().resize(count); }
};
} // namespace

TEST(Relaxation, SurfaceBoundingPutsAnOutsideParticleOnTheHalfSpacingSurfaceAndAnInsideOneStepByStep)
{
    ParticlesNearASphere sphere(3);
    const Real dx = sphere.dx, radius = sphere.radius;
    SPHBody &body = sphere.body;
    BaseParticles &particles = body.particles();
    const Vecd direction = Vecd(1.0, 2.0, -0.5).normalized();
    particles.positions()[0] = (radius + 0.3 * dx) * direction;  // outside
    particles.positions()[1] = (radius - 0.2 * dx) * direction;  // inside, beyond -dx/2
    particles.positions()[2] = (radius - 2.0 * dx) * direction;  // deep enough: untouched
    SimpleDynamics<SurfaceBounding> bounding(body);
    bounding.exec();
    const LevelSet &level_set = body.shape().levelSet();
    EXPECT_NEAR(level_set.probeSignedDistance(particles.positions()[0]), -0.5 * dx, 0.01 * dx);
    EXPECT_NEAR(particles.positions()[0].normalized().dot(direction), 1.0, 1e-4);
    // The inside one goes dx/20 deeper a step, along the normal, until it is on -dx/2.
    EXPECT_NEAR(particles.positions()[1].norm(), radius - 0.25 * dx, 0.005 * dx);
    for (int step = 0; step < 9; ++step)
        bounding.exec();
    EXPECT_NEAR(level_set.probeSignedDistance(particles.positions()[1]), -0.5 * dx, 0.01 * dx);
    EXPECT_NEAR(particles.positions()[1].normalized().dot(direction), 1.0, 1e-4);
    EXPECT_NEAR(level_set.probeSignedDistance(particles.positions()[0]), -0.5 * dx, 0.01 * dx);
    EXPECT_NEAR((particles.positions()[2] - (radius - 2.0 * dx) * direction).norm(), 0.0, 1e-15);
}

TEST(Relaxation, SurfaceBoundingDrawsASunkParticleBackUpAndLeavesTheNextLayerAlone)
{
    ParticlesNearASphere sphere(2);
    const Real dx = sphere.dx, radius = sphere.radius;
    SPHBody &body = sphere.body;
    BaseParticles &particles = body.particles();
    const Vecd direction = Vecd(-0.5, 1.0, 2.0).normalized();
    const LevelSet &level_set = body.shape().levelSet();
    const auto place = [&](std::size_t i, Real depth) { // at phi = -depth along the direction
        particles.positions()[i] = (radius - depth) * direction;
        particles.positions()[i] -= (level_set.probeSignedDistance(particles.positions()[i]) + depth) * direction;
    };
    place(0, 0.8 * dx); // sunk within the surface layer's depth
    place(1, 1.2 * dx); // the next layer
    const std::vector<Vecd> start = particles.positions();

    SimpleDynamics<SurfaceBounding> paper_bounding(body, 0.5);
    paper_bounding.exec();
    EXPECT_TRUE(particles.positions() == start); // from above only: both stay

    SimpleDynamics<SurfaceBounding> bounding(body);
    bounding.exec(); // dx/20 up a step, along the normal
    EXPECT_NEAR(level_set.probeSignedDistance(particles.positions()[0]), -0.75 * dx, 0.005 * dx);
    for (int step = 0; step < 6; ++step)
        bounding.exec();
    EXPECT_NEAR(level_set.probeSignedDistance(particles.positions()[0]), -0.5 * dx, 0.01 * dx);
    EXPECT_NEAR(particles.positions()[0].normalized().dot(direction), 1.0, 1e-4);
    EXPECT_TRUE(particles.positions()[1] == start[1]);
}

TEST(Relaxation, SurfaceBoundingLeavesAParticleOfAPartTooThinForTwoLayersWhereItIs)
{
    // A plate 2 dx thick: a particle 0.8 dx below one face is 1.2 dx above the other, whose
    // layer, 0.7 dx away, it belongs to as much as to this face's.
    const Real dx = 1.0;
    SPHSystem system(BoundingBox(Vecd::Constant(-6.0), Vecd::Constant(6.0)), dx);
    auto plate = TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(4.0, 4.0, 1.0), 4);
    SPHBody body(system, "plate", std::make_shared<LevelSetShape>(plate, dx, 2));
    body.particles().resize(1);
    body.particles().positions()[0] = Vecd(0.3, -0.2, 0.2);
    SimpleDynamics<SurfaceBounding> bounding(body);
    for (int step = 0; step < 5; ++step)
        bounding.exec();
    EXPECT_TRUE(body.particles().positions()[0] == Vecd(0.3, -0.2, 0.2));
}

TEST(Relaxation, TheFaceLayerOfASlabNotAWholeNumberOfSpacingsThickLiesHalfASpacingDeep)
{
    // A slab 5.5 dx thick filled with 5 lattice particles a column: an interior with 10 % fewer
    // particles than its volume holds, which pulls the faces' layer inwards. Drawn back up, the
    // layer on the faces (2 dx or more from an edge) lies at dx/2, within the dx/20 by which the
    // diagnostics count a particle misplaced; bounded from above only, much of it sinks.
    const Real dx = 1.0;
    const Vec3d centre(0.0, 0.0, 0.5), half(8.0, 8.0, 2.75);
    const auto misplaced_fraction = [&](Real surface_layer_depth) {
        SPHSystem system(BoundingBox(Vecd::Constant(-12.0), Vecd::Constant(12.0)), dx);
        SPHBody body(system, "slab", std::make_shared<LevelSetShape>(TriangleMeshShape::brick(centre, half, 4), dx));
        generateLatticeParticles(body);
        EXPECT_EQ(body.particles().size(), 16u * 16u * 5u);
        perturbPositions(body.particles(), 0.25 * dx, 5);
        InnerRelation inner(body);
        RelaxationOptions options;
        options.surface_layer_depth = surface_layer_depth;
        RelaxationStep relaxation(inner, options);
        for (int step = 0; step < 200; ++step)
            relaxation.exec();
        std::size_t on_faces = 0, misplaced = 0;
        for (const Vecd &p : body.particles().positions())
        {
            const Vec3d to_faces = half.array() - (p - centre).array().abs(); // distance to each pair of faces
            std::array<Real, 3> sorted{to_faces[0], to_faces[1], to_faces[2]};
            std::sort(sorted.begin(), sorted.end());
            if (sorted[0] < dx && sorted[1] >= 2.0 * dx)
            {
                ++on_faces;
                misplaced += std::abs(sorted[0] - 0.5 * dx) > 0.05 * dx;
            }
        }
        EXPECT_GT(on_faces, 300u);
        return double(misplaced) / double(on_faces);
    };
    EXPECT_LT(misplaced_fraction(SurfaceBounding::default_surface_layer_depth), 0.01);
    EXPECT_GT(misplaced_fraction(0.5), 0.2);
}

TEST(Relaxation, SameSeedAndThreadsGiveTheSamePositions)
{
    const auto first = relaxedPositions(2, 7, 15);
    const auto again = relaxedPositions(2, 7, 15);
    const auto one_thread = relaxedPositions(1, 7, 15);
    const auto other_seed = relaxedPositions(2, 8, 15);
    ASSERT_EQ(first.size(), again.size());
    EXPECT_TRUE(first == again);
    EXPECT_TRUE(first == one_thread); // gather-only sums: thread count does not change the result
    EXPECT_FALSE(first == other_seed);
}

TEST(Relaxation, ReducesTheConsistencyResidualOfARandomStart)
{
    const Real dx = 1.0;
    SPHSystem system(BoundingBox(Vecd::Constant(-12.0), Vecd::Constant(12.0)), dx);
    SPHBody body(system, "sphere", sphereLevelSet(9.0, dx));
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, 1);
    InnerRelation inner(body);
    RelaxationStep relaxation(inner);
    const RelaxationDiagnostics start = measureRelaxation(inner, 0, 0.0);
    for (int step = 0; step < 60; ++step)
        relaxation.exec();
    const RelaxationDiagnostics end = measureRelaxation(inner, 60, relaxation.lastTimeStep());
    EXPECT_LT(end.residual_interior, 0.2 * start.residual_interior);
    EXPECT_LT(end.surface_distance, 0.3 * start.surface_distance);
    EXPECT_GT(end.spacing_min, start.spacing_min);
    EXPECT_EQ(end.particles_outside, 0u);
}

TEST(Relaxation, SortingByCellKeepsTheConfiguration)
{
    const Real dx = 1.0;
    SPHSystem system(BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx);
    SPHBody body(system, "sphere", sphereLevelSet(6.0, dx));
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, 3);
    auto &marker = body.particles().registerVariable<Real>("Marker");
    for (std::size_t i = 0; i < marker.size(); ++i)
        marker[i] = body.particles().positions()[i].x() + 100.0 * body.particles().positions()[i].z();
    auto before = body.particles().positions();
    InnerRelation inner(body);
    inner.sortParticlesByCell();
    const auto &after = body.particles().positions();
    for (std::size_t i = 0; i < after.size(); ++i) // each variable moved with its particle
        ASSERT_EQ(marker[i], after[i].x() + 100.0 * after[i].z());
    const auto &order = inner.cellLinkedList().particlesInCellOrder();
    for (std::size_t k = 0; k < order.size(); ++k)
        ASSERT_EQ(order[k], k); // now in cell order
    auto less = [](const Vecd &a, const Vecd &b) { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); };
    auto sorted_after = after;
    std::sort(before.begin(), before.end(), less);
    std::sort(sorted_after.begin(), sorted_after.end(), less);
    EXPECT_TRUE(before == sorted_after);
}

TEST(Relaxation, SurfaceBoundingKeepsParticlesInsideAPlateTheLevelSetCannotSee)
{
    // A plate a fifth of dx thick, level set at dx: no node sees its inside, phi is positive or
    // barely negative everywhere, and bounding must fall back on the exact shape.
    const Real dx = 1.0, half_thickness = 0.1;
    SPHSystem system(BoundingBox(Vecd::Constant(-6.0), Vecd::Constant(6.0)), dx);
    auto plate = TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(4.0, 4.0, half_thickness), 4);
    SPHBody body(system, "thin plate", std::make_shared<LevelSetShape>(plate, dx, 1));
    BaseParticles &particles = body.particles();
    std::mt19937_64 random(3);
    std::uniform_real_distribution<Real> across(-2.0, 2.0), height(-0.3, 0.3);
    particles.resize(200);
    for (Vecd &p : particles.positions())
        p = Vecd(across(random), across(random), height(random));
    SimpleDynamics<SurfaceBounding> bounding(body);
    for (int sweep = 0; sweep < 3; ++sweep)
        bounding.exec();
    for (std::size_t i = 0; i < particles.size(); ++i)
        EXPECT_TRUE(plate->contains(particles.positions()[i])) << i << ": " << particles.positions()[i].transpose();
}

TEST(Relaxation, SurfaceBoundingKeepsParticlesInsideAPlateThinnerThanDx)
{
    const Real dx = 1.0, half_thickness = 0.3; // a plate 0.6 dx thick
    SPHSystem system(BoundingBox(Vecd::Constant(-6.0), Vecd::Constant(6.0)), dx);
    auto plate = TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(4.0, 4.0, half_thickness), 4);
    SPHBody body(system, "plate", std::make_shared<LevelSetShape>(plate, dx, 4)); // level set at dx/4
    BaseParticles &particles = body.particles();
    particles.resize(4);
    particles.positions()[0] = Vecd(0.1, 0.2, 0.25);   // near the top face
    particles.positions()[1] = Vecd(-1.0, 0.5, -0.28); // near the bottom face
    particles.positions()[2] = Vecd(1.0, 1.0, 0.4);    // just outside, above
    particles.positions()[3] = Vecd(0.5, -1.0, -0.5);  // outside, below
    SimpleDynamics<SurfaceBounding> bounding(body);
    for (int sweep = 0; sweep < 5; ++sweep)
        bounding.exec();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const Vecd &p = particles.positions()[i];
        EXPECT_LT(std::abs(p.z()), half_thickness) << "particle " << i << " left the plate: " << p.transpose();
        EXPECT_TRUE(plate->contains(p)) << i;
    }
    // None is pulled to phi = -dx/2 of the far face (z = -0.2 or 0.2): they stay on their side
    // or settle in the middle.
    EXPECT_GT(particles.positions()[0].z(), -0.1);
    EXPECT_LT(particles.positions()[1].z(), 0.1);
}

TEST(SlicePicture, ShowsTheSlabParticlesAndTheSurfaceContour)
{
    const Real dx = 1.0;
    SPHSystem system(BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx);
    auto mesh = std::make_shared<TriangleMeshShape>("sphere", makeIcosphere(6.0, 3));
    SPHBody body(system, "sphere", std::make_shared<LevelSetShape>(mesh, dx));
    generateLatticeParticles(body);
    std::size_t in_slab = 0;
    for (const Vecd &p : body.particles().positions())
        in_slab += std::abs(p.z() - 0.5) <= 0.5 * dx;
    const std::string path = std::string(BODYFIT_TEST_DATA_DIR) + "/slice.svg";
    writeSliceSvg(path, body, mesh->surface(), SlicePlane{2, 0.5, 0.5});
    std::ifstream file(path);
    const std::string svg((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    auto count = [&](const std::string &what) {
        std::size_t n = 0;
        for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1))
            ++n;
        return n;
    };
    EXPECT_GT(in_slab, 50u);
    EXPECT_EQ(count("<circle"), in_slab);
    EXPECT_GT(count("<line"), 20u); // the cut through the sphere mesh
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(Relaxation, CloseParticlesAreThinnedOutDeterministically)
{
    const Real dx = 1.0;
    SPHSystem system(BoundingBox(Vecd::Constant(-10.0), Vecd::Constant(10.0)), dx);
    SPHBody body(system, "sphere", sphereLevelSet(6.0, dx));
    generateLatticeParticles(body);
    BaseParticles &particles = body.particles();
    const std::size_t lattice = particles.size();
    auto &marker = particles.registerVariable<Real>("Marker");
    for (std::size_t i = 0; i < lattice; ++i)
        marker[i] = Real(i);
    // Put particle 20 almost on particle 10, and 31 and 32 almost on 30: 20, 31 and 32 must go.
    particles.positions()[20] = particles.positions()[10] + Vecd(0.01, 0.0, 0.0);
    particles.positions()[31] = particles.positions()[30] + Vecd(0.0, 0.02, 0.0);
    particles.positions()[32] = particles.positions()[30] + Vecd(0.0, 0.0, 0.2);
    InnerRelation inner(body);
    EXPECT_EQ(removeCloseParticles(inner, 0.3), 3u);
    EXPECT_EQ(particles.size(), lattice - 3);
    EXPECT_EQ(particles.volumes().size(), lattice - 3);
    EXPECT_EQ(marker.size(), lattice - 3);
    EXPECT_EQ(marker[19], 19.0);
    EXPECT_EQ(marker[20], 21.0); // 20 is gone, the rest moved up in order
    EXPECT_EQ(marker[29], 30.0);
    EXPECT_EQ(marker[30], 33.0); // 31 and 32 are gone too
    EXPECT_EQ(removeCloseParticles(inner, 0.3), 0u); // the lattice itself has nothing that close
}
