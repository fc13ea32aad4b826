// The OWSC wave tank of Wei et al. (Ocean Eng. 104, 2015; the 1:25 Oyster tests) at model scale,
// in metres: x along the tank from the piston, y up. Tank 18.42 m long, still water 0.691 m deep,
// a bed flat at 0 to x = 4.82, up to 0.155 at 6.12, flat to 8.52, up to 0.356 at 12.22 and flat
// to the end. A flap 0.12 m thick (x) and 0.48 m tall from y = 0.315, its front face at
// x = 7.86, with a rounded bottom (a half disc of radius 0.06 about the hinge at (7.92, 0.315))
// above a base block from the bed to y = 0.255; 1.04 m wide, centred across the 4.58 m tank (z, in
// 3-D). Walls 4 dx thick. In 3-D the tank, the flap and the waves are symmetric about the centre
// plane across (z = 2.29): the half tank is the half z >= 2.29, the other half its mirror image.
// The shapes of the bodies are owsc_shapes.h's, one per dimension
// (src/for_2D_build/geometry, src/for_3D_build/geometry).
#pragma once

#include "bounding_box.h"
#include "bodyfit_error.h"
#include "symmetry_plane.h"

#include <cmath>

namespace bodyfit::owsc
{

struct OwscGeometry
{
    /** with_flap false: the empty tank (no flap, no base), for the incident waves; half_tank
     *  (3-D): the half in front of the centre plane across. */
    explicit OwscGeometry(Real spacing, bool with_flap = true, bool half_tank = false)
        : dx(spacing), wall(4.0 * spacing), flap(with_flap), half(half_tank),
          // The lattice puts the flap's faces on cell faces, and the piston's face on the cell
          // face at or just behind x = 0 (within dx of it).
          origin_x(flap_front - cellsBelow(flap_front + floor_start, spacing) * spacing),
          piston_x(flap_front - cellsBelow(flap_front, spacing) * spacing)
    {
        if (half && Dimensions != 3)
            throw InputError("the half tank is a 3-D tank's: a 2-D tank has no width to halve");
    }
    static constexpr Real length = 18.42, depth = 0.691, height = 1.0, g = 9.81, rho0 = 1000.0;
    static constexpr Real floor_start = 0.6; // the floor reaches this far behind the piston
    static constexpr Real flap_front = 7.86, flap_thickness = 0.12, flap_height = 0.48, flap_width = 1.04;
    static constexpr Real hinge_x = 7.92, hinge_y = 0.315, bottom_radius = 0.06, base_bottom = 0.155;
    static constexpr Real beach_length = 5.0; // the damping zone at the far end
    static constexpr Real tank_width = 4.58;  // across (3-D)
    Real dx, wall;
    bool flap, half;
    Real origin_x, piston_x;

    static Real cellsBelow(Real distance, Real dx) { return std::ceil(distance / dx - 1e-9); }
    /** A point of the x-y plane; in 3-D at z_from_centre from the tank's (and the flap's) centre
     *  plane across. */
    static Vecd point(Real x, Real y, Real z_from_centre = 0.0)
    {
        Vecd p = Vecd::Zero();
        p[0] = x, p[1] = y;
        if constexpr (Dimensions == 3)
            p[Dimensions - 1] = 0.5 * tank_width + z_from_centre;
        return p;
    }
    static Vecd hinge() { return point(hinge_x, hinge_y); }
    /** The flap's centroid at rest (where a uniform flap has its centre of mass). */
    static Vecd flapCentroid()
    {
        const Real box = flap_thickness * flap_height, disc = 0.5 * M_PI * bottom_radius * bottom_radius;
        const Real y = (box * (hinge_y + 0.5 * flap_height) + disc * (hinge_y - 4.0 * bottom_radius / (3.0 * M_PI))) / (box + disc);
        return point(hinge_x, y);
    }
    /** The bed's height along the tank. */
    static Real bed(Real x)
    {
        const Real xs[] = {4.82, 6.12, 8.52, 12.22}, ys[] = {0.0, 0.155, 0.155, 0.356};
        if (x <= xs[0])
            return ys[0];
        for (int k = 0; k < 3; ++k)
            if (x <= xs[k + 1])
                return ys[k] + (ys[k + 1] - ys[k]) * (x - xs[k]) / (xs[k + 1] - xs[k]);
        return ys[3];
    }
    /** The centre plane across (3-D), the half tank's z >= 2.29 kept. */
    static SymmetryPlane centrePlane() { return SymmetryPlane{Dimensions - 1, 0.5 * tank_width, 1.0}; }
    /** The whole tank's, or the half tank's from as far before the centre plane as the whole
     *  one's begins before its side wall, so that a lattice cell face lies on the plane. */
    BoundingBox domain() const
    {
        const Real margin = wall + 2 * dx;
        Vecd lower = point(origin_x - margin, -margin), upper = point(length + margin, height + margin);
        if constexpr (Dimensions == 3)
            lower[2] = half ? centrePlane().at - margin : -margin, upper[2] = tank_width + margin;
        return BoundingBox(lower, upper);
    }

};
} // namespace bodyfit::owsc
