// The shapes of the OWSC tank's bodies in 2-D: polygons in the x-y plane (the 3-D library has its
// own owsc_shapes.h, from the generator's STL files).
#pragma once

#include "owsc_geometry.h"
#include "polygon_shape.h"

#include <memory>
#include <vector>

namespace bodyfit::owsc
{
struct OwscShapes
{
    const OwscGeometry &g;

    /** The bed's corners from x0 to the far end, at `offset` above the bed. */
    std::vector<Vecd> bedProfile(Real x0, Real offset) const
    {
        std::vector<Vecd> points = {Vecd(x0, offset)};
        for (const Real x : {4.82, 6.12, 8.52, 12.22, g.length})
            points.emplace_back(x, g.bed(x) + offset);
        return points;
    }
    /** The flap at rest: a box on a half disc about the hinge. */
    std::shared_ptr<PolygonShape> flapShape() const
    {
        const auto box = PolygonShape::rectangle("FlapBox", Vecd(g.flap_front, g.hinge_y),
                                                 Vecd(g.flap_front + g.flap_thickness, g.hinge_y + g.flap_height));
        const auto disc = PolygonShape::circle("FlapBottom", g.hinge(), g.bottom_radius, 64);
        return PolygonShape::unite("Flap", *box, *disc);
    }
    /** The water at rest: between the piston, the bed, the far wall and the still-water level,
     *  less the flap and the block its hinge stands on (with the small gaps beside the rounded
     *  bottom, too narrow for a particle). */
    std::shared_ptr<PolygonShape> waterShape() const
    {
        std::vector<Vecd> outline = bedProfile(g.piston_x, 0.0);
        outline.emplace_back(g.length, g.depth);
        outline.emplace_back(g.piston_x, g.depth);
        if (!g.flap)
            return std::make_shared<PolygonShape>("Water", outline);
        const PolygonShape water("WaterOutline", outline);
        const auto less_flap = PolygonShape::subtract("WaterLessFlap", water, *flapShape());
        const auto hinge_block = PolygonShape::rectangle("HingeBlock", Vecd(g.flap_front, g.base_bottom - g.dx),
                                                         Vecd(g.flap_front + g.flap_thickness, g.hinge_y));
        return PolygonShape::subtract("Water", *less_flap, *hinge_block);
    }
    /** Bed (a wall thick) from behind the piston to the far wall, the far wall, and the base block. */
    std::shared_ptr<PolygonShape> tankShape() const
    {
        std::vector<Vecd> outline = bedProfile(g.origin_x - g.wall, 0.0);
        outline.emplace_back(g.length, g.height);
        outline.emplace_back(g.length + g.wall, g.height);
        outline.emplace_back(g.length + g.wall, g.bed(g.length) - g.wall);
        const std::vector<Vecd> below = bedProfile(g.origin_x - g.wall, -g.wall);
        outline.insert(outline.end(), below.rbegin(), below.rend());
        if (!g.flap)
            return std::make_shared<PolygonShape>("Tank", outline);
        const PolygonShape tank("TankOutline", outline);
        const auto base = PolygonShape::rectangle("Base", Vecd(g.flap_front, g.base_bottom - 0.5 * g.wall),
                                                  Vecd(g.flap_front + g.flap_thickness, g.hinge_y - g.bottom_radius));
        return PolygonShape::unite("Tank", tank, *base);
    }
    /** The piston: a plate 4 dx thick behind its face, as tall as the tank. */
    std::shared_ptr<PolygonShape> pistonShape() const
    {
        return PolygonShape::rectangle("Piston", Vecd(g.piston_x - g.wall, 0.0), Vecd(g.piston_x, g.height));
    }
};
} // namespace bodyfit::owsc
