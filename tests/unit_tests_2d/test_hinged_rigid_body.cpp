// The flap's Simbody coupling alone, with no fluid: a compound pendulum swings at its analytic
// period, a constant torque turns the body as theta = tau t^2 / (2 I), a damper slows it as
// exp(-c t / I), and the particles follow the body's rotation rigidly.
#include "hinged_rigid_body.h"
#include "bodyfit.h"
#include "fluid_particles.h"
#include "rigid_rotation_motion.h"
#include "rigid_solid.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bodyfit;

namespace
{
HingedBodyProperties pendulum()
{
    HingedBodyProperties p;
    p.mass = 33.04, p.inertia = 0.6, p.gravity = 9.81;
    p.hinge = Vecd(7.92, 0.315), p.centre_of_mass = p.hinge - Vecd(0.0, 0.2);
    return p;
}
} // namespace

TEST(HingedRigidBody, InertiaAboutTheHingeIsShiftedByParallelAxes)
{
    const HingedRigidBody body(pendulum());
    EXPECT_NEAR(body.inertiaAboutHinge(), 0.6 + 33.04 * 0.04, 1e-12);
}

TEST(HingedRigidBody, SmallSwingsHaveTheCompoundPendulumPeriod)
{
    HingedRigidBody body(pendulum());
    const Real amplitude = 0.02, I = body.inertiaAboutHinge();
    const Real period = 2.0 * M_PI * std::sqrt(I / (33.04 * 9.81 * 0.2));
    body.setState(0.0, amplitude, 0.0);
    // Times the angle crosses zero going down, linearly interpolated within the step.
    std::vector<Real> crossings;
    const Real dt = 1.0e-3;
    Real previous = body.angle();
    while (crossings.size() < 7 && body.time() < 20.0 * period)
    {
        body.advance(dt);
        const Real now = body.angle();
        if (previous > 0.0 && now <= 0.0)
            crossings.push_back(body.time() - dt * now / (now - previous));
        previous = now;
    }
    ASSERT_EQ(crossings.size(), 7u);
    const Real measured = (crossings.back() - crossings.front()) / 6.0;
    // Finite amplitude lengthens the period by theta0^2 / 16 = 2.5e-5; interpolating the
    // crossing costs less than dt^2 / T^2: 1e-4 is above both and well below any physics error.
    EXPECT_NEAR(measured / period, 1.0, 1e-4);
    // Energy is kept: the amplitude after six swings.
    Real largest = 0.0;
    for (Real t = body.time(); body.time() < t + period;)
    {
        body.advance(dt);
        largest = std::max(largest, std::abs(body.angle()));
    }
    EXPECT_NEAR(largest, amplitude, 1e-5 * amplitude + amplitude * (1.0 - std::cos(M_PI * dt / period)));
}

TEST(HingedRigidBody, ConstantTorqueTurnsAsTorqueOverInertia)
{
    HingedBodyProperties p = pendulum();
    p.gravity = 0.0;
    HingedRigidBody body(p);
    const Real tau = 2.5, I = body.inertiaAboutHinge();
    body.setLoad(Vecd(100.0, -40.0), Eigen::Vector3d(0.0, 0.0, tau)); // a force through the hinge does not turn it
    for (int k = 0; k < 500; ++k)
        body.advance(1.0e-3);
    EXPECT_NEAR(body.angle(), 0.5 * tau / I * 0.25, 1e-9);
    EXPECT_NEAR(body.angularVelocity(), tau / I * 0.5, 1e-9);
    EXPECT_NEAR(body.angularAcceleration(), tau / I, 1e-9);
}

TEST(HingedRigidBody, LinearDamperSlowsItExponentially)
{
    HingedBodyProperties p = pendulum();
    p.gravity = 0.0, p.damping = 3.0;
    HingedRigidBody body(p);
    const Real I = body.inertiaAboutHinge();
    body.setState(0.0, 0.0, 1.0);
    for (int k = 0; k < 1000; ++k)
        body.advance(1.0e-3);
    EXPECT_NEAR(body.angularVelocity(), std::exp(-3.0 / I), 1e-8);
    EXPECT_NEAR(body.angle(), I / 3.0 * (1.0 - std::exp(-3.0 / I)), 1e-8);
}

