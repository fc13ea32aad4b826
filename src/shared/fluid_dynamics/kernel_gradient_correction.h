// The kernel gradient correction matrix of each fluid particle, for a pressure gradient that is
// exact for a linear pressure field on any arrangement of neighbours (Bonet & Lok's correction,
// weighted as Zhang, Rezavand & Hu do for free surfaces). The uncorrected pressure term is exact
// only where the kernel gradients sum to zero and their first moment is the identity; near the
// free surface, and on the disordered particles a wave leaves behind, neither holds, and its
// error acts on a travelling wave as a drag that takes its height; with the correction it keeps it.
//
// A_i = -sum_j V_j dW_ij/r_ij (r_ij x r_ij) over the fluid's own neighbours, its walls and any other
// fluid (the identity on a full lattice); B_i = w A_i^-1 + (1 - w) I with w = det A / (det A +
// max(alpha - det A, 0)): the inverse where the support is well filled (det A >= alpha, a free
// surface included), blended towards the identity where it is not (a splash's few particles),
// since there A is near singular. PressureRelaxationRiemann reads B ("KernelGradientCorrection")
// when built with it; it is computed once per advection step, with the density summation.
#pragma once

#include "fluid_interaction.h"

namespace bodyfit
{
class KernelGradientCorrection : public FluidInteraction
{
  public:
    /** Registers "KernelGradientCorrection" (the identity until the first exec). Throws
     *  InputError unless alpha lies in [0, 1]. */
    KernelGradientCorrection(InnerRelation &inner, ContactRelation &contact, Real alpha = 0.3);
    explicit KernelGradientCorrection(ComplexRelation &complex, Real alpha = 0.3)
        : KernelGradientCorrection(complex.inner(), complex.contact(), alpha) {}

    void interaction(std::size_t i, Real)
    {
        Matd moment = Matd::Zero();
        inner_.forEachNeighbor(i, [&](std::size_t j, const Vecd &r_ij, Real r) {
            moment -= (kernel_.dWOverR(r) * volume_[j]) * r_ij * r_ij.transpose();
        });
        for (const WallContact &wall : walls_)
            wall.forEachNeighbor(positions_[i], [&](std::size_t j, const Vecd &r_ij, Real r) {
                moment -= (kernel_.dWOverR(r) * wall.state.volume[j]) * r_ij * r_ij.transpose();
            });
        for (const FluidContact &other : fluids_)
            other.forEachNeighbor(positions_[i], [&](std::size_t j, const Vecd &r_ij, Real r) {
                moment -= (kernel_.dWOverR(r) * other.volume[j]) * r_ij * r_ij.transpose();
            });
        correction_[i] = moment;
    }

    /** Inverts after every particle's interaction, so that each holds its own moment till then. */
    void update(std::size_t i, Real)
    {
        const Matd &moment = correction_[i];
        const Real det = moment.determinant();
        const Real deficit = std::max(alpha_ - det, Real(0));
        if (!(det > 0.0)) // no neighbours, or all on one line: nothing to correct with
        {
            correction_[i] = Matd::Identity();
            return;
        }
        const Real w = det / (det + deficit);
        correction_[i] = w * moment.inverse() + (1.0 - w) * Matd::Identity();
    }

    /** B of every particle, for the pressure term. */
    const ParticleVariable<Matd> &matrices() const { return correction_; }

  private:
    Real alpha_;
    ParticleVariable<Real> &volume_;
    ParticleVariable<Matd> &correction_;
};
} // namespace bodyfit
