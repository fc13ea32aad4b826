// A solid body on a Simbody pin, turned by the fluid around it: per acoustic step, the fluid's
// pressure and viscous load on the body (torque about the hinge, FluidForceOnSolid) goes to the
// HingedRigidBody, which integrates over the same step, and the body's particles take its new
// state (RigidRotationMotion) and rebuild their cell-linked list. The body is held at rest until
// released. Its state is saved to and restored from a restart file's named values.
#pragma once

#include "fluid_force_on_solid.h"
#include "hinged_rigid_body.h"
#include "particle_dynamics.h"
#include "restart_file.h"
#include "rigid_rotation_motion.h"

namespace bodyfit
{
class HingedBodyCoupling
{
  public:
    /** The solid needs the wall variables (initializeWallParticles), the fluid a
     *  WeaklyCompressibleFluid's. load_scale multiplies the fluid's load (in 2-D, the body's
     *  width: the load of a 2-D fluid is per metre). */
    HingedBodyCoupling(SPHBody &solid, SPHBody &fluid, const HingedBodyProperties &properties, Real load_scale = 1.0);

    /** From rest at `time`; before it the body is held. */
    void release(Real time);
    bool released() const { return released_; }
    /** One coupling step of dt: load, Simbody over dt, particles moved (nothing while held). */
    void acousticStep(Real dt);
    /** The fluid's load now, scaled (the fluid's cell-linked list must be current). */
    FluidLoad load();

    const RotationState &state() const { return motion_.state(); }
    /** Where a point fixed to the body at rest is now (a sensor on it). */
    Vecd transform(const Vecd &point0) const { return motion_.transform(point0); }
    const HingedRigidBody &body() const { return hinge_; }
    /** Wall time spent in Simbody. */
    double simbodySeconds() const { return simbody_seconds_; }

    /** Its state as named restart values (prefix + "angle", ...), and back: the body's time,
     *  angle, angular velocity and previous step (see HingedRigidBody::setState), so that a
     *  resumed run continues bit for bit. */
    void save(RestartState &state, const std::string &prefix) const;
    void restore(const RestartState &state, const std::string &prefix);

  private:
    SPHBody &solid_;
    HingedRigidBody hinge_;
    SimpleDynamics<RigidRotationMotion> motion_;
    FluidForceOnSolid load_;
    Real load_scale_;
    bool released_ = false;
    double simbody_seconds_ = 0.0;
};
} // namespace bodyfit
