// A closed region of space: the contract every geometry honours so that level sets, particle
// generation and diagnostics can work on meshes, primitives and combinations of them alike.
#pragma once

#include "base_data_type.h"
#include "bounding_box.h"

#include <string>
#include <vector>

namespace bodyfit
{
class Shape
{
  public:
    explicit Shape(const std::string &name) : name_(name) {}
    virtual ~Shape() = default;

    const std::string &name() const { return name_; }
    virtual bool contains(const Vecd &point) const = 0;
    /** Distance to the surface, negative inside. */
    virtual Real signedDistance(const Vecd &point) const = 0;
    /** As signedDistance, but a shape may answer +-max_distance for points farther than that
     *  from its surface: narrow-band queries need no more, and far points are then cheap. */
    virtual Real signedDistanceWithin(const Vecd &point, Real /*max_distance*/) const { return signedDistance(point); }
    /** As signedDistanceWithin, with the outward unit normal of the nearest surface point (the
     *  distance's gradient, right on either side of the middle of a thin part, where differences
     *  of distances are not); a zero normal where the shape does not know it or the point is
     *  farther than max_distance. */
    virtual Real signedDistanceAndNormalWithin(const Vecd &point, Real max_distance, Vecd &normal) const
    {
        normal.setZero();
        return signedDistanceWithin(point, max_distance);
    }
    virtual BoundingBox boundingBox() const = 0;
    /** Boxes whose union holds the shape, one per part for a shape of separate parts: estimates
     *  of the particles a shape holds must not count the empty space between parts far apart. */
    virtual std::vector<BoundingBox> partBoxes() const { return {boundingBox()}; }

  private:
    std::string name_;
};
} // namespace bodyfit
