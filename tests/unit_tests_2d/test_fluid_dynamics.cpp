// The weakly-compressible fluid's building blocks on small lattices, with hand-computed values.
#include "arrangement_gradient_consistency.h"
#include "box_shape.h"
#include "density_summation.h"
#include "fluid_particles.h"
#include "fluid_time_step.h"
#include "kernel_gradient_correction.h"
#include "lattice_gradient_consistency.h"
#include "lattice_generator.h"
#include "pressure_relaxation.h"
#include "riemann_solver.h"
#include "rigid_solid.h"

#include <gtest/gtest.h>
#include <cmath>

using namespace bodyfit;

namespace
{
struct WaterSquare
{
    // A 2 m square of water at dx = 0.1 m, no walls; particle `centre` is farther than the
    // cut-off (0.26 m) from every edge.
    SPHSystem system{BoundingBox(Vecd(-0.5, -0.5), Vecd(2.5, 2.5)), 0.1};
    FluidBody water{system, "Water", std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("W", Vecd::Zero(), Vecd(2.0, 2.0)), 0.1), 1.3};
    SolidBody none{system, "NoWall", std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("N", Vecd(2.3, 2.3), Vecd(2.4, 2.4)), 0.1), 1.3};
    std::size_t centre = 0;
    WaterSquare()
    {
        water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", 1000.0, 20.0, 1e-3));
        none.setMaterial(std::make_shared<RigidSolid>("wall", 1000.0));
        generateLatticeParticles(water);
        generateLatticeParticles(none);
        initializeFluidParticles(water);
        initializeWallParticles(none);
        const auto &pos = water.particles().positions();
        for (std::size_t i = 0; i < pos.size(); ++i)
            if ((pos[i] - Vecd(1.05, 1.05)).norm() < 1e-9)
                centre = i;
    }
};

/** The water's relations: its own particles and the (distant) wall's. */
struct WaterRelations
{
    InnerRelation inner;
    ContactRelation contact;
    ComplexRelation complex;
    WaterRelations(SPHBody &water, SPHBody &wall) : inner(water), contact(water, {&wall}), complex(inner, contact) {}
};
} // namespace

TEST(FluidMaterial, EquationOfStateRoundTrip)
{
    const WeaklyCompressibleFluid water("water", 1000.0, 20.0, 1e-3);
    EXPECT_DOUBLE_EQ(water.pressure(1010.0), 400.0 * 10.0); // c0^2 (rho - rho0)
    for (Real p : {-500.0, 0.0, 1234.5, 9810.0})
        EXPECT_NEAR(water.pressure(water.density(p)), p, 1e-9 * std::max(1.0, std::abs(p)));
    EXPECT_DOUBLE_EQ(water.elasticEnergyPerMass(1000.0), 0.0);
    // Small compression: e ~ c0^2 (drho/rho0)^2 / 2 = 400 * 1e-4 / 2.
    EXPECT_NEAR(water.elasticEnergyPerMass(1010.0), 0.02, 0.02 * 0.02);
    EXPECT_THROW(WeaklyCompressibleFluid("bad", 1000.0, 0.0, 1e-3), InputError);
    EXPECT_THROW(WeaklyCompressibleFluid("bad", 1000.0, 20.0, -1.0), InputError);
    EXPECT_THROW(RigidSolid("bad", -1.0), InputError);
}

TEST(FluidDynamics, DensitySummationOfAFullLatticeGivesRho0)
{
    WaterSquare c;
    WaterRelations relations(c.water, c.none);
    ComplexRelation &complex = relations.complex;
    InteractionWithUpdate<DensitySummation> summation(complex);
    summation.exec();
    const auto &rho = c.water.particles().getVariable<Real>("Density");
    EXPECT_NEAR(rho[c.centre], 1000.0, 1e-9);
    // A corner particle (dx/2 from both edges) sees one quadrant of the lattice, its own row and
    // column included: more than a quarter of the full sum, well under all of it. The free
    // surface keeps its density at rho0.
    EXPECT_DOUBLE_EQ(rho[0], 1000.0);
    const Real corner_sum = c.water.particles().getVariable<Real>("DensitySummation")[0];
    EXPECT_GT(corner_sum, 250.0);
    EXPECT_LT(corner_sum, 700.0);
}

TEST(FluidDynamics, UniformPressureGivesNoInteriorAcceleration)
{
    WaterSquare c;
    WaterRelations relations(c.water, c.none);
    ComplexRelation &complex = relations.complex;
    Dynamics1Level<PressureRelaxationRiemann> pressure(complex);
    auto &rho = c.water.particles().getVariable<Real>("Density");
    std::fill(rho.begin(), rho.end(), 1005.0); // p = 400 * 5 = 2000 Pa everywhere
    pressure.exec(0.0);
    const auto &acc = c.water.particles().getVariable<Vecd>("Acceleration");
    EXPECT_NEAR(c.water.particles().getVariable<Real>("Pressure")[c.centre], 2000.0, 1e-9);
    EXPECT_LT(acc[c.centre].norm(), 1e-9);
    // At the edge the missing neighbours leave the pressure unbalanced: outwards, about p / (rho h).
    EXPECT_GT(-acc[0].dot(Vecd(1, 1).normalized()), 2000.0 / 1005.0 / 0.13 * 0.1);
}

