// A local dynamics of this case's own: the kernel sum s_i = sum_j V_j W_ij (j = i included). In
// a full, even neighbourhood it is 1; gaps or crowding move it away from 1, so its spread over
// the interior says how evenly the relaxation filled the body.
#pragma once

#include "bodyfit.h"

#include <cmath>

/** Interaction: reads the neighbours of particle i and writes only KernelSum[i]. */
class KernelSum : public bodyfit::LocalDynamics
{
  public:
    explicit KernelSum(bodyfit::InnerRelation &inner)
        : LocalDynamics(inner.body()), inner_(inner), kernel_(inner.body().kernel()),
          volume_(particles_.volumes()), kernel_sum_(particles_.registerVariable<bodyfit::Real>("KernelSum", 0.0))
    {
    }

    void interaction(std::size_t i, bodyfit::Real)
    {
        bodyfit::Real sum = volume_[i] * kernel_.W(0.0);
        inner_.forEachNeighbor(i, [&](std::size_t j, const bodyfit::Vecd &, bodyfit::Real r) {
            sum += volume_[j] * kernel_.W(r);
        });
        kernel_sum_[i] = sum;
    }

  private:
    const bodyfit::InnerRelation &inner_;
    const bodyfit::WendlandC2Kernel &kernel_;
    const bodyfit::ParticleVariable<bodyfit::Real> &volume_;
    bodyfit::ParticleVariable<bodyfit::Real> &kernel_sum_;
};

/** Reduction: the largest |s_i - 1| over particles deeper than the kernel's reach, whose
 *  neighbourhood the surface does not cut. Needs the relaxation's Phi and KernelSum above. */
class InteriorKernelSumError : public bodyfit::LocalDynamics
{
  public:
    using Operation = bodyfit::ReduceMax;

    explicit InteriorKernelSumError(bodyfit::SPHBody &body)
        : LocalDynamics(body), depth_(body.kernel().cutoffRadius()),
          phi_(particles_.getVariable<bodyfit::Real>("Phi", "InteriorKernelSumError")),
          kernel_sum_(particles_.getVariable<bodyfit::Real>("KernelSum", "InteriorKernelSumError"))
    {
    }

    bodyfit::Real reduce(std::size_t i, bodyfit::Real) const
    {
        return phi_[i] < -depth_ ? std::abs(kernel_sum_[i] - 1.0) : 0.0;
    }
    bodyfit::Real outputResult(bodyfit::Real result) const { return result; }

  private:
    bodyfit::Real depth_;
    const bodyfit::ParticleVariable<bodyfit::Real> &phi_, &kernel_sum_;
};
