// Writes the OWSC wave-tank assets (Wei et al. 2015, the 1:25 Oyster tests), metres, x along the
// tank from the piston face, y up, z across the tank:
//   make_owsc_stl OUTPUT --part tank_space|flap|base [--segments 32]
// tank_space: the water's room inside the walls, above the sloping bed, up to the tank's top;
// flap: the hinged plate with its bottom rounded about the hinge; base: the block under the hinge.
// Each part is an x-monotone profile in (x, y), a lower polyline under a flat top, extruded
// across the tank. The output is a pure function of the arguments, so the committed assets can be
// checked by regenerating them (ctests asset_owsc_*_reproducible).
#include "bodyfit_error.h"
#include "generator_arguments.h"
#include "parametric_surfaces.h"
#include "stl_file.h"

#include <cmath>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const char *const usage =
    "usage: make_owsc_stl OUTPUT --part tank_space|flap|base [--segments 32]\n"
    "Writes one closed part of the OWSC wave tank (metres; x along the tank from the piston face,\n"
    "y up, z across the 4.58 m wide tank) as binary STL:\n"
    "  tank_space  the space above the bed, x -0.6 to 18.42, up to y = 1.0\n"
    "  flap        the 0.12 m thick, 1.04 m wide flap, bottom rounded about the hinge (7.92, 0.315)\n"
    "              by a half circle of --segments straight pieces (at least 2)\n"
    "  base        the block between the bed (y = 0.155) and the flap's bottom (y = 0.255)\n";

struct ProfilePoint
{
    double x, y;
};

/** The region lower(x) <= y <= top for x from lower.front().x to lower.back().x, lower a polyline
 *  through the points, extruded over z0 <= z <= z1. */
struct ExtrudedProfile
{
    std::vector<ProfilePoint> lower;
    double top;
    double z0, z1;
};

// Tank (Wei et al. 2015, 1:25): the piston face at x = 0, the tank's far end at 18.42.
constexpr double tank_start = -0.6, tank_end = 18.42, tank_top = 1.0, tank_width = 4.58;
// The flap: its faces at x = 7.86 and 7.98, hinge 0.315 above the tank floor, top at 0.795;
// 1.04 m wide, centred across the tank.
constexpr double flap_front = 7.86, flap_back = 7.98, hinge_x = 7.92, hinge_y = 0.315, flap_top = 0.795;
constexpr double flap_z0 = 1.77, flap_z1 = 2.81;
constexpr double hinge_radius = 0.06;               // half the flap's thickness
constexpr double base_bottom = 0.155, base_top = 0.255; // the bed there, and the flap's lowest point

ExtrudedProfile tankSpace()
{
    // The bed: flat, a slope up to 0.155, flat, a slope up to 0.356, flat to the end.
    return {{{tank_start, 0.0},
             {4.82, 0.0},
             {6.12, 0.155},
             {8.52, 0.155},
             {12.22, 0.356},
             {tank_end, 0.356}},
            tank_top,
            0.0,
            tank_width};
}

ExtrudedProfile flap(int segments)
{
    if (segments < 2)
        throw bodyfit::InputError("--segments must be at least 2, got " + std::to_string(segments));
    // Vertices on the circle, from the front face down round the bottom to the back face; the ends
    // and (for an even count) the lowest point are set exactly, not through sin and cos.
    const double pi = 3.14159265358979323846;
    ExtrudedProfile profile{{}, flap_top, flap_z0, flap_z1};
    for (int k = 0; k <= segments; ++k)
    {
        double sine = 0.0, cosine = 1.0;
        bodyfit::deterministicSinCos(pi * k / segments, sine, cosine);
        ProfilePoint p{std::fma(-hinge_radius, cosine, hinge_x), std::fma(-hinge_radius, sine, hinge_y)};
        if (k == 0)
            p = {flap_front, hinge_y};
        else if (k == segments)
            p = {flap_back, hinge_y};
        else if (2 * k == segments)
            p = {hinge_x, hinge_y - hinge_radius};
        profile.lower.push_back(p);
    }
    return profile;
}

ExtrudedProfile base()
{
    return {{{flap_front, base_bottom}, {flap_back, base_bottom}}, base_top, flap_z0, flap_z1};
}

/** The closed, outward surface of the extruded profile. Each column x_j of the lower polyline has
 *  a top vertex above it, so both caps are strips of quads between the lower polyline and the top
 *  edge and every edge is shared by the two triangles beside it. */
