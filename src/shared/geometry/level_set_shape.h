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
     *  A refined level set also treats the inside of edges as middles (see LevelSet). At sharp
     *  edges and corners phi is the exact shape's distance for points outside the body and less
     *  than exact_reach_in_dx * dx inside it, where bounding and the diagnostics look (see
     *  LevelSet::useExactDistanceWhereSharp()); 0 leaves phi interpolated everywhere. */
    LevelSetShape(std::shared_ptr<const Shape> shape, Real dx, int refinement = 1, Real band_in_dx = default_band_in_dx,
                  Real exact_reach_in_dx = default_exact_reach_in_dx);

    /** Wide enough for the kernel's cut-off (2.1 dx) and the missing-neighbour integral's reach. */
    static constexpr Real default_band_in_dx = 4.0;
    /** Bounding puts the surface layer at -dx/2 and steps particles at most dx/20 a step; the
     *  diagnostics' layer reaches -dx. */
    static constexpr Real default_exact_reach_in_dx = 0.75;

    bool contains(const Vecd &point) const override { return shape_->contains(point); }
    Real signedDistance(const Vecd &point) const override { return level_set_.probeSignedDistance(point); }
    BoundingBox boundingBox() const override { return shape_->boundingBox(); }
    std::vector<BoundingBox> partBoxes() const override { return shape_->partBoxes(); }
    Vecd normal(const Vecd &point) const { return level_set_.probeNormal(point); }

    const LevelSet &levelSet() const { return level_set_; }
    const Shape &exactShape() const { return *shape_; }

  private:
    std::shared_ptr<const Shape> shape_;
    LevelSet level_set_;
};
} // namespace bodyfit
