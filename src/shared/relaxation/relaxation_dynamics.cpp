#include "relaxation_dynamics.h"
#include "kernel_plane_integral.h"

#include <cmath>

namespace bodyfit
{
namespace
{
constexpr int plane_integral_samples = 256;
}

RelaxationAcceleration::RelaxationAcceleration(InnerRelation &inner, bool level_set_correction)
    : LocalDynamics(inner.body()), inner_(inner), kernel_(inner.body().kernel()),
      level_set_(inner.body().shape().levelSet()), level_set_correction_(level_set_correction),
      cutoff_(inner.body().kernel().cutoffRadius()), dx_(inner.body().dx()), positions_(particles_.positions()),
      volumes_(particles_.volumes()),
      kernel_gradient_sum_(particles_.registerVariable<Vecd>("KernelGradientSum", Vecd::Zero())),
      acceleration_(particles_.registerVariable<Vecd>("Acceleration", Vecd::Zero())),
      phi_(particles_.registerVariable<Real>("Phi", 0.0))
{
    plane_integral_table_.resize(plane_integral_samples + 1);
    for (int n = 0; n <= plane_integral_samples; ++n)
        plane_integral_table_[n] = kernelIntegralOverPlane(kernel_, cutoff_ * n / plane_integral_samples);
}

Real RelaxationAcceleration::planeIntegral(Real phi) const
{
    const Real x = std::min(std::abs(phi) / cutoff_, 1.0) * plane_integral_samples;
    const int n = std::min(static_cast<int>(x), plane_integral_samples - 1);
    const Real t = x - n;
    return (1.0 - t) * plane_integral_table_[n] + t * plane_integral_table_[n + 1];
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
