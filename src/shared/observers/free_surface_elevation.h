// A wave probe: the elevation of the free surface on a vertical line through a given point (a
// vertical strip in 2-D). The surface is where the kernel sum phi(p) = sum_j V_j W(|p - r_j|)
// crosses 1/2 going up the line, the highest such crossing. Inside the fluid phi is 1; across a
// flat surface it falls to 1/2 at the surface itself, half a spacing above the top particle
// centres, so the probe sees the surface and moves with it continuously. The top particle of the
// strip would sit half a spacing low and jump a spacing at a time as particles enter and leave.
// Reads the body's cell-linked list, which must be current.
#pragma once

#include "sph_body.h"

#include <vector>

namespace bodyfit
{
class FreeSurfaceElevation
{
  public:
    /** The line through `point` along `up_axis` (the last axis unless told); the point's own
     *  coordinate on that axis is ignored. `images`: the fluid's mirror images (FluidMirror),
     *  whose particles count as the fluid's. Throws InputError for an axis out of range. */
    FreeSurfaceElevation(SPHBody &fluid, const Vecd &point, int up_axis = Dimensions - 1, std::vector<SPHBody *> images = {});

    /** The elevation (coordinate on the up axis); NaN when no fluid is within the kernel's reach
     *  of the line. */
    Real measure() const;
    /** The kernel sum at a point. */
    Real kernelSum(const Vecd &point) const;

  private:
    SPHBody &fluid_;
    std::vector<SPHBody *> bodies_; // the fluid, then its images
    Vecd point_;
    int up_;
};
} // namespace bodyfit
