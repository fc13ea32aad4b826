// Shapes added to and subtracted from each other (constructive solid geometry). The signed
// distance is the usual min/max combination: exact away from the seams where parts meet.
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

    bool contains(const Vecd &point) const override;
    Real signedDistance(const Vecd &point) const override;
    Real signedDistanceWithin(const Vecd &point, Real max_distance) const override;
    Real signedDistanceAndNormalWithin(const Vecd &point, Real max_distance, Vecd &normal) const override;
    /** The box of the added shapes: subtraction can only shrink the region. */
    BoundingBox boundingBox() const override;
    /** The part boxes of the added shapes. */
    std::vector<BoundingBox> partBoxes() const override;

  private:
    std::vector<std::shared_ptr<const Shape>> added_;
    std::vector<std::shared_ptr<const Shape>> subtracted_;
};
} // namespace bodyfit
