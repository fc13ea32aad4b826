#include "fluid_run_estimate.h"
#include "memory_estimate.h"

namespace bodyfit
{
FluidRunEstimate::FluidRunEstimate(std::size_t particles, Real duration, Real c0, Real max_speed, Real h,
                                   Real advection_cfl, Real acoustic_cfl)
    : particles(particles), acoustic_steps(duration * ((c0 + max_speed) / (acoustic_cfl * h) + 0.5 * max_speed / (advection_cfl * h))),
      bytes(base_bytes + double(particles) * bytes_per_particle)
{
}

void FluidRunEstimate::requireMemory() const { bodyfit::requireMemory(bytes, "the fluid run's particles"); }
} // namespace bodyfit
