// A shape seen through its level set: the exact shape answers containment, the level set answers
// distance and normal in constant time. This is what bodies and surface bounding work with.
#pragma once

#include "level_set.h"

#include <memory>

namespace bodyfit
{
class LevelSetShape : public Shape
{
  public:
    /** Level-set node spacing is dx / refinement; the band reaches band_in_dx * dx from the surface.
     *  A refined level set also treats the inside of edges as middles (see LevelSet). */
    LevelSetShape(std::shared_ptr<const Shape> shape, Real dx, int refinement = 1, Real band_in_dx = 4.0);

    bool contains(const Vecd &point) const override { return shape_->contains(point); }
    Real signedDistance(const Vecd &point) const override { return level_set_.probeSignedDistance(point); }
    BoundingBox boundingBox() const override { return shape_->boundingBox(); }
    Vecd normal(const Vecd &point) const { return level_set_.probeNormal(point); }

    const LevelSet &levelSet() const { return level_set_; }
    const Shape &exactShape() const { return *shape_; }

  private:
    std::shared_ptr<const Shape> shape_;
    LevelSet level_set_;
};
} // namespace bodyfit
