// The layer of a given thickness around the outside of a shape: 0 < d(p) <= thickness, with d the
// shape's signed distance. Walls around a fluid's domain: a tank from the space it holds, wall
// particles for any CAD domain without meshing the wall itself. Signed distance max(-d, d - t).
#pragma once

#include "shape.h"

#include <memory>

namespace bodyfit
{
class ShellShape : public Shape
{
  public:
    /** Throws InputError for a thickness that is not positive and finite. */
    ShellShape(const std::string &name, std::shared_ptr<const Shape> inner, Real thickness);

    bool contains(const Vecd &point) const override;
    Real signedDistance(const Vecd &point) const override;
    Real signedDistanceWithin(const Vecd &point, Real max_distance) const override;
    Real signedDistanceAndNormalWithin(const Vecd &point, Real max_distance, Vecd &normal) const override;
    BoundingBox boundingBox() const override;

  private:
    std::shared_ptr<const Shape> inner_;
    Real thickness_;
};
} // namespace bodyfit
