// The committed OWSC wave-tank assets (assets/owsc_*.stl, Wei et al. 2015): each reads back as one
// closed, outward shell with the specified bounding box, volume and inside.
#include "asset_path.h"
#include "stl_file.h"
#include "triangle_mesh_shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace bodyfit;

namespace
{
/** A coordinate as the STL file stores it (float32). */
double stored(double value) { return static_cast<double>(static_cast<float>(value)); }

struct Point2
{
    double x, y;
};

/** Area of the region lower(x) <= y <= top over the polyline's x range (the trapezoid rule is exact
 *  for a polyline), every coordinate as stored. */
double areaUnder(const std::vector<Point2> &lower, double top)
{
    double area = 0.0;
    for (std::size_t j = 0; j + 1 < lower.size(); ++j)
        area += (stored(lower[j + 1].x) - stored(lower[j].x)) *
                (stored(top) - 0.5 * (stored(lower[j].y) + stored(lower[j + 1].y)));
    return area;
}

/** Signed volume of the mesh as read, before any repair: positive when its facets face outward. */
double signedVolumeAsWritten(const SurfaceMesh &mesh)
{
    const Vec3d origin = mesh.vertices.front();
    double six_volume = 0.0;
    for (const auto &t : mesh.triangles)
        six_volume += (mesh.vertices[t[0]] - origin)
                          .dot((mesh.vertices[t[1]] - origin).cross(mesh.vertices[t[2]] - origin));
    return six_volume / 6.0;
}

struct OwscPart
{
    std::string file;
    std::size_t triangles, vertices;
    Vec3d lower, upper;    // bounding box as specified
    double volume_stored;  // the analytic volume of the part with its corners rounded to float32
    double volume_decimal; // the analytic volume with the decimal dimensions
};

/** Reads the asset; checks it is one closed shell facing outward with the expected counts, box and
 *  volumes; returns its shape for the inside tests. */
std::shared_ptr<TriangleMeshShape> checkedPart(const OwscPart &part)
{
    const SurfaceMesh mesh = readStlFile(assetPath(part.file));
    EXPECT_EQ(mesh.dropped_degenerate_triangles, 0u);
    EXPECT_EQ(mesh.triangles.size(), part.triangles);
    EXPECT_EQ(mesh.vertices.size(), part.vertices);
    auto shape = std::make_shared<TriangleMeshShape>(part.file, mesh);
    const MeshRepairReport &report = shape->repairReport();
    EXPECT_EQ(report.open_edges, 0u);
    EXPECT_EQ(report.non_manifold_edges, 0u);
    EXPECT_EQ(report.degenerate_triangles, 0u);
    EXPECT_EQ(report.duplicate_triangles, 0u);
    EXPECT_EQ(report.reoriented_triangles, 0u); // consistently oriented and outward as written
    EXPECT_EQ(report.shells, 1u);
    EXPECT_EQ(report.cavities, 0u);

    for (int d = 0; d < 3; ++d)
    {
        EXPECT_EQ(shape->boundingBox().lower[d], stored(part.lower[d])) << "axis " << d;
        EXPECT_EQ(shape->boundingBox().upper[d], stored(part.upper[d])) << "axis " << d;
    }
    // Against the stored corners the divergence theorem is exact up to double rounding.
    EXPECT_NEAR(signedVolumeAsWritten(mesh), part.volume_stored, 1e-9 * part.volume_stored);
    EXPECT_NEAR(shape->enclosedVolume(), part.volume_stored, 1e-9 * part.volume_stored);
    // float32 moves each face at x ~ 8 by up to 2.4e-7, together 4e-6 of the 0.12 m thickness of
    // flap and base; the tank's faces by less than 1e-7 of its sizes.
    EXPECT_NEAR(shape->enclosedVolume(), part.volume_decimal, 1e-5 * part.volume_decimal);
    return shape;
}

const double pi = 3.14159265358979323846;
} // namespace

TEST(OwscAssets, TankSpaceIsTheRoomAboveTheBed)
{
    const std::vector<Point2> bed{{-0.6, 0.0},    {4.82, 0.0},    {6.12, 0.155},
                                  {8.52, 0.155}, {12.22, 0.356}, {18.42, 0.356}};
    // 19.02 m x 1 m less the bed: 0.10075 + 0.372 + 0.94535 + 2.2072.
    const double profile_area = 19.02 - 3.6253;
    const OwscPart part{"owsc_tank_space.stl", 44, 24, Vec3d(-0.6, 0.0, 0.0), Vec3d(18.42, 1.0, 4.58),
                        areaUnder(bed, 1.0) * stored(4.58), profile_area * 4.58};
    const auto shape = checkedPart(part);
    EXPECT_TRUE(shape->contains(Vecd(5.0, 0.1, 2.0)));
    EXPECT_FALSE(shape->contains(Vecd(10.0, 0.1, 2.0))); // under the second slope: bed(10) = 0.235
    EXPECT_TRUE(shape->contains(Vecd(10.0, 0.25, 2.0)));
    EXPECT_TRUE(shape->contains(Vecd(18.0, 0.9, 4.0)));
    EXPECT_FALSE(shape->contains(Vecd(15.0, 0.3, 2.0))); // in the last flat bed (0.356)
    EXPECT_TRUE(shape->contains(Vecd(0.0, 0.5, 2.29)));  // in front of the piston face
    EXPECT_FALSE(shape->contains(Vecd(-0.7, 0.5, 2.29)));
    EXPECT_FALSE(shape->contains(Vecd(5.0, 1.05, 2.0)));
    EXPECT_FALSE(shape->contains(Vecd(5.0, 0.5, 4.65)));
}

