// The force (and torque about a point) that a fluid exerts on a solid body or a part of one: on the
// solid side, minus the sum of the pair forces the fluid's wall boundary condition puts on each
// fluid particle i from each wall particle j, computed by the same functions (wall_pair_force.h),
// so action = reaction:
//   pressure  f_ij = -(p_i + p_w) dW_ij V_i V_j e_ij, p_w = wallPressure(...) (hydrostatic along
//             the pair with the fluid's prior acceleration relative to the wall's),
//   viscous   f_ij = wallViscousPairForce(mu, v_i, v_w, ...) (no-slip ghost velocity),
// with e_ij = (r_i - r_j) / r_ij and V = Volume (= Mass / Density). F_solid = -sum_ij f_ij,
// torque = sum_j (r_j - point) x F_j. The per-particle force is kept as "PressureForceFromFluid"
// and "ViscousForceFromFluid" on the solid (Vecd), for snapshots.
#pragma once

#include "body_part.h"
#include "contact_relation.h"
#include "weakly_compressible_fluid.h"

#include <Eigen/Dense>

namespace bodyfit
{
struct FluidLoad
{
    Vecd pressure_force = Vecd::Zero();
    Vecd viscous_force = Vecd::Zero();
    /** About the point given; in 2-D only z is non-zero. */
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    Vecd force() const { return pressure_force + viscous_force; }
};

class FluidForceOnSolid
{
  public:
    /** The fluid needs a WeaklyCompressibleFluid material (its viscosity mu; 0: pressure only) and
     *  the variables initializeFluidParticles registers ("Pressure", "Density", "Velocity",
     *  "PriorAcceleration"); the solid's "Velocity" and "Acceleration" are read where registered
     *  (zero otherwise). Throws InputError naming what is missing. */
    FluidForceOnSolid(SPHBody &solid, SPHBody &fluid);
    /** On a part of the solid only (a flap, a sensor's patch). */
    FluidForceOnSolid(BodyPart &solid_part, SPHBody &fluid);

    /** The fluid's pressure-term scale (FluidTimeStepper::pressureGradientScale()), 1 unless set. */
    void setPressureGradientScale(Real scale) { pressure_scale_ = scale; }

    /** Sums over the solid's (part's) particles now; reads the fluid's cell-linked list, which
     *  must be current. */
    FluidLoad measure(const Vecd &torque_point = Vecd::Zero());

  private:
    SPHBody &solid_;
    BodyPart *part_ = nullptr;
    SPHBody &fluid_;
    ContactRelation contact_;
    Real mu_;
    Real pressure_scale_ = 1.0;
    ParticleVariable<Vecd> &pressure_force_, &viscous_force_;
};
} // namespace bodyfit
