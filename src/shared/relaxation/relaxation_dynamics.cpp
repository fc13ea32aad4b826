#include "relaxation_dynamics.h"

#include <cmath>

namespace bodyfit
{
RelaxationAcceleration::RelaxationAcceleration(InnerRelation &inner, bool level_set_correction)
    : LocalDynamics(inner.body()), inner_(inner), kernel_(inner.body().kernel()),
      level_set_(inner.body().shape().levelSet()), level_set_correction_(level_set_correction),
      cutoff_(inner.body().kernel().cutoffRadius()), dx_(inner.body().dx()), positions_(particles_.positions()),
      volumes_(particles_.volumes()),
      kernel_gradient_sum_(particles_.registerVariable<Vecd>("KernelGradientSum", Vecd::Zero())),
      acceleration_(particles_.registerVariable<Vecd>("Acceleration", Vecd::Zero())),
      phi_(particles_.registerVariable<Real>("Phi", 0.0))
{
    if (level_set_correction_)
        missing_neighbours_.emplace(level_set_, kernel_, dx_);
}

Real RelaxationTimeStep::outputResult(Real max_squared_acceleration) const
{
    const Real max_acceleration = std::sqrt(std::max(max_squared_acceleration, 0.0));
    // A perfectly balanced configuration has no acceleration: any step is then as good as none.
    return max_acceleration > 0.0 ? 0.25 * std::sqrt(h_ / max_acceleration) : 0.0;
}

InteriorResidual::InteriorResidual(SPHBody &body)
    : LocalDynamics(body), phi_(body.particles().getVariable<Real>("Phi")),
      kernel_gradient_sum_(body.particles().getVariable<Vecd>("KernelGradientSum")),
      interior_phi_(-2.0 * body.kernel().smoothingLength()), dx_(body.dx())
{
}
} // namespace bodyfit