TEST(OwscAssets, FlapIsRoundedAboutItsHinge)
{
    // The 32-gon half disc: its vertices on the circle of radius 0.06 about (7.92, 0.315), the
    // shoelace of them as stored; 16 r^2 sin(pi / 32) with the decimal radius.
    const int segments = 32;
    std::vector<Point2> arc;
    for (int k = 0; k <= segments; ++k)
    {
        const double angle = pi * k / segments;
        arc.push_back({stored(7.92 - 0.06 * std::cos(angle)), stored(0.315 - 0.06 * std::sin(angle))});
    }
    arc.front() = {stored(7.86), stored(0.315)};
    arc.back() = {stored(7.98), stored(0.315)};
    arc[segments / 2] = {stored(7.92), stored(0.255)};
    // The polygon closed along the diameter, counter-clockwise in (x, y), about the hinge so that
    // the sum keeps its digits.
    double twice_half_disc = 0.0;
    for (int k = 0; k <= segments; ++k)
    {
        const Point2 a = arc[k], b = arc[(k + 1) % (segments + 1)];
        twice_half_disc += (a.x - 7.92) * (b.y - 0.315) - (b.x - 7.92) * (a.y - 0.315);
    }
    const double half_disc_stored = 0.5 * twice_half_disc;
    const double box_stored = (stored(7.98) - stored(7.86)) * (stored(0.795) - stored(0.315));
    const double half_disc = 0.5 * segments * 0.06 * 0.06 * std::sin(pi / segments);
    const OwscPart part{"owsc_flap.stl",
                        8 * segments + 4,
                        4 * (segments + 1),
                        Vec3d(7.86, 0.255, 1.77),
                        Vec3d(7.98, 0.795, 2.81),
                        (box_stored + half_disc_stored) * (stored(2.81) - stored(1.77)),
                        (0.12 * 0.48 + half_disc) * 1.04};
    EXPECT_GT(half_disc_stored, 0.0);
    const auto shape = checkedPart(part);
    EXPECT_TRUE(shape->contains(Vecd(7.92, 0.27, 2.29)));
    EXPECT_FALSE(shape->contains(Vecd(7.87, 0.26, 2.29))); // beside the rounded bottom: 0.074 from the hinge
    EXPECT_FALSE(shape->contains(Vecd(7.92, 0.6, 1.7)));   // beyond the flap's side
    EXPECT_TRUE(shape->contains(Vecd(7.97, 0.79, 2.8)));
    EXPECT_FALSE(shape->contains(Vecd(7.92, 0.8, 2.29)));
    EXPECT_FALSE(shape->contains(Vecd(7.85, 0.5, 2.29)));
    // At 45 degrees below the hinge: inside 0.059 from it (the 32-gon's inradius is 0.05993), outside
    // at 0.061.
    const double diagonal = std::sqrt(0.5);
    EXPECT_TRUE(shape->contains(Vecd(7.92 - 0.059 * diagonal, 0.315 - 0.059 * diagonal, 2.29)));
    EXPECT_FALSE(shape->contains(Vecd(7.92 - 0.061 * diagonal, 0.315 - 0.061 * diagonal, 2.29)));
}

TEST(OwscAssets, BaseIsTheBlockUnderTheHinge)
{
    const OwscPart part{"owsc_base.stl",
                        12,
                        8,
                        Vec3d(7.86, 0.155, 1.77),
                        Vec3d(7.98, 0.255, 2.81),
                        (stored(7.98) - stored(7.86)) * (stored(0.255) - stored(0.155)) * (stored(2.81) - stored(1.77)),
                        0.12 * 0.1 * 1.04};
    const auto shape = checkedPart(part);
    EXPECT_TRUE(shape->contains(Vecd(7.92, 0.2, 2.29)));
    EXPECT_FALSE(shape->contains(Vecd(7.92, 0.26, 2.29)));
    EXPECT_FALSE(shape->contains(Vecd(7.92, 0.15, 2.29)));
    EXPECT_FALSE(shape->contains(Vecd(7.99, 0.2, 2.29)));
    EXPECT_FALSE(shape->contains(Vecd(7.92, 0.2, 2.82)));
}
