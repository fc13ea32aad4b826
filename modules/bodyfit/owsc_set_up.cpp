#include "owsc_set_up.h"

#include <cstdio>
#include <cstdlib>

namespace bodyfit_cli
{
using bodyfit::BoundingBox;
using bodyfit::Real;
using bodyfit::Vecd;

namespace
{
/** Shortest text that reads back as the same double. */
std::string exact(double v)
{
    char text[32];
    for (int digits = 1; digits <= 17; ++digits)
    {
        std::snprintf(text, sizeof(text), "%.*g", digits, v);
        if (std::strtod(text, nullptr) == v)
            break;
    }
    return text;
}

std::string shellQuoted(const std::string &text)
{
    std::string quoted = "'";
    for (const char c : text)
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}
} // namespace

std::string boxShapeText(const Vecd &lower, const Vecd &upper)
{
    return "box(" + exact(lower[0]) + "," + exact(lower[1]) + "," + exact(lower[2]) + "," + exact(upper[0]) + "," +
           exact(upper[1]) + "," + exact(upper[2]) + ")";
}

BodySpec bodySpec(const std::string &name, const std::string &shape, Role role)
{
    BodySpec spec;
    spec.name = name;
    spec.shape = shape;
    spec.role = role;
    return spec;
}

GenerateOptions owscSetUp(const bodyfit::owsc::OwscGeometry &g, const std::string &asset_folder)
{
    const BoundingBox domain = g.domain();
    // OwscShapes::halfSpace: everything beyond one side of a plane, as a box past the domain.
    const auto halfSpace = [&](int axis, Real at, bool below) {
        Vecd lower = domain.lower.array() - 1.0, upper = domain.upper.array() + 1.0;
        (below ? upper : lower)[axis] = at;
        return boxShapeText(lower, upper);
    };
    const std::string space = asset_folder + "/owsc_tank_space.stl";
    std::string water = space + " - " + halfSpace(1, g.depth, false) + " - " + halfSpace(0, g.piston_x, true);
    std::string tank = "shell(" + exact(g.wall) + ", " + space + ") - " + halfSpace(1, g.height, false);
    if (g.flap)
    {
        const Real z0 = 0.5 * (g.tank_width - g.flap_width);
        water += " - Flap - " + boxShapeText(Vecd(g.flap_front, g.base_bottom - g.dx, z0),
                                   Vecd(g.flap_front + g.flap_thickness, g.hinge_y, z0 + g.flap_width));
        tank = "(" + tank + ") + " + asset_folder + "/owsc_base.stl";
    }
    GenerateOptions options;
    options.dx = g.dx;
    options.bodies = {bodySpec("Water", water, Role::fluid), bodySpec("Tank", tank, Role::wall),
                      bodySpec("Piston", boxShapeText(Vecd(g.piston_x - g.wall, 0.0, 0.0), Vecd(g.piston_x, g.height, g.tank_width)),
                           Role::wall)};
    if (g.flap)
        options.bodies.push_back(bodySpec("Flap", asset_folder + "/owsc_flap.stl", Role::solid));
    options.domain = {domain.lower[0], domain.lower[1], domain.lower[2], domain.upper[0], domain.upper[1], domain.upper[2]};
    options.smoothing_ratio = 1.3;
    options.up = {0.0, 1.0, 0.0}; // the case's gravity is along -y
    options.refinement = 1;
    options.steps = 500; // the case's --relax-steps
    return options;
}

std::string commandLineOf(const GenerateOptions &options)
{
    std::string line = "bodyfit generate --dx " + exact(options.dx);
    for (const BodySpec &spec : options.bodies)
    {
        line += " \\\n    --body " + shellQuoted(spec.name + "=" + spec.shape);
        if (spec.role != Role::solid)
            line += " --role " + spec.name + "=" + nameOf(spec.role);
    }
    line += " \\\n   ";
    if (!options.domain.empty())
    {
        std::string corners;
        for (const double c : options.domain)
            corners += (corners.empty() ? "" : ",") + exact(c);
        line += " --domain " + corners;
    }
    if (options.smoothing_ratio > 0.0)
        line += " --smoothing-ratio " + exact(options.smoothing_ratio);
    if (options.refinement > 0)
        line += " --refinement " + std::to_string(options.refinement);
    for (int d = 0; d < 3; ++d)
        if (options.up[d] != 0.0)
            line += std::string(" --up ") + (options.up[d] > 0.0 ? "+" : "-") + char('x' + d);
    line += " --steps " + std::to_string(options.steps);
    if (options.seed != 1)
        line += " --seed " + std::to_string(options.seed);
    return line;
}
} // namespace bodyfit_cli
