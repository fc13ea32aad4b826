// Shapes added to and subtracted from each other, and clipped to others (constructive solid
// geometry). The signed distance is the usual min/max combination: exact away from the seams
// where parts meet.
#pragma once

#include "shape.h"

#include <memory>
#include <vector>

namespace bodyfit
{
class CompositeShape : public Shape
{
  public:
    explicit CompositeShape(const std::string &name) : Shape(name) {}

    CompositeShape &add(std::shared_ptr<const Shape> shape);
    CompositeShape &subtract(std::shared_ptr<const Shape> shape);
    /** Keeps only what lies inside `shape` too (a box clips the composite to one side of a plane,
     *  and its bounding box with it). */
    CompositeShape &intersect(std::shared_ptr<const Shape> shape);

    bool contains(const Vecd &point) const override;
    Real signedDistance(const Vecd &point) const override;
    Real signedDistanceWithin(const Vecd &point, Real max_distance) const override;
    Real signedDistanceAndNormalWithin(const Vecd &point, Real max_distance, Vecd &normal) const override;
    /** The box of the added shapes within those of the intersected ones: subtraction can only
     *  shrink the region. */
    BoundingBox boundingBox() const override;
    /** The part boxes of the added shapes, within the intersected shapes' boxes. */
    std::vector<BoundingBox> partBoxes() const override;

  private:
    BoundingBox clipped(BoundingBox box) const;

    std::vector<std::shared_ptr<const Shape>> added_;
    std::vector<std::shared_ptr<const Shape>> subtracted_;
    std::vector<std::shared_ptr<const Shape>> intersected_;
};
} // namespace bodyfit
