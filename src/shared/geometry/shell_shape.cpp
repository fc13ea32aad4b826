#include "shell_shape.h"
#include "bodyfit_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bodyfit
{
ShellShape::ShellShape(const std::string &name, std::shared_ptr<const Shape> inner, Real thickness)
    : Shape(name), inner_(std::move(inner)), thickness_(thickness)
{
    if (!inner_)
        throw InputError("shell '" + name + "' needs a shape to wrap");
    if (!(thickness > 0.0) || !std::isfinite(thickness))
        throw InputError("shell '" + name + "': the thickness must be positive and finite");
}

bool ShellShape::contains(const Vecd &point) const
{
    if (!boundingBox().contains(point) || inner_->contains(point))
        return false;
    return inner_->signedDistanceWithin(point, 2.0 * thickness_) <= thickness_;
}

Real ShellShape::signedDistance(const Vecd &point) const
{
    return signedDistanceWithin(point, std::numeric_limits<Real>::max());
}

Real ShellShape::signedDistanceWithin(const Vecd &point, Real max_distance) const
{
    Vecd normal;
    return signedDistanceAndNormalWithin(point, max_distance, normal);
}

// The inner query reaches a thickness farther, so that max(-d, d - t) is exact within max_distance.
Real ShellShape::signedDistanceAndNormalWithin(const Vecd &point, Real max_distance, Vecd &normal) const
{
    const Real reach = max_distance < std::numeric_limits<Real>::max() - thickness_ ? max_distance + thickness_ : max_distance;
    const Real d = inner_->signedDistanceAndNormalWithin(point, reach, normal);
    if (-d >= d - thickness_)
    {
        normal = -normal; // nearer the inner surface: outward of the shell is into the shape
        return std::min(-d, max_distance);
    }
    return std::min(d - thickness_, max_distance);
}

BoundingBox ShellShape::boundingBox() const
{
    const BoundingBox inner = inner_->boundingBox();
    return BoundingBox(inner.lower.array() - thickness_, inner.upper.array() + thickness_);
}
} // namespace bodyfit
