// A rigid body on a pin joint to the ground (a flap on its hinge), integrated by Simbody: a
// MultibodySystem with the body a MobilizedBody::Pin about the z axis through the hinge, gravity
// along -y, an optional linear damper on the pin (a power take-off) and the fluid's load passed
// through Force::DiscreteForces. The same in 2-D (the x-y plane) and in 3-D (a hinge axis along z).
// Simbody stays behind this header, so case programs need none of its includes.
#pragma once

#include "base_data_type.h"

#include <Eigen/Dense>
#include <memory>

namespace bodyfit
{
struct HingedBodyProperties
{
    Real mass = 0.0;                        // kg
    Vecd centre_of_mass = Vecd::Zero();     // m, where it lies at angle 0
    Real inertia = 0.0;                     // kg m^2, about the z axis through the centre of mass
    Vecd hinge = Vecd::Zero();              // m, a point of the pin's axis
    Real damping = 0.0;                     // N m s, torque = -damping * angular velocity
    Real gravity = 9.81;                    // m/s^2, along -y
};

class HingedRigidBody
{
  public:
    /** Throws InputError for a mass or inertia that is not positive and finite, a negative
     *  damping or gravity, or a NaN position. */
    explicit HingedRigidBody(const HingedBodyProperties &properties);
    ~HingedRigidBody();
    HingedRigidBody(const HingedRigidBody &) = delete;
    HingedRigidBody &operator=(const HingedRigidBody &) = delete;

    /** The external load held until the next call: a force through the hinge and a torque about
     *  it (the fluid's, summed over the body's particles). Only its z moment turns the body. */
    void setLoad(const Vecd &force, const Eigen::Vector3d &torque_about_hinge);
    /** Integrates over dt under gravity, damping and the load. Throws std::runtime_error if
     *  Simbody fails or the motion turns NaN. */
    void advance(Real dt);

    /** Puts the body at an angle and angular velocity at a time (a released pendulum); the load
     *  is cleared. */
    void setState(Real time, Real angle, Real angular_velocity);
    /** The same, and the integrator goes on as after an advance of previous_step (a restart:
     *  the next advance then takes the same steps as in the run that wrote it, see advance). */
    void setState(Real time, Real angle, Real angular_velocity, Real previous_step);
    /** The dt of the last advance, 0 before the first: with the angle, angular velocity and
     *  time, all a restart needs to continue bit for bit. */
    Real previousStep() const { return previous_step_; }

    Real time() const;
    Real angle() const;               // rad, anticlockwise about z, 0 at the start
    Real angularVelocity() const;     // rad/s
    Real angularAcceleration() const; // rad/s^2, from the state reached by the last advance
    /** The moment of inertia about the pin's axis, I_cm + m d^2. */
    Real inertiaAboutHinge() const;
    const HingedBodyProperties &properties() const { return properties_; }

  private:
    struct Simbody;
    HingedBodyProperties properties_;
    std::unique_ptr<Simbody> simbody_;
    Real previous_step_ = 0.0;
};
} // namespace bodyfit
