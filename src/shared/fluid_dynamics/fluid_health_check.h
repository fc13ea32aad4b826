// Stops a run whose fluid has broken down, naming where: the first particle whose density,
// velocity or position is not finite, whose speed exceeds the sound speed or whose density is
// farther from rho0 than a fraction of it (20 % by default: a weakly-compressible liquid stays
// within about 1 %; a gas enclosed by a liquid, an air pocket the liquid closes in, is compressed
// by it and may be given more).
#pragma once

#include "particle_dynamics.h"
#include "weakly_compressible_fluid.h"

#include <limits>

namespace bodyfit
{
class FluidHealthCheck : public LocalDynamics
{
  public:
    struct FirstIndex
    {
        using ValueType = Real;
        static Real reference() { return std::numeric_limits<Real>::max(); }
        static Real combine(Real a, Real b) { return std::min(a, b); }
    };
    using Operation = FirstIndex;

    explicit FluidHealthCheck(SPHBody &fluid, Real largest_density_change = 0.2);

    /** Step and time for the message. */
    void setStep(std::size_t step, Real time)
    {
        step_ = step;
        time_ = time;
    }
    Real reduce(std::size_t i, Real) const
    {
        const Real rho = rho_[i], speed_squared = vel_[i].squaredNorm();
        const bool healthy = std::abs(rho - rho0_) <= largest_change_ && speed_squared <= c0_squared_ &&
                             pos_[i].allFinite();
        return healthy ? std::numeric_limits<Real>::max() : Real(i);
    }
    /** Throws NumericalBreakdown describing the first broken particle, if any. */
    bool outputResult(Real first) const;

  private:
    Real rho0_, c0_squared_, largest_change_;
    const ParticleVariable<Real> &rho_;
    const ParticleVariable<Vecd> &vel_, &pos_;
    std::size_t step_ = 0;
    Real time_ = 0.0;
};
} // namespace bodyfit
