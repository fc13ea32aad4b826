// Integral of a radial kernel over a plane at distance s from its centre, in 3-D:
// 2 pi * integral_0^inf W(sqrt(s^2 + rho^2)) rho d rho. It is the rate at which the kernel's
// mass beyond a flat surface grows as the particle approaches it.
#pragma once

#include "base_data_type.h"
#include <cmath>

namespace bodyfit
{
template <class Kernel>
Real kernelIntegralOverPlane(const Kernel &kernel, Real s, int intervals = 400)
{
    const Real cutoff = kernel.cutoffRadius();
    s = std::abs(s);
    if (s >= cutoff)
        return 0.0;
    // Substituting r = sqrt(s^2 + rho^2) turns it into 2 pi * integral_s^cutoff W(r) r dr.
    const Real width = (cutoff - s) / intervals;
    Real sum = 0.0;
    for (int n = 0; n <= intervals; ++n)
    {
        const Real r = s + n * width;
        const Real weight = (n == 0 || n == intervals) ? 1.0 : (n % 2 ? 4.0 : 2.0);
        sum += weight * kernel.W(r) * r;
    }
    return 2.0 * M_PI * sum * width / 3.0;
}
} // namespace bodyfit
