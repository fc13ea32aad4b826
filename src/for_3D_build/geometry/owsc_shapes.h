// The shapes of the OWSC tank's bodies in 3-D, from the project's generator's STL files
// (assets/owsc_tank_space.stl: the space above the bed inside the tank's walls; owsc_flap.stl;
// owsc_base.stl; made by assets/generators/make_owsc_stl) combined with boxes: the walls are the
// layer 4 dx thick around the tank's space (ShellShape), open at the top; the water is the tank's
// space below the still-water level and in front of the piston, less the flap and the block its
// hinge stands on. The half tank's bodies are clipped to its half: the water at the centre
// plane, the solids a wall's thickness beyond it, where their particles are made the images of
// those in front of it (mirrorSolidAcross).
#pragma once

#include "asset_path.h"
#include "box_shape.h"
#include "composite_shape.h"
#include "owsc_geometry.h"
#include "shell_shape.h"
#include "triangle_mesh_shape.h"

#include <memory>
#include <string>

namespace bodyfit::owsc
{
struct OwscShapes
{
    const OwscGeometry &g;

    static std::shared_ptr<TriangleMeshShape> asset(const std::string &part)
    {
        return TriangleMeshShape::fromFile(assetPath("owsc_" + part + ".stl"));
    }
    /** Everything beyond one side of the plane x_axis = at (below it: `below`). */
    std::shared_ptr<BoxShape> halfSpace(const std::string &name, int axis, Real at, bool below) const
    {
        BoundingBox box = g.domain();
        Vecd lower = box.lower.array() - 1.0, upper = box.upper.array() + 1.0;
        (below ? upper : lower)[axis] = at;
        return std::make_shared<BoxShape>(name, lower, upper);
    }
    /** The shape, or in the half tank the part of it in front of `behind` the centre plane. */
    std::shared_ptr<const Shape> clipped(const std::string &name, std::shared_ptr<const Shape> shape, Real behind) const
    {
        if (!g.half)
            return shape;
        auto part = std::make_shared<CompositeShape>(name);
        part->add(std::move(shape));
        part->intersect(halfSpace("HalfTank", 2, g.centrePlane().at - behind, false));
        return part;
    }
    std::shared_ptr<const Shape> flapShape() const { return clipped("Flap", asset("flap"), g.wall); }
    std::shared_ptr<const Shape> waterShape() const
    {
        auto water = std::make_shared<CompositeShape>("Water");
        water->add(asset("tank_space"));
        water->subtract(halfSpace("AboveStillWater", 1, g.depth, false));
        water->subtract(halfSpace("BehindPiston", 0, g.piston_x, true));
        if (g.flap)
        {
            water->subtract(flapShape());
            const Real z0 = 0.5 * (g.tank_width - g.flap_width);
            water->subtract(std::make_shared<BoxShape>("HingeBlock", Vecd(g.flap_front, g.base_bottom - g.dx, z0),
                                                       Vecd(g.flap_front + g.flap_thickness, g.hinge_y, z0 + g.flap_width)));
        }
        if (g.half)
            water->intersect(halfSpace("HalfTank", 2, g.centrePlane().at, false));
        return water;
    }
    std::shared_ptr<const Shape> tankShape() const
    {
        auto walls = std::make_shared<CompositeShape>("Walls"); // open at the top
        walls->add(std::make_shared<ShellShape>("WallLayer", asset("tank_space"), g.wall));
        walls->subtract(halfSpace("AboveTank", 1, g.height, false));
        if (!g.flap)
            return clipped("Walls", walls, g.wall);
        auto tank = std::make_shared<CompositeShape>("Tank");
        tank->add(walls);
        tank->add(asset("base"));
        return clipped("Tank", tank, g.wall);
    }
    std::shared_ptr<const Shape> pistonShape() const
    {
        const Real z0 = g.half ? g.centrePlane().at - g.wall : 0.0;
        return std::make_shared<BoxShape>("Piston", Vecd(g.piston_x - g.wall, 0.0, z0), Vecd(g.piston_x, g.height, g.tank_width));
    }
};
} // namespace bodyfit::owsc
