#include "lattice_gradient_consistency.h"
#include "mesh_iterators.h"

#include <cmath>

namespace bodyfit
{
Real latticeGradientConsistency(const WendlandC2Kernel &kernel, Real dx)
{
    const int reach = static_cast<int>(std::ceil(kernel.cutoffRadius() / dx));
    Real sum = 0.0;
    forEachIndexInBox(Arrayi::Constant(-reach), Arrayi::Constant(reach + 1), [&](const Arrayi &n) {
        const Real r = n.cast<Real>().matrix().norm() * dx;
        if (r > 0.0)
            sum -= kernel.dW(r) / r * std::pow(n[0] * dx, 2) * std::pow(dx, Dimensions);
    });
    return sum;
}
} // namespace bodyfit
