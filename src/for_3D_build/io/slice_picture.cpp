#include "slice_picture.h"
#include "atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bodyfit
{
namespace
{
/** A perceptually even ramp from dark blue (deep inside) to yellow (at the surface). */
std::string rampColour(Real t)
{
    static const Real anchors[5][3] = {
        {0.993, 0.906, 0.144}, {0.369, 0.788, 0.384}, {0.128, 0.567, 0.551}, {0.231, 0.322, 0.546}, {0.267, 0.005, 0.329}};
    t = std::clamp(t, 0.0, 1.0) * 4.0;
    const int k = std::min(static_cast<int>(t), 3);
    const Real f = t - k;
    char colour[8];
    int rgb[3];
    for (int c = 0; c < 3; ++c)
        rgb[c] = static_cast<int>(std::lround(255.0 * ((1.0 - f) * anchors[k][c] + f * anchors[k + 1][c])));
    std::snprintf(colour, sizeof(colour), "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
    return colour;
}
} // namespace

void writeSliceSvg(const std::string &path, const SPHBody &body, const SurfaceMesh &surface, const SlicePlane &plane)
{
    const int a = plane.axis, u = (a + 1) % 3, v = (a + 2) % 3;
    const Real dx = body.dx();
    const BoundingBox box = body.shape().boundingBox().expanded(2.0 * dx);
    const Real width_px = 900.0;
    const Real scale = width_px / (box.upper[u] - box.lower[u]);
    const Real height_px = scale * (box.upper[v] - box.lower[v]);
    auto X = [&](Real x) { return (x - box.lower[u]) * scale; };
    auto Y = [&](Real y) { return height_px - (y - box.lower[v]) * scale; }; // SVG's y points down
    const Real legend_px = 60.0;

    AtomicFileWriter file(path);
    std::ostream &out = file.stream();
    char line[256];
    std::snprintf(line, sizeof(line),
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.1f %.1f\">\n",
                  width_px, height_px + legend_px, width_px, height_px + legend_px);
    out << line << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

    const char *axis_names = "xyz";
    const auto &positions = body.particles().positions();
    const LevelSet &level_set = body.shape().levelSet();
    const Real slab = plane.half_thickness * dx;
    std::size_t shown = 0;
    out << "<g stroke=\"none\">\n";
    for (const Vecd &p : positions)
    {
        if (std::abs(p[a] - plane.position) > slab)
            continue;
        const Real depth = -level_set.probeSignedDistance(p) / (3.0 * dx);
        std::snprintf(line, sizeof(line), "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\"/>\n", X(p[u]),
                      Y(p[v]), 0.45 * dx * scale, rampColour(depth).c_str());
        out << line;
        ++shown;
    }
    out << "</g>\n<g stroke=\"black\" stroke-width=\"1\">\n";
    // Where the plane cuts each triangle: the segment between its two crossing edges.
    for (const auto &tri : surface.triangles)
    {
        Vec3d ends[2];
        int found = 0;
        for (int k = 0; k < 3 && found < 2; ++k)
        {
            const Vec3d &p = surface.vertices[tri[k]], &q = surface.vertices[tri[(k + 1) % 3]];
            const Real dp = p[a] - plane.position, dq = q[a] - plane.position;
            if ((dp < 0.0) != (dq < 0.0))
                ends[found++] = p + (dp / (dp - dq)) * (q - p);
        }
        if (found == 2)
        {
            std::snprintf(line, sizeof(line), "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", X(ends[0][u]),
                          Y(ends[0][v]), X(ends[1][u]), Y(ends[1][v]));
            out << line;
        }
    }
    out << "</g>\n";

    // Legend: the colour ramp and what it means.
    const Real y0 = height_px + 15.0;
    for (int k = 0; k < 100; ++k)
    {
        std::snprintf(line, sizeof(line), "<rect x=\"%.1f\" y=\"%.1f\" width=\"3\" height=\"14\" fill=\"%s\"/>\n",
                      20.0 + 3.0 * k, y0, rampColour(k / 99.0).c_str());
        out << line;
    }
    std::snprintf(line, sizeof(line),
                  "<text x=\"20\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"12\">distance to surface: 0"
                  " to 3 dx (dx = %.4g)</text>\n",
                  y0 + 30.0, dx);
    out << line;
    std::snprintf(line, sizeof(line),
                  "<text x=\"360\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"12\">%s, slice %c = %.4g, "
                  "%zu of %zu particles within %.2g dx; black: surface</text>\n",
                  y0 + 12.0, body.name().c_str(), axis_names[a], plane.position, shown, positions.size(),
                  plane.half_thickness);
    out << line << "</svg>\n";
    file.commit();
}
} // namespace bodyfit
