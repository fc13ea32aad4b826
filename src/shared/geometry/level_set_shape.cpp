#include "level_set_shape.h"
#include "bodyfit_error.h"
#include "memory_estimate.h"

#include <cmath>

namespace bodyfit
{
namespace
{
// A level set at dx is made for particles at dx: if those cannot fit, say so before building it.
Real checkedSpacing(const Shape &shape, Real dx, int refinement)
{
    if (!(dx > 0.0) || !std::isfinite(dx))
        throw InputError("particle spacing dx must be a positive finite number, got " + std::to_string(dx));
    requireMemoryForParticles(shape.partBoxes(), dx, shape.name());
    if (refinement < 1 || refinement > 8)
        throw InputError("level-set refinement must be between 1 and 8, got " + std::to_string(refinement));
    return dx / refinement;
}
} // namespace

LevelSetShape::LevelSetShape(std::shared_ptr<const Shape> shape, Real dx, int refinement, Real band_in_dx,
                             Real exact_reach_in_dx)
    : Shape(shape->name()), shape_(shape),
      level_set_(*shape, checkedSpacing(*shape, dx, refinement), band_in_dx * dx, refinement >= 2)
{
    if (exact_reach_in_dx > 0.0)
        level_set_.useExactDistanceWhereSharp(*shape_, exact_reach_in_dx * dx);
}
} // namespace bodyfit