bodyfit::SurfaceMesh extrude(const ExtrudedProfile &profile)
{
    const std::vector<ProfilePoint> &lower = profile.lower;
    const int columns = static_cast<int>(lower.size());
    // The check is on the float32 coordinates the STL stores: columns that round to one x would
    // weld two top vertices together when the file is read.
    for (int j = 0; j + 1 < columns; ++j)
        if (!(static_cast<float>(lower[j].x) < static_cast<float>(lower[j + 1].x)))
            throw bodyfit::InputError("profile columns " + std::to_string(j) + " and " + std::to_string(j + 1) +
                                      " are not apart in x in float32 (too many --segments?)");
    for (const ProfilePoint &p : lower)
        if (!(static_cast<float>(p.y) < static_cast<float>(profile.top)))
            throw bodyfit::InputError("the profile's lower edge reaches its top");

    bodyfit::SurfaceMesh mesh;
    // Vertex numbering: per z level (z0, then z1), the lower polyline, then the top above it.
    for (const double z : {profile.z0, profile.z1})
    {
        for (const ProfilePoint &p : lower)
            mesh.vertices.emplace_back(p.x, p.y, z);
        for (const ProfilePoint &p : lower)
            mesh.vertices.emplace_back(p.x, profile.top, z);
    }
    const auto bottom = [&](int level, int j) { return level * 2 * columns + j; };
    const auto top = [&](int level, int j) { return level * 2 * columns + columns + j; };

    // Caps: counter-clockwise in (x, y) faces +z, so the z1 cap is, the z0 cap reversed.
    for (int j = 0; j + 1 < columns; ++j)
    {
        mesh.triangles.push_back({bottom(1, j), bottom(1, j + 1), top(1, j + 1)});
        mesh.triangles.push_back({bottom(1, j), top(1, j + 1), top(1, j)});
        mesh.triangles.push_back({bottom(0, j), top(0, j + 1), bottom(0, j + 1)});
        mesh.triangles.push_back({bottom(0, j), top(0, j), top(0, j + 1)});
    }
    // Sides: the boundary counter-clockwise (lower polyline forwards, up the far end, the top
    // backwards, down the near end); the quad over edge p -> q is p0 q0 q1 p1, its outward normal
    // the edge direction turned clockwise.
    std::vector<int> ring;
    for (int j = 0; j < columns; ++j)
        ring.push_back(j);
    for (int j = columns - 1; j >= 0; --j)
        ring.push_back(columns + j);
    const int level1 = 2 * columns;
    for (std::size_t e = 0; e < ring.size(); ++e)
    {
        const int p = ring[e], q = ring[(e + 1) % ring.size()];
        mesh.triangles.push_back({p, q, q + level1});
        mesh.triangles.push_back({p, q + level1, p + level1});
    }
    return mesh;
}

/** Takes "--part NAME" out of the arguments (GeneratorArguments reads numbers only) and leaves
 *  the rest for it. */
std::vector<char *> withoutPart(int argc, char **argv, std::string &part, bool &part_without_value)
{
    std::vector<char *> rest;
    for (int i = 0; i < argc; ++i)
    {
        if (i > 0 && std::strcmp(argv[i], "--part") == 0)
        {
            if (i + 1 < argc)
                part = argv[++i];
            else
                part_without_value = true;
            continue;
        }
        rest.push_back(argv[i]);
    }
    rest.push_back(nullptr);
    return rest;
}
} // namespace

int main(int argc, char **argv)
{
    std::string part;
    bool part_without_value = false;
    std::vector<char *> rest = withoutPart(argc, argv, part, part_without_value);
    int segments = 32;
    bodyfit::generators::GeneratorArguments arguments("make_owsc_stl", usage);
    arguments.option("--segments", segments);
    return bodyfit::generators::runGenerator(
        arguments, static_cast<int>(rest.size()) - 1, rest.data(), [&](const std::string &output_path) {
            if (part_without_value)
                throw bodyfit::InputError("--part needs a value");
            // No date or path in the header: it must not change between runs.
            std::ostringstream header;
            header << "bodyfit make_owsc_stl " << part;
            ExtrudedProfile profile;
            if (part == "tank_space")
                profile = tankSpace();
            else if (part == "flap")
            {
                profile = flap(segments);
                header << " segments " << segments;
            }
            else if (part == "base")
                profile = base();
            else if (part.empty())
                throw bodyfit::InputError("no --part given");
            else
                throw bodyfit::InputError("unknown --part '" + part + "' (tank_space, flap or base)");
            const bodyfit::SurfaceMesh mesh = extrude(profile);
            bodyfit::writeBinaryStlFile(output_path, mesh, header.str());
            std::cout << "wrote " << output_path << ": " << part << ", " << mesh.triangles.size() << " triangles, "
                      << mesh.vertices.size() << " vertices\n";
        });
}
