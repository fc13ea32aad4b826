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
} // namespace bodyfit
