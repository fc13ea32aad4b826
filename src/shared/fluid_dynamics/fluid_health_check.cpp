#include "fluid_health_check.h"
#include "bodyfit_error.h"

#include <sstream>
#include <stdexcept>

namespace bodyfit
{
FluidHealthCheck::FluidHealthCheck(SPHBody &fluid, Real largest_density_change)
    : LocalDynamics(fluid), rho0_(fluid.material<WeaklyCompressibleFluid>().referenceDensity()),
      c0_squared_(std::pow(fluid.material<WeaklyCompressibleFluid>().soundSpeed(), 2)),
      largest_change_(largest_density_change * rho0_),
      rho_(particles_.getVariable<Real>("Density", "FluidHealthCheck")),
      vel_(particles_.getVariable<Vecd>("Velocity", "FluidHealthCheck")), pos_(particles_.positions())
{
    if (!(largest_density_change > 0.0) || !std::isfinite(largest_density_change))
        throw InputError("FluidHealthCheck of '" + fluid.name() + "': the largest density change must be a positive fraction of rho0");
}

bool FluidHealthCheck::outputResult(Real first) const
{
    if (first == std::numeric_limits<Real>::max())
        return true;
    const std::size_t i = static_cast<std::size_t>(first);
    std::ostringstream message;
    message << "fluid body '" << body_.name() << "' broke down at advection step " << step_ << " (t = " << time_
            << " s): particle " << i << " at (" << pos_[i].transpose() << ") has density " << rho_[i]
            << " (rho0 " << rho0_ << ") and speed " << vel_[i].norm() << " (c0 " << std::sqrt(c0_squared_)
            << "); the time step or the sound speed may be too small for the flow";
    throw NumericalBreakdown(message.str());
}
} // namespace bodyfit
