// A solid body (or body part) turned as one rigid body about the z axis through a fixed point (a
// flap about its hinge): from the angle, angular velocity and acceleration, each particle's
// position r = p + R(angle) (r0 - p), velocity w x (r - p), acceleration a x (r - p) - w^2 (r - p)
// and wall normal R(angle) n0, as the fluid's wall boundary condition reads them. The body's
// cell-linked list must be rebuilt after it moved.
#pragma once

#include "particle_dynamics.h"

#include <cmath>

namespace bodyfit
{
struct RotationState
{
    Real angle = 0.0;                // rad, anticlockwise about z
    Real angular_velocity = 0.0;     // rad/s
    Real angular_acceleration = 0.0; // rad/s^2
};

class RigidRotationMotion : public LocalDynamics
{
  public:
    /** The particles need the wall variables (initializeWallParticles); their positions and
     *  normals now are those at angle 0. */
    RigidRotationMotion(SPHBody &solid, const Vecd &pivot) : RigidRotationMotion(solid, nullptr, pivot) {}
    RigidRotationMotion(BodyPart &solid_part, const Vecd &pivot) : RigidRotationMotion(solid_part.body(), &solid_part, pivot) {}

    /** The state the next exec moves the particles to. */
    void setState(const RotationState &state) { state_ = state; }
    const RotationState &state() const { return state_; }
    const Vecd &pivot() const { return pivot_; }
    /** Where a point fixed to the body at angle 0 is now (a sensor on the flap). */
    Vecd transform(const Vecd &point0) const { return pivot_ + rotation_ * (point0 - pivot_); }

    void setupDynamics(Real)
    {
        rotation_ = Matd::Identity();
        const Real c = std::cos(state_.angle), s = std::sin(state_.angle);
        rotation_(0, 0) = c, rotation_(0, 1) = -s, rotation_(1, 0) = s, rotation_(1, 1) = c;
    }
    void update(std::size_t i, Real)
    {
        const Vecd arm = rotation_ * (pos0_[i] - pivot_);
        pos_[i] = pivot_ + arm;
        vel_[i] = state_.angular_velocity * perpendicular(arm);
        acc_[i] = state_.angular_acceleration * perpendicular(arm) - state_.angular_velocity * state_.angular_velocity * arm;
        normal_[i] = rotation_ * normal0_[i];
    }

  private:
    RigidRotationMotion(SPHBody &solid, BodyPart *part, const Vecd &pivot)
        : LocalDynamics(solid), pivot_(pivot), pos_(particles_.positions()),
          pos0_(particles_.registerVariable<Vecd>("InitialPosition", Vecd::Zero())),
          vel_(particles_.getVariable<Vecd>("Velocity", "RigidRotationMotion")),
          acc_(particles_.getVariable<Vecd>("Acceleration", "RigidRotationMotion")),
          normal_(particles_.getVariable<Vecd>("NormalDirection", "RigidRotationMotion")),
          normal0_(particles_.registerVariable<Vecd>("InitialNormalDirection", Vecd::Zero()))
    {
        part_ = part;
        const auto keep = [&](std::size_t i) { pos0_[i] = pos_[i], normal0_[i] = normal_[i]; };
        if (part)
            for (std::size_t i : part->particleIndices())
                keep(i);
        else
            for (std::size_t i = 0; i < particles_.size(); ++i)
                keep(i);
    }
    /** z x v: v turned a quarter anticlockwise in the x-y plane. */
    static Vecd perpendicular(const Vecd &v)
    {
        Vecd out = Vecd::Zero();
        out[0] = -v[1], out[1] = v[0];
        return out;
    }

    Vecd pivot_;
    RotationState state_;
    Matd rotation_ = Matd::Identity();
    ParticleVariable<Vecd> &pos_, &pos0_, &vel_, &acc_, &normal_, &normal0_;
};
} // namespace bodyfit