TEST(FluidDynamics, NormalisedPressureTermRecoversALinearGradient)
{
    // p = 200 (y - y_centre) Pa: the plain term recovers C = latticeGradientConsistency of the
    // gradient, the normalised one all of it (to the volumes' 1e-4 variation within the kernel).
    WaterSquare c;
    const Real C = latticeGradientConsistency(c.water.kernel(), 0.1);
    EXPECT_GT(C, 0.96); // h = 1.3 dx: a few per cent short of the continuum's 1
    EXPECT_LT(C, 0.99);
    WaterRelations relations(c.water, c.none);
    ComplexRelation &complex = relations.complex;
    auto &rho = c.water.particles().getVariable<Real>("Density");
    const auto &pos = c.water.particles().positions();
    const auto &acc = c.water.particles().getVariable<Vecd>("Acceleration");
    const Real y0 = pos[c.centre][1];
    const Vecd exact = -Vecd(0.0, 200.0) / 1000.0;
    for (const Real scale : {Real(1), 1 / C})
    {
        for (std::size_t i = 0; i < rho.size(); ++i)
            rho[i] = 1000.0 + 0.5 * (pos[i][1] - y0);
        auto &a = c.water.particles().getVariable<Vecd>("Acceleration");
        std::fill(a.begin(), a.end(), Vecd::Zero());
        Dynamics1Level<PressureRelaxationRiemann> pressure(complex, scale);
        pressure.exec(0.0);
        EXPECT_NEAR(acc[c.centre][0], 0.0, 1e-9);
        EXPECT_NEAR(acc[c.centre][1], exact[1] * C * scale, 1e-4 * std::abs(exact[1])) << "scale " << scale;
    }
}

TEST(FluidDynamics, KernelGradientCorrectionMakesALinearFieldsGradientExact)
{
    // Particles displaced by up to 0.2 dx, p = 3 x + 5 y: B_i sum_j V_j (p_j - p_i) grad W_ij is
    // the gradient to rounding wherever the support is well filled, the interior and a free
    // edge's middle alike; the uncorrected sum misses it by per cents, and at the edge by a quarter.
    WaterSquare c;
    perturbPositions(c.water.particles(), 0.02, 3);
    WaterRelations relations(c.water, c.none);
    relations.inner.update();
    InteractionWithUpdate<KernelGradientCorrection> correction(relations.complex);
    correction.exec();
    const auto &B = c.water.particles().getVariable<Matd>("KernelGradientCorrection");
    const auto &pos = c.water.particles().positions();
    const auto &volume = c.water.particles().volumes();
    const WendlandC2Kernel &kernel = c.water.kernel();
    const Vecd gradient(3.0, 5.0);
    const auto sum = [&](std::size_t i) {
        Vecd g = Vecd::Zero();
        for (std::size_t j = 0; j < pos.size(); ++j)
        {
            const Vecd r_ij = pos[i] - pos[j];
            const Real r = r_ij.norm();
            if (j != i && r < kernel.cutoffRadius())
                g += volume[j] * (gradient.dot(pos[j] - pos[i])) * kernel.dWOverR(r) * r_ij;
        }
        return g;
    };
    std::size_t edge = 0; // the particle nearest the middle of the left edge
    for (std::size_t i = 0; i < pos.size(); ++i)
        if ((pos[i] - Vecd(0.05, 1.05)).norm() < (pos[edge] - Vecd(0.05, 1.05)).norm())
            edge = i;
    for (const std::size_t i : {c.centre, edge})
    {
        EXPECT_LT((B[i] * sum(i) - gradient).norm(), 1e-10 * gradient.norm()) << "particle " << i;
        EXPECT_GT((sum(i) - gradient).norm(), 0.01 * gradient.norm()) << "particle " << i;
    }
    EXPECT_GT((sum(edge) - gradient).norm(), 0.2 * gradient.norm());
    // A corner sees a quarter of its support: det A < alpha, and B is the inverse blended with
    // the identity by w = det A / alpha.
    Matd moment = Matd::Zero();
    for (std::size_t j = 1; j < pos.size(); ++j)
    {
        const Vecd r_0j = pos[0] - pos[j];
        const Real r = r_0j.norm();
        if (r < kernel.cutoffRadius())
            moment -= volume[j] * kernel.dWOverR(r) * r_0j * r_0j.transpose();
    }
    const Real det = moment.determinant(), alpha = 0.3;
    ASSERT_LT(det, alpha);
    const Real w = det / alpha;
    EXPECT_LT((B[0] - (w * moment.inverse() + (1.0 - w) * Matd::Identity())).norm(), 1e-10 * B[0].norm());
    EXPECT_THROW(KernelGradientCorrection(relations.complex, -0.1), InputError);
    EXPECT_THROW(KernelGradientCorrection(relations.complex, 1.5), InputError);
}

