// The OWSC wave tank of Wei et al. (Ocean Eng. 104, 2015; the 1:25 Oyster tests) at model scale,
// in metres: x along the tank from the piston, y up. Tank 18.42 m long, still water 0.691 m deep,
// a bed flat at 0 to x = 4.82, up to 0.155 at 6.12, flat to 8.52, up to 0.356 at 12.22 and flat
// to the end. A flap 0.12 m thick (x) and 0.48 m tall from y = 0.315, its front face at
// x = 7.86, with a rounded bottom (a half disc of radius 0.06 about the hinge at (7.92, 0.315))
// above a base block from the bed to y = 0.255; 1.04 m wide across the tank. Walls 4 dx thick.
#pragma once

#include "bodyfit.h"

#include <cmath>

namespace owsc
{
using namespace bodyfit;

struct OwscGeometry
{
    /** with_flap false: the empty tank (no flap, no base), for the incident waves. */
    explicit OwscGeometry(Real spacing, bool with_flap = true)
        : dx(spacing), wall(4.0 * spacing), flap(with_flap),
          // The lattice puts the flap's faces on cell faces, and the piston's face on the cell
          // face at or just behind x = 0 (within dx of it).
          origin_x(flap_front - cellsBelow(flap_front + floor_start, spacing) * spacing),
          piston_x(flap_front - cellsBelow(flap_front, spacing) * spacing)
    {
    }
    static constexpr Real length = 18.42, depth = 0.691, height = 1.0, g = 9.81, rho0 = 1000.0;
    static constexpr Real floor_start = 0.6; // the floor reaches this far behind the piston
    static constexpr Real flap_front = 7.86, flap_thickness = 0.12, flap_height = 0.48, flap_width = 1.04;
    static constexpr Real hinge_x = 7.92, hinge_y = 0.315, bottom_radius = 0.06, base_bottom = 0.155;
    static constexpr Real beach_length = 5.0; // the damping zone at the far end
    Real dx, wall;
    bool flap;
    Real origin_x, piston_x;

    static Real cellsBelow(Real distance, Real dx) { return std::ceil(distance / dx - 1e-9); }
    Vecd hinge() const { return Vecd(hinge_x, hinge_y); }
    /** The flap's centroid at rest (where a uniform flap has its centre of mass). */
    static Vecd flapCentroid()
    {
        const Real box = flap_thickness * flap_height, disc = 0.5 * M_PI * bottom_radius * bottom_radius;
        const Real y = (box * (hinge_y + 0.5 * flap_height) + disc * (hinge_y - 4.0 * bottom_radius / (3.0 * M_PI))) / (box + disc);
        return Vecd(hinge_x, y);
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
    BoundingBox domain() const
    {
        return BoundingBox(Vecd(origin_x - wall - 2 * dx, -wall - 2 * dx), Vecd(length + wall + 2 * dx, height + wall + 2 * dx));
    }

    /** The bed's corners from x0 to the far end, at `offset` above the bed. */
    static std::vector<Vecd> bedProfile(Real x0, Real offset)
    {
        std::vector<Vecd> points = {Vecd(x0, offset)};
        for (const Real x : {4.82, 6.12, 8.52, 12.22, length})
            points.emplace_back(x, bed(x) + offset);
        return points;
    }
    /** The flap at rest: a box on a half disc about the hinge. */
    std::shared_ptr<PolygonShape> flapShape() const
    {
        const auto box = PolygonShape::rectangle("FlapBox", Vecd(flap_front, hinge_y),
                                                 Vecd(flap_front + flap_thickness, hinge_y + flap_height));
        const auto disc = PolygonShape::circle("FlapBottom", hinge(), bottom_radius, 64);
        return PolygonShape::unite("Flap", *box, *disc);
    }
    /** The water at rest: between the piston, the bed, the far wall and the still-water level,
     *  less the flap and the block its hinge stands on (with the small gaps beside the rounded
     *  bottom, too narrow for a particle). */
    std::shared_ptr<PolygonShape> waterShape() const
    {
        std::vector<Vecd> outline = bedProfile(piston_x, 0.0);
        outline.emplace_back(length, depth);
        outline.emplace_back(piston_x, depth);
        if (!flap)
            return std::make_shared<PolygonShape>("Water", outline);
        const PolygonShape water("WaterOutline", outline);
        const auto less_flap = PolygonShape::subtract("WaterLessFlap", water, *flapShape());
        const auto hinge_block = PolygonShape::rectangle("HingeBlock", Vecd(flap_front, base_bottom - dx),
                                                         Vecd(flap_front + flap_thickness, hinge_y));
        return PolygonShape::subtract("Water", *less_flap, *hinge_block);
    }
    /** Bed (wall thick) from behind the piston to the far wall, the far wall, and the base block. */
    std::shared_ptr<PolygonShape> tankShape() const
    {
        std::vector<Vecd> outline = bedProfile(origin_x - wall, 0.0);
        outline.emplace_back(length, height);
        outline.emplace_back(length + wall, height);
        outline.emplace_back(length + wall, bed(length) - wall);
        const std::vector<Vecd> below = bedProfile(origin_x - wall, -wall);
        outline.insert(outline.end(), below.rbegin(), below.rend());
        if (!flap)
            return std::make_shared<PolygonShape>("Tank", outline);
        const PolygonShape tank("TankOutline", outline);
        const auto base = PolygonShape::rectangle("Base", Vecd(flap_front, base_bottom - 0.5 * wall),
                                                  Vecd(flap_front + flap_thickness, hinge_y - bottom_radius));
        return PolygonShape::unite("Tank", tank, *base);
    }
    /** The piston: a plate 4 dx thick behind its face, as tall as the tank. */
    std::shared_ptr<PolygonShape> pistonShape() const
    {
        return PolygonShape::rectangle("Piston", Vecd(piston_x - wall, 0.0), Vecd(piston_x, height));
    }
};
} // namespace owsc
