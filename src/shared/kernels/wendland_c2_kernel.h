// Wendland C2 kernel, W(q) = alpha (1 - q/2)^4 (1 + 2q) for q = r/h in [0, 2]. Inline: it is
// evaluated once per neighbour in every hot loop.
#pragma once

#include "base_data_type.h"
#include "kernel_normalization.h"

namespace bodyfit
{
class WendlandC2Kernel
{
  public:
    /** The default smoothing length ratio h / dx used throughout the library. */
    static constexpr Real default_h_ratio = 1.05;

    explicit WendlandC2Kernel(Real smoothing_length)
        : h_(smoothing_length), inv_h_(1.0 / smoothing_length),
          alpha_(wendlandC2Normalization(smoothing_length)), minus_five_alpha_over_h2_(-5.0 * alpha_ * inv_h_ * inv_h_) {}

    Real smoothingLength() const { return h_; }
    Real cutoffRadius() const { return 2.0 * h_; }

    Real W(Real r) const
    {
        const Real q = r * inv_h_;
        if (q >= 2.0)
            return 0.0;
        const Real s = 1.0 - 0.5 * q;
        const Real s2 = s * s;
        return alpha_ * s2 * s2 * (1.0 + 2.0 * q);
    }
    /** dW/dr = -5 alpha q (1 - q/2)^3 / h; negative inside the support. */
    Real dW(Real r) const
    {
        const Real q = r * inv_h_;
        if (q >= 2.0)
            return 0.0;
        const Real s = 1.0 - 0.5 * q;
        return -5.0 * alpha_ * inv_h_ * q * s * s * s;
    }

    /** dW/dr / r = -5 alpha (1 - q/2)^3 / h^2, finite at r = 0: the factor of r_ij in
     *  grad W_ij, without a division per neighbour. */
    Real dWOverR(Real r) const
    {
        const Real q = r * inv_h_;
        if (q >= 2.0)
            return 0.0;
        const Real s = 1.0 - 0.5 * q;
        return minus_five_alpha_over_h2_ * s * s * s;
    }

  private:
    Real h_, inv_h_, alpha_, minus_five_alpha_over_h2_;
};
} // namespace bodyfit
