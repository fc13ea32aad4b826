// This case's own terms. PorousScreen: a porous screen across the tank, the band x0 <= x <= x1,
// in which the water feels Darcy's drag a = -k v (k = mu / (rho K) for a screen of permeability
// K), added to the prior acceleration after gravity has set it. WaterBeyond: the share of the
// water's particles beyond x (past the screen).
#pragma once

#include "bodyfit_fluids.h"

/** Simple dynamics: writes only PriorAcceleration[i]. */
class PorousScreen : public bodyfit::LocalDynamics
{
  public:
    PorousScreen(bodyfit::SPHBody &fluid, bodyfit::Real x0, bodyfit::Real x1, bodyfit::Real drag_rate)
        : LocalDynamics(fluid), x0_(x0), x1_(x1), drag_rate_(drag_rate), positions_(particles_.positions()),
          velocity_(particles_.getVariable<bodyfit::Vecd>("Velocity", "PorousScreen")),
          prior_acceleration_(particles_.getVariable<bodyfit::Vecd>("PriorAcceleration", "PorousScreen"))
    {
    }

    void update(std::size_t i, bodyfit::Real)
    {
        const bodyfit::Real x = positions_[i][0];
        if (x >= x0_ && x <= x1_)
            prior_acceleration_[i] -= drag_rate_ * velocity_[i];
    }

  private:
    bodyfit::Real x0_, x1_, drag_rate_;
    const bodyfit::ParticleVariable<bodyfit::Vecd> &positions_, &velocity_;
    bodyfit::ParticleVariable<bodyfit::Vecd> &prior_acceleration_;
};

/** Reduce dynamics: the share of the particles beyond x. */
class WaterBeyond : public bodyfit::LocalDynamics
{
  public:
    using Operation = bodyfit::ReduceSum;

    WaterBeyond(bodyfit::SPHBody &fluid, bodyfit::Real x) : LocalDynamics(fluid), x_(x), positions_(particles_.positions()) {}

    bodyfit::Real reduce(std::size_t i, bodyfit::Real) const { return positions_[i][0] > x_ ? 1.0 : 0.0; }
    bodyfit::Real outputResult(bodyfit::Real count) const { return count / bodyfit::Real(positions_.size()); }

  private:
    bodyfit::Real x_;
    const bodyfit::ParticleVariable<bodyfit::Vecd> &positions_;
};
