#include "free_surface_elevation.h"
#include "bodyfit_error.h"

#include <cmath>
#include <limits>
#include <utility>

namespace bodyfit
{
FreeSurfaceElevation::FreeSurfaceElevation(SPHBody &fluid, const Vecd &point, int up_axis, std::vector<SPHBody *> images)
    : fluid_(fluid), bodies_(std::move(images)), point_(point), up_(up_axis)
{
    bodies_.insert(bodies_.begin(), &fluid);
    if (up_axis < 0 || up_axis >= Dimensions)
        throw InputError("wave probe on body '" + fluid.name() + "': the up axis " + std::to_string(up_axis) +
                         " is not one of the " + std::to_string(Dimensions) + " axes");
}

Real FreeSurfaceElevation::kernelSum(const Vecd &point) const
{
    const WendlandC2Kernel &kernel = fluid_.kernel();
    Real sum = 0.0;
    for (const SPHBody *body : bodies_)
    {
        const BaseParticles &particles = body->particles();
        const ParticleVariable<Real> &volumes = particles.volumes();
        const bool has_mass = particles.hasVariable<Real>("Mass") && particles.hasVariable<Real>("Density");
        const ParticleVariable<Real> *mass = has_mass ? &particles.getVariable<Real>("Mass") : nullptr;
        const ParticleVariable<Real> *rho = has_mass ? &particles.getVariable<Real>("Density") : nullptr;
        body->cellLinkedList().forEachNeighbor(point, std::size_t(-1), [&](std::size_t j, const Vecd &, Real distance) {
            // The current volume m/rho where the fluid carries them; the lattice volume otherwise.
            sum += (has_mass ? (*mass)[j] / (*rho)[j] : volumes[j]) * kernel.W(distance);
        });
    }
    return sum;
}

Real FreeSurfaceElevation::measure() const
{
    const Real reach = fluid_.kernel().cutoffRadius();
    // The top particle within the kernel's reach of the line bounds the search from above.
    Real top = std::numeric_limits<Real>::lowest();
    for (const SPHBody *body : bodies_)
        for (const Vecd &position : body->particles().positions())
        {
            Vecd offset = position - point_;
            offset[up_] = 0.0;
            if (offset.squaredNorm() < reach * reach)
                top = std::max(top, position[up_]);
        }
    if (top == std::numeric_limits<Real>::lowest())
        return std::numeric_limits<Real>::quiet_NaN();

    Vecd probe = point_;
    auto phi = [&](Real elevation) {
        probe[up_] = elevation;
        return kernelSum(probe);
    };
    // Walk down from above the top particle (phi = 0 there) in steps well below the spacing, so
    // no thin sheet is stepped over, to the first point with phi >= 1/2; then bisect.
    const Real step = 0.125 * fluid_.dx();
    Real upper = top + reach;
    Real lower = upper - step;
    const Real bottom = fluid_.system().domain().lower[up_];
    while (phi(lower) < 0.5)
    {
        upper = lower;
        lower -= step;
        if (lower < bottom)
            return std::numeric_limits<Real>::quiet_NaN();
    }
    for (int k = 0; k < 30; ++k)
    {
        const Real middle = 0.5 * (lower + upper);
        (phi(middle) >= 0.5 ? lower : upper) = middle;
    }
    return 0.5 * (lower + upper);
}
} // namespace bodyfit