TEST(FluidDynamics, CorrectedPressureTermRecoversALinearGradientOnALattice)
{
    // On the lattice B = I / C, so the corrected term recovers all of the gradient, as the
    // normalised one does (NormalisedPressureTermRecoversALinearGradient), by each particle's
    // own neighbours.
    WaterSquare c;
    WaterRelations relations(c.water, c.none);
    InteractionWithUpdate<KernelGradientCorrection> correction(relations.complex);
    correction.exec();
    const Real C = latticeGradientConsistency(c.water.kernel(), 0.1);
    const auto &B = c.water.particles().getVariable<Matd>("KernelGradientCorrection");
    EXPECT_LT((B[c.centre] - Matd::Identity() / C).norm(), 1e-12);
    auto &rho = c.water.particles().getVariable<Real>("Density");
    const auto &pos = c.water.particles().positions();
    const Real y0 = pos[c.centre][1];
    for (std::size_t i = 0; i < rho.size(); ++i)
        rho[i] = 1000.0 + 0.5 * (pos[i][1] - y0);
    Dynamics1Level<PressureRelaxationRiemann> pressure(relations.complex, 1.0, &correction);
    pressure.exec(0.0);
    const auto &acc = c.water.particles().getVariable<Vecd>("Acceleration");
    EXPECT_NEAR(acc[c.centre][0], 0.0, 1e-9);
    EXPECT_NEAR(acc[c.centre][1], -0.2, 1e-4 * 0.2);
}

TEST(FluidDynamics, ArrangementGradientConsistencyOfLatticeAndDisorder)
{
    WaterSquare c;
    WaterRelations relations(c.water, c.none);
    ComplexRelation &complex = relations.complex;
    InteractionWithUpdate<DensitySummation> summation(complex);
    ReduceDynamics<ArrangementGradientConsistency> consistency(complex);
    const Real lattice = latticeGradientConsistency(c.water.kernel(), 0.1);
    summation.exec();
    EXPECT_NEAR(consistency.exec(), lattice, 1e-12); // every full-support particle sees the lattice

    // Displaced by up to 0.05 dx: the mean over the particles with no neighbour short of a full
    // kernel sum, by a direct sum here.
    perturbPositions(c.water.particles(), 0.005, 7);
    relations.inner.update();
    summation.exec();
    const auto &pos = c.water.particles().positions();
    const auto &sum = c.water.particles().getVariable<Real>("DensitySummation");
    const auto &volume = c.water.particles().volumes();
    Real total = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < pos.size(); ++i)
    {
        Real moment = 0.0;
        bool interior = sum[i] >= 950.0;
        for (std::size_t j = 0; j < pos.size(); ++j)
        {
            const Real r = (pos[i] - pos[j]).norm();
            if (j != i && r < c.water.kernel().cutoffRadius())
            {
                moment -= c.water.kernel().dW(r) * r * volume[j] / 2.0;
                interior = interior && sum[j] >= 950.0;
            }
        }
        total += interior ? moment : 0.0;
        count += interior;
    }
    EXPECT_GE(count, 14 * 14 - 20); // about the square less three rows at each edge
    EXPECT_LE(count, 16 * 16 + 20);
    EXPECT_NEAR(consistency.exec(), total / count, 1e-12);
    EXPECT_GT(std::abs(total / count - lattice), 1e-6);
}

