#include "composite_shape.h"
#include "bodyfit_error.h"

#include <algorithm>
#include <limits>

namespace bodyfit
{
CompositeShape &CompositeShape::add(std::shared_ptr<const Shape> shape)
{
    added_.push_back(std::move(shape));
    return *this;
}

CompositeShape &CompositeShape::subtract(std::shared_ptr<const Shape> shape)
{
    subtracted_.push_back(std::move(shape));
    return *this;
}

CompositeShape &CompositeShape::intersect(std::shared_ptr<const Shape> shape)
{
    intersected_.push_back(std::move(shape));
    return *this;
}

bool CompositeShape::contains(const Vecd &point) const
{
    for (const auto &shape : intersected_)
        if (!shape->contains(point))
            return false;
    for (const auto &shape : subtracted_)
        if (shape->contains(point))
            return false;
    for (const auto &shape : added_)
        if (shape->contains(point))
            return true;
    return false;
}

Real CompositeShape::signedDistance(const Vecd &point) const
{
    return signedDistanceWithin(point, std::numeric_limits<Real>::max());
}

Real CompositeShape::signedDistanceWithin(const Vecd &point, Real max_distance) const
{
    Vecd normal;
    return signedDistanceAndNormalWithin(point, max_distance, normal);
}

// Clamping to +-max_distance commutes with min and max, so the bounded queries combine exactly.
// The normal is the one of the shape that decides the distance: the nearest added one, or a
// subtracted one, turned round, where that one is nearer.
Real CompositeShape::signedDistanceAndNormalWithin(const Vecd &point, Real max_distance, Vecd &normal) const
{
    if (added_.empty())
        throw InputError("composite shape '" + name() + "' has no shape added to it");
    Real distance = std::numeric_limits<Real>::max();
    Vecd shape_normal;
    for (const auto &shape : added_)
    {
        const Real d = shape->signedDistanceAndNormalWithin(point, max_distance, shape_normal);
        if (d < distance)
        {
            distance = d;
            normal = shape_normal;
        }
    }
    for (const auto &shape : subtracted_)
    {
        const Real d = -shape->signedDistanceAndNormalWithin(point, max_distance, shape_normal);
        if (d > distance)
        {
            distance = d;
            normal = -shape_normal;
        }
    }
    for (const auto &shape : intersected_)
    {
        const Real d = shape->signedDistanceAndNormalWithin(point, max_distance, shape_normal);
        if (d > distance)
        {
            distance = d;
            normal = shape_normal;
        }
    }
    return distance;
}

BoundingBox CompositeShape::clipped(BoundingBox box) const
{
    for (const auto &shape : intersected_)
    {
        const BoundingBox clip = shape->boundingBox();
        box.lower = box.lower.cwiseMax(clip.lower), box.upper = box.upper.cwiseMin(clip.upper);
    }
    return box;
}

BoundingBox CompositeShape::boundingBox() const
{
    BoundingBox box;
    for (const auto &shape : added_)
        box.add(shape->boundingBox());
    return clipped(box);
}
std::vector<BoundingBox> CompositeShape::partBoxes() const
{
    std::vector<BoundingBox> boxes;
    for (const auto &shape : added_)
    {
        for (const BoundingBox &part : shape->partBoxes())
            if (const BoundingBox clipped_part = clipped(part); !clipped_part.isEmpty())
                boxes.push_back(clipped_part);
    }
    return boxes;
}
} // namespace bodyfit
