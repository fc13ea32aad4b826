#include "hinged_rigid_body.h"
#include "bodyfit_error.h"

#include <Simbody.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace bodyfit
{
namespace
{
SimTK::Vec3 asVec3(const Vecd &v)
{
    SimTK::Vec3 out(0.0);
    for (int d = 0; d < Dimensions; ++d)
        out[d] = v[d];
    return out;
}

bool isFinite(const Vecd &v) { return v.allFinite(); }

/** A Simbody exception's message on one line, without the source file it was thrown in. */
std::string simbodyReason(const std::string &what)
{
    std::string text = what;
    if (text.rfind("SimTK Exception thrown at", 0) == 0 && text.find('\n') != std::string::npos)
        text = text.substr(text.find('\n') + 1);
    std::string line;
    bool space = false;
    for (const char c : text)
    {
        const bool blank = c == '\n' || c == '\r' || c == '\t' || c == ' ';
        if (blank)
            space = !line.empty();
        else
        {
            if (space)
                line += ' ';
            line += c, space = false;
        }
    }
    return line;
}

const HingedBodyProperties &checked(const HingedBodyProperties &p)
{
    if (!(p.mass > 0.0) || !std::isfinite(p.mass))
        throw InputError("hinged body: the mass must be positive and finite");
    if (!(p.inertia > 0.0) || !std::isfinite(p.inertia))
        throw InputError("hinged body: the moment of inertia must be positive and finite");
    if (!(p.damping >= 0.0) || !std::isfinite(p.damping))
        throw InputError("hinged body: the damping must be non-negative and finite");
    if (!(p.gravity >= 0.0) || !std::isfinite(p.gravity))
        throw InputError("hinged body: gravity must be non-negative and finite");
    if (!isFinite(p.centre_of_mass) || !isFinite(p.hinge))
        throw InputError("hinged body: the centre of mass and the hinge must be finite points");
    return p;
}
} // namespace

// The body frame's origin is the hinge, so the pin's mobilizer frames are the identity there and
// the load's torque about the hinge is Simbody's body torque about the body origin.
struct HingedRigidBody::Simbody
{
    explicit Simbody(const HingedBodyProperties &p)
        : matter(system), forces(system), gravity(forces, matter, -SimTK::YAxis, p.gravity),
          discrete_forces(forces, matter), integrator(system)
    {
        const SimTK::Vec3 com = asVec3(p.centre_of_mass - p.hinge);
        // Equal central moments satisfy the triangle inequality Simbody checks; only Izz acts.
        const SimTK::Inertia central(p.inertia, p.inertia, p.inertia);
        const SimTK::Inertia about_hinge = central.shiftFromMassCenter(-com, p.mass);
        SimTK::Body::Rigid body(SimTK::MassProperties(p.mass, com, about_hinge));
        pin = SimTK::MobilizedBody::Pin(matter.Ground(), SimTK::Transform(asVec3(p.hinge)), body, SimTK::Transform());
        if (p.damping > 0.0)
            SimTK::Force::MobilityLinearDamper(forces, pin, SimTK::MobilizerUIndex(0), p.damping);
        system.realizeTopology();
        SimTK::State state = system.getDefaultState();
        integrator.setAllowInterpolation(false);
        integrator.initialize(state);
        inertia_about_hinge = about_hinge.getMoments()[2];
    }

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter;
    SimTK::GeneralForceSubsystem forces;
    SimTK::Force::Gravity gravity;
    SimTK::Force::DiscreteForces discrete_forces;
    SimTK::MobilizedBody::Pin pin;
    SimTK::RungeKuttaMersonIntegrator integrator;
    Real inertia_about_hinge = 0.0;
};

HingedRigidBody::HingedRigidBody(const HingedBodyProperties &properties)
    : properties_(checked(properties)), simbody_(std::make_unique<Simbody>(properties_))
{
}

HingedRigidBody::~HingedRigidBody() = default;

void HingedRigidBody::setLoad(const Vecd &force, const Eigen::Vector3d &torque_about_hinge)
{
    SimTK::State &state = simbody_->integrator.updAdvancedState();
    simbody_->discrete_forces.clearAllBodyForces(state);
    const SimTK::Vec3 torque(torque_about_hinge[0], torque_about_hinge[1], torque_about_hinge[2]);
    simbody_->discrete_forces.setOneBodyForce(state, simbody_->pin, SimTK::SpatialVec(torque, asVec3(force)));
}

void HingedRigidBody::advance(Real dt)
{
    if (!(dt > 0.0) || !std::isfinite(dt))
        throw std::runtime_error("hinged body: time step " + std::to_string(dt) + " is not positive");
    SimTK::Integrator &integrator = simbody_->integrator;
    const Real end = integrator.getTime() + dt;
    try
    {
        // Runge-Kutta-Merson at a fixed step size of dt (the coupling's step is far shorter than
        // the body's time scales), so error control has no other size to choose. Simbody keeps
        // the size of the step before: a dt more than 0.1 % longer than it is taken as a step of
        // that size and then the rest. What an advance computes thus depends on the state and
        // the previous dt, which a restart gives back (setState). The first stepTo after
        // initialize only reports the start, hence the loop.
        integrator.setFixedStepSize(dt);
        while (integrator.getTime() < end * (1.0 - 1e-14))
            integrator.stepTo(end);
        previous_step_ = dt;
    }
    catch (const std::exception &e)
    {
        throw NumericalBreakdown("hinged body: Simbody's integrator failed at t = " + std::to_string(integrator.getTime()) +
                                 " s: " + simbodyReason(e.what()));
    }
    simbody_->system.realize(integrator.getState(), SimTK::Stage::Acceleration);
    if (!std::isfinite(angle()) || !std::isfinite(angularVelocity()))
        throw NumericalBreakdown("hinged body: the motion turned NaN at t = " + std::to_string(end) + " s");
}

void HingedRigidBody::setState(Real time, Real angle, Real angular_velocity)
{
    setState(time, angle, angular_velocity, previous_step_);
}

void HingedRigidBody::setState(Real time, Real angle, Real angular_velocity, Real previous_step)
{
    if (!std::isfinite(time) || !std::isfinite(angle) || !std::isfinite(angular_velocity))
        throw InputError("hinged body: the state to set must be finite");
    if (!(previous_step >= 0.0) || !std::isfinite(previous_step))
        throw InputError("hinged body: the previous step must be non-negative and finite");
    // initialize starts the integrator's step size from its initial one; -1 is Simbody's "none",
    // as in a body that has not advanced yet.
    simbody_->integrator.setFixedStepSize(previous_step > 0.0 ? previous_step : -1.0);
    previous_step_ = previous_step;
    SimTK::State state = simbody_->integrator.getState();
    state.setTime(time);
    simbody_->pin.setOneQ(state, 0, angle);
    simbody_->pin.setOneU(state, 0, angular_velocity);
    simbody_->discrete_forces.clearAllBodyForces(state);
    simbody_->integrator.initialize(state);
    simbody_->system.realize(simbody_->integrator.getState(), SimTK::Stage::Acceleration);
}

Real HingedRigidBody::time() const { return simbody_->integrator.getTime(); }
Real HingedRigidBody::angle() const { return simbody_->pin.getOneQ(simbody_->integrator.getState(), 0); }
Real HingedRigidBody::angularVelocity() const { return simbody_->pin.getOneU(simbody_->integrator.getState(), 0); }
Real HingedRigidBody::angularAcceleration() const
{
    const SimTK::State &state = simbody_->integrator.getState();
    if (state.getSystemStage() < SimTK::Stage::Acceleration)
        simbody_->system.realize(state, SimTK::Stage::Acceleration);
    return simbody_->pin.getOneUDot(state, 0);
}
Real HingedRigidBody::inertiaAboutHinge() const { return simbody_->inertia_about_hinge; }
} // namespace bodyfit
