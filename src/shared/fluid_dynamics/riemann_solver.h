// The acoustic Riemann solver between two particles of one weakly-compressible fluid (Zhang, Hu &
// Adams, JCP 340, 2017): the interface pressure and velocity of the linearised problem, written as
// the plain average plus a dissipative jump. The velocity jump's dissipation is limited (factor 3
// on u_jump / c0, capped at 1), so smooth flows see little of it; the pressure jump's is not.
// Unlimited, the velocity jump's dissipation is linear in u_jump: it then damps the particle-scale
// noise of a fluid at rest, which the limited form, quadratic for small jumps, leaves alone.
#pragma once

#include "weakly_compressible_fluid.h"

#include <algorithm>
#include <cmath>

namespace bodyfit
{
class AcousticRiemannSolver
{
  public:
    static constexpr Real limiter_coefficient = 3.0;

    explicit AcousticRiemannSolver(const WeaklyCompressibleFluid &fluid, bool limited = true)
        : rho0c0_(fluid.referenceDensity() * fluid.soundSpeed()), inv_rho0c0_(1.0 / rho0c0_),
          inv_c0_(1.0 / fluid.soundSpeed()), limited_(limited) {}

    /** The dissipative part of the interface pressure for u_jump = (v_i - v_j) . e_ij. */
    Real dissipativePressureJump(Real u_jump) const
    {
        // max(x, 0) as (x + |x|) / 2, exact and without a branch: the sign of u_jump is a coin
        // toss from pair to pair, which a branch mispredicts half the time.
        const Real x = limiter_coefficient * (u_jump * inv_c0_);
        const Real limiter = std::min(Real(0.5) * (x + std::abs(x)), Real(1));
        return rho0c0_ * u_jump * (limited_ ? limiter : Real(1));
    }
    /** The dissipative part of the interface velocity for p_jump = p_i - p_j. */
    Real dissipativeVelocityJump(Real p_jump) const { return p_jump * inv_rho0c0_; }

  private:
    Real rho0c0_, inv_rho0c0_, inv_c0_;
    bool limited_;
};

/** The acoustic Riemann solver between particles of two fluids of impedances z_i = rho0_i c0_i
 *  and z_j (Rezavand, Zhang & Hu, JCP 404, 2020): the interface pressure is the impedance-weighted
 *  mean p* = (z_j p_i + z_i p_j) / (z_i + z_j), the interface velocity u* = (z_i u_i + z_j u_j) /
 *  (z_i + z_j), each plus its dissipative jump. Each function returns twice its interface value,
 *  as the single-fluid solver's do, so that with z_i = z_j both reduce to it. A light phase (air)
 *  against a heavy one (water) then sees the heavy phase as a moving wall, and the heavy phase
 *  sees the light one as a free surface at the light phase's pressure. */
class TwoPhaseRiemannSolver
{
  public:
    TwoPhaseRiemannSolver(const WeaklyCompressibleFluid &fluid_i, const WeaklyCompressibleFluid &fluid_j,
                          bool limited = true)
        : TwoPhaseRiemannSolver(fluid_i.referenceDensity() * fluid_i.soundSpeed(),
                                fluid_j.referenceDensity() * fluid_j.soundSpeed(),
                                2.0 / (fluid_i.soundSpeed() + fluid_j.soundSpeed()), limited)
    {
    }

    /** 2 p* without dissipation. */
    Real pressureSum(Real p_i, Real p_j) const { return weight_i_ * p_i + weight_j_ * p_j; }
    /** 2 p* grad W with each side's pressure acting through its own corrected kernel gradient. */
    Vecd pressureSum(Real p_i, const Vecd &gradient_i, Real p_j, const Vecd &gradient_j) const
    {
        return (weight_i_ * p_i) * gradient_i + (weight_j_ * p_j) * gradient_j;
    }
    /** 2 (u_i - u*) for u_jump = (v_i - v_j) . e_ij, without dissipation. */
    Real velocityJump(Real u_jump) const { return weight_i_ * u_jump; }
    /** The dissipative part of 2 p*: the harmonic mean of the impedances times u_jump, limited as
     *  the single-fluid solver limits it. */
    Real dissipativePressureJump(Real u_jump) const
    {
        const Real x = AcousticRiemannSolver::limiter_coefficient * (u_jump * inv_c_);
        const Real limiter = std::min(Real(0.5) * (x + std::abs(x)), Real(1));
        return harmonic_impedance_ * u_jump * (limited_ ? limiter : Real(1));
    }
    /** The dissipative part of 2 u* for p_jump = p_i - p_j. */
    Real dissipativeVelocityJump(Real p_jump) const { return p_jump * two_over_z_sum_; }

  private:
    TwoPhaseRiemannSolver(Real z_i, Real z_j, Real inv_c, bool limited)
        : weight_i_(2.0 * z_j / (z_i + z_j)), weight_j_(2.0 * z_i / (z_i + z_j)),
          harmonic_impedance_(2.0 * z_i * z_j / (z_i + z_j)), two_over_z_sum_(2.0 / (z_i + z_j)), inv_c_(inv_c),
          limited_(limited)
    {
    }

    Real weight_i_, weight_j_, harmonic_impedance_, two_over_z_sum_, inv_c_;
    bool limited_;
};
} // namespace bodyfit