TEST(FluidDynamics, ArrangementNormalisationIsExactOnAHexagonalPacking)
{
    // A hexagonal packing with the square lattice's volume per particle, dx^2 (spacing
    // dx sqrt(2 / sqrt 3)): relaxed particles in 2-D come close to it. Its second moment at
    // h = 1.3 dx, summed over its rings, is 0.98520, 1.2 % above the square
    // lattice's 0.97392; divided by it, the pressure term recovers a linear gradient exactly,
    // where the lattice's normalisation leaves it 1.2 % short.
    const Real dx = 0.1, a = dx * std::sqrt(2.0 / std::sqrt(3.0));
    SPHSystem system(BoundingBox(Vecd(-0.5, -0.5), Vecd(2.5, 2.5)), dx);
    FluidBody water(system, "Water", std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("W", Vecd::Zero(), Vecd(2.0, 2.0)), dx), 1.3);
    SolidBody none(system, "NoWall", std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("N", Vecd(2.3, 2.3), Vecd(2.4, 2.4)), dx), 1.3);
    water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", 1000.0, 20.0, 1e-3));
    none.setMaterial(std::make_shared<RigidSolid>("wall", 1000.0));
    std::vector<Vecd> points;
    for (int row = 0; row * a * std::sqrt(3.0) / 2.0 < 2.0; ++row)
        for (int column = 0; (column + 0.5 * (row % 2)) * a < 2.0; ++column)
            points.emplace_back((column + 0.5 * (row % 2)) * a, row * a * std::sqrt(3.0) / 2.0);
    water.particles().resize(points.size());
    std::copy(points.begin(), points.end(), water.particles().positions().begin());
    std::fill(water.particles().volumes().begin(), water.particles().volumes().end(), dx * dx);
    generateLatticeParticles(none);
    initializeFluidParticles(water);
    initializeWallParticles(none);
    WaterRelations relations(water, none);
    ComplexRelation &complex = relations.complex;
    InteractionWithUpdate<DensitySummation> summation(complex);
    summation.exec();
    const Real C = ReduceDynamics<ArrangementGradientConsistency>(complex).exec();
    const Real lattice = latticeGradientConsistency(water.kernel(), dx);
    EXPECT_NEAR(C, 0.98520, 1e-5);
    EXPECT_NEAR(lattice, 0.97392, 1e-5);

    // p = 200 (y - 1) Pa: the y acceleration of the particles a cut-off and more from the edges.
    auto &rho = water.particles().getVariable<Real>("Density");
    const auto &pos = water.particles().positions();
    for (std::size_t i = 0; i < rho.size(); ++i)
        rho[i] = 1000.0 + 0.5 * (pos[i][1] - 1.0);
    const Real exact = -200.0 / 1000.0;
    for (const Real scale : {1 / C, 1 / lattice})
    {
        auto &acc = water.particles().getVariable<Vecd>("Acceleration");
        std::fill(acc.begin(), acc.end(), Vecd::Zero());
        Dynamics1Level<PressureRelaxationRiemann> pressure(complex, scale);
        pressure.exec(0.0);
        Real sum = 0.0;
        int count = 0;
        for (std::size_t i = 0; i < pos.size(); ++i)
            if ((pos[i].array() > 0.35).all() && (pos[i].array() < 1.65).all())
                sum += acc[i][1], ++count;
        EXPECT_GT(count, 100);
        // Exact to the volumes' variation (rho within 1000 +- 0.5) with the packing's own C.
        EXPECT_NEAR(sum / count, exact * C * scale, 1e-3 * std::abs(exact)) << "scale " << scale;
    }
}

TEST(FluidDynamics, TimeStepsMatchHandComputedValues)
{
    WaterSquare c;
    auto &vel = c.water.particles().getVariable<Vecd>("Velocity");
    vel[3] = Vecd(3.0, 4.0); // |v| = 5
    ReduceDynamics<AcousticTimeStep> acoustic(c.water);
    EXPECT_NEAR(acoustic.exec(), 0.6 * 0.13 / (20.0 + 5.0), 1e-14);
    ReduceDynamics<AdvectionTimeStep> advection(c.water, 1.0);
    EXPECT_NEAR(advection.exec(), 0.25 * 0.13 / 5.0, 1e-14);
    vel[3].setZero();
    EXPECT_NEAR(advection.exec(), 0.25 * 0.13 / 1.0, 1e-14); // the reference speed
    EXPECT_THROW(AcousticTimeStep(c.water, 1.5), InputError);
}

TEST(FluidDynamics, RiemannDissipationLimitedAndUnlimited)
{
    // rho0 c0 = 1000 * 20: the limiter 3 max(u, 0) / c0, capped at 1.
    const WeaklyCompressibleFluid water("water", 1000.0, 20.0, 1e-3);
    const AcousticRiemannSolver limited(water), unlimited(water, false);
    for (const Real u : {1e-4, 0.01, 1.0, 10.0})
    {
        EXPECT_NEAR(limited.dissipativePressureJump(u), 2e4 * u * std::min(3.0 * u / 20.0, 1.0), 1e-9 * 2e4 * u);
        EXPECT_DOUBLE_EQ(unlimited.dissipativePressureJump(u), 2e4 * u);
        // Particles moving apart: no dissipation when limited, the linear one unlimited.
        EXPECT_EQ(limited.dissipativePressureJump(-u), 0.0);
        EXPECT_DOUBLE_EQ(unlimited.dissipativePressureJump(-u), -2e4 * u);
    }
    // The velocity jump from a pressure jump is the same either way.
    EXPECT_DOUBLE_EQ(limited.dissipativeVelocityJump(500.0), unlimited.dissipativeVelocityJump(500.0));
    EXPECT_DOUBLE_EQ(limited.dissipativeVelocityJump(500.0), 500.0 / 2e4);
}