TEST(HingedRigidBody, RefusesNonsenseProperties)
{
    HingedBodyProperties p = pendulum();
    p.mass = 0.0;
    EXPECT_THROW(HingedRigidBody{p}, InputError);
    p = pendulum(), p.inertia = -1.0;
    EXPECT_THROW(HingedRigidBody{p}, InputError);
    p = pendulum(), p.hinge[0] = std::nan("");
    EXPECT_THROW(HingedRigidBody{p}, InputError);
    p = pendulum(), p.damping = -1.0;
    EXPECT_THROW(HingedRigidBody{p}, InputError);
}

TEST(RigidRotationMotion, ParticlesTurnRigidlyAboutThePivot)
{
    SPHSystem system(BoundingBox(Vecd(-2.0, -2.0), Vecd(2.0, 2.0)), 0.1);
    auto shape = std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("Flap", Vecd(-0.1, 0.0), Vecd(0.1, 1.0)), 0.1);
    SolidBody flap(system, "Flap", shape, 1.3);
    flap.setMaterial(std::make_shared<RigidSolid>("flap", 500.0));
    generateLatticeParticles(flap);
    initializeWallParticles(flap);
    const std::vector<Vecd> start = flap.particles().positions();
    const std::vector<Vecd> normal0 = flap.particles().getVariable<Vecd>("NormalDirection");
    SimpleDynamics<RigidRotationMotion> motion(flap, Vecd::Zero());
    motion.setState({0.5 * M_PI, 2.0, 3.0}); // a quarter turn anticlockwise
    motion.exec();
    const auto &pos = flap.particles().positions();
    const auto &vel = flap.particles().getVariable<Vecd>("Velocity");
    const auto &acc = flap.particles().getVariable<Vecd>("Acceleration");
    const auto &normal = flap.particles().getVariable<Vecd>("NormalDirection");
    for (std::size_t i = 0; i < pos.size(); ++i)
    {
        const Vecd expected(-start[i][1], start[i][0]);
        EXPECT_NEAR((pos[i] - expected).norm(), 0.0, 1e-12);
        EXPECT_NEAR((vel[i] - 2.0 * Vecd(-pos[i][1], pos[i][0])).norm(), 0.0, 1e-12);
        EXPECT_NEAR((acc[i] - (3.0 * Vecd(-pos[i][1], pos[i][0]) - 4.0 * pos[i])).norm(), 0.0, 1e-12);
        EXPECT_NEAR((normal[i] - Vecd(-normal0[i][1], normal0[i][0])).norm(), 0.0, 1e-12);
    }
    EXPECT_NEAR((motion.transform(Vecd(1.0, 0.0)) - Vecd(0.0, 1.0)).norm(), 0.0, 1e-12);
}

TEST(HingedRigidBody, ARestartedBodyContinuesBitForBit)
{
    const auto run = [](HingedRigidBody &body, int steps, int first) {
        for (int k = first; k < first + steps; ++k)
        {
            body.setLoad(Vecd(3.0, -1.0), Eigen::Vector3d(0.0, 0.0, std::sin(0.01 * k)));
            // Steps of varying size, as the fluid's, and a short one where an output time cuts
            // one short; the restart follows one, so the next step is far longer than the last.
            body.advance(k % 50 == 49 ? 3.0e-5 : 1.0e-3 * (1.0 + 0.1 * std::cos(0.7 * k)));
            body.angularAcceleration();
        }
    };
    HingedRigidBody straight(pendulum()), first(pendulum()), resumed(pendulum());
    straight.setState(0.0, 0.3, 0.0), first.setState(0.0, 0.3, 0.0);
    run(straight, 400, 0);
    run(first, 200, 0);
    resumed.setState(first.time(), first.angle(), first.angularVelocity(), first.previousStep());
    run(resumed, 200, 200);
    EXPECT_EQ(resumed.time(), straight.time());
    EXPECT_EQ(resumed.angle(), straight.angle());
    EXPECT_EQ(resumed.angularVelocity(), straight.angularVelocity());
    EXPECT_GT(std::abs(straight.angle() - 0.3), 0.01); // it moved
    EXPECT_THROW(resumed.setState(0.0, 0.0, 0.0, -1.0e-3), InputError);
}
