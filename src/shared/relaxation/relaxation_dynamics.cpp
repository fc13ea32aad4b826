#include "relaxation_dynamics.h"
#include "mesh_iterators.h"

#include <cmath>

namespace bodyfit
{
RelaxationAcceleration::RelaxationAcceleration(InnerRelation &inner, bool level_set_correction,
                                               CloseRangeRepulsion repulsion)
    : LocalDynamics(inner.body()), inner_(inner), kernel_(inner.body().kernel()),
      level_set_(inner.body().shape().levelSet()), level_set_correction_(level_set_correction),
      cutoff_(inner.body().kernel().cutoffRadius()), cutoff_squared_(cutoff_ * cutoff_), dx_(inner.body().dx()), repulsion_(repulsion), positions_(particles_.positions()),
      volumes_(particles_.volumes()),
      kernel_gradient_sum_(particles_.registerVariable<Vecd>("KernelGradientSum", Vecd::Zero())),
      acceleration_(particles_.registerVariable<Vecd>("Acceleration", Vecd::Zero())),
      phi_(particles_.registerVariable<Real>("Phi", 0.0)), normal_(particles_.registerVariable<Vecd>("Normal", Vecd::Zero()))
{
    if (level_set_correction_)
        missing_neighbours_.emplace(level_set_, kernel_, dx_);
}

Real RelaxationTimeStep::stableTimeStep(const WendlandC2Kernel &kernel, Real dx)
{
    // K = 2 sum_j V d^2 W / dx_i^2 over the lattice neighbours (d^2 W by differences of dW).
    const Real cutoff = kernel.cutoffRadius(), volume = std::pow(dx, Dimensions), e = 1e-6 * dx;
    const int reach = static_cast<int>(std::ceil(cutoff / dx));
    Real stiffness = 0.0;
    forEachIndexInBox(Arrayi::Constant(-reach), Arrayi::Constant(reach + 1), [&](const Arrayi &n) {
        const Vecd offset = n.cast<Real>().matrix() * dx;
        const Real r = offset.norm();
        if (r == 0.0 || r >= cutoff)
            return;
        const Real d2W = (kernel.dW(r + e) - kernel.dW(r - e)) / (2.0 * e);
        const Real along = offset[0] * offset[0] / (r * r);
        stiffness += 2.0 * volume * (d2W * along + kernel.dW(r) / r * (1.0 - along));
    });
    // The lattice overshoots beyond sqrt(2 / K); the disordered configurations relaxation meets
    // are stiffer in places, and 0.3 of that (so dt^2 K / 2 = 0.3) is the largest step at which the
    // sphere's interior residual keeps falling (0.45 left it at 0.005, seven times higher).
    return std::sqrt(0.3 * 2.0 / stiffness);
}

InteriorResidual::InteriorResidual(SPHBody &body)
    : LocalDynamics(body), phi_(body.particles().getVariable<Real>("Phi")),
      kernel_gradient_sum_(body.particles().getVariable<Vecd>("KernelGradientSum")),
      interior_phi_(-2.0 * body.kernel().smoothingLength()), dx_(body.dx())
{
}
} // namespace bodyfit
