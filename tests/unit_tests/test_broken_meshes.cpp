// Meshes broken on purpose, the way real exporters leave them: the inside/outside decision and the
// distances must stay right.
#include "icosphere.h"
#include "triangle_mesh_shape.h"

#include <gtest/gtest.h>
#include <random>

using namespace bodyfit;

namespace
{
SurfaceMesh sphereMesh(Real radius, const Vec3d &centre = Vec3d::Zero(), int subdivisions = 3)
{
    SurfaceMesh mesh = makeIcosphere(radius, subdivisions);
    for (Vec3d &v : mesh.vertices)
        v += centre;
    return mesh;
}

void append(SurfaceMesh &to, const SurfaceMesh &from)
{
    const int offset = static_cast<int>(to.vertices.size());
    to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
    for (auto tri : from.triangles)
        to.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
}

/** Fraction of random points in the box [-extent, extent]^3 classified as the exact region says. */
template <typename Exact>
double agreement(const TriangleMeshShape &shape, Real extent, const Exact &exact_inside, Real margin)
{
    std::mt19937_64 random(17);
    std::uniform_real_distribution<Real> coordinate(-extent, extent);
    int agree = 0, total = 0;
    while (total < 3000)
    {
        const Vecd p(coordinate(random), coordinate(random), coordinate(random));
        const int exact = exact_inside(p, margin);
        if (exact < 0)
            continue; // too close to a surface to judge against the faceted mesh
        agree += shape.contains(p) == (exact == 1);
        ++total;
    }
    return double(agree) / total;
}

int insideSphere(const Vecd &p, Real margin, Real radius, const Vecd &centre = Vecd::Zero())
{
    const Real d = (p - centre).norm() - radius;
    return std::abs(d) < margin ? -1 : (d < 0 ? 1 : 0);
}
} // namespace

TEST(BrokenMeshes, SphereWithTrianglesRemoved)
{
    SurfaceMesh mesh = sphereMesh(1.0);
    // Punch three holes: drop triangles around three vertices.
    for (int hole : {0, 5, 9})
    {
        const Vec3d centre = mesh.vertices[hole];
        std::vector<std::array<int, 3>> kept;
        for (const auto &tri : mesh.triangles)
            if ((mesh.vertices[tri[0]] - centre).norm() > 0.25)
                kept.push_back(tri);
        mesh.triangles = kept;
    }
    TriangleMeshShape shape("holey sphere", mesh);
    EXPECT_GT(shape.repairReport().open_edges, 10u);
    EXPECT_FALSE(shape.repairReport().isClosed());
    EXPECT_TRUE(shape.contains(Vecd(0.0, 0.0, 0.0)));
    EXPECT_TRUE(shape.contains(0.9 * mesh.vertices[0])); // right under a hole
    EXPECT_FALSE(shape.contains(1.2 * mesh.vertices[0]));
    EXPECT_GE(agreement(shape, 1.5, [](const Vecd &p, Real m) { return insideSphere(p, m, 1.0); }, 0.05), 0.995);
}

TEST(BrokenMeshes, SomeTrianglesFlipped)
{
    SurfaceMesh mesh = sphereMesh(1.0);
    for (std::size_t t = 0; t < mesh.triangles.size(); t += 7)
        std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
    TriangleMeshShape shape("patchy sphere", mesh);
    EXPECT_EQ(shape.repairReport().reoriented_triangles, (mesh.triangles.size() + 6) / 7);
    EXPECT_EQ(agreement(shape, 1.5, [](const Vecd &p, Real m) { return insideSphere(p, m, 1.0); }, 0.02), 1.0);
    EXPECT_NEAR(shape.enclosedVolume(), 4.0 / 3.0 * M_PI, 0.05);
}

TEST(BrokenMeshes, AllTrianglesFlipped)
{
    SurfaceMesh mesh = sphereMesh(1.0);
    for (auto &tri : mesh.triangles)
        std::swap(tri[1], tri[2]);
    TriangleMeshShape shape("inside-out sphere", mesh);
    EXPECT_EQ(shape.repairReport().reoriented_triangles, mesh.triangles.size());
    EXPECT_TRUE(shape.contains(Vecd::Zero()));
    EXPECT_NEAR(shape.signedDistance(Vecd::Zero()), -1.0, 0.02);
    EXPECT_GT(shape.enclosedVolume(), 0.0);
}

TEST(BrokenMeshes, DuplicateAndDegenerateTriangles)
{
    SurfaceMesh mesh = sphereMesh(1.0);
    const std::size_t original = mesh.triangles.size();
    for (std::size_t t = 0; t < 10; ++t)
        mesh.triangles.push_back(mesh.triangles[t]);                       // exact duplicates
    mesh.triangles.push_back({mesh.triangles[3][1], mesh.triangles[3][2], mesh.triangles[3][0]}); // rotated duplicate
    mesh.vertices.push_back(0.5 * (mesh.vertices[0] + mesh.vertices[1]));  // a sliver of zero area
    mesh.triangles.push_back({0, 1, static_cast<int>(mesh.vertices.size()) - 1});
    TriangleMeshShape shape("messy sphere", mesh);
    EXPECT_EQ(shape.repairReport().duplicate_triangles, 11u);
    EXPECT_EQ(shape.repairReport().degenerate_triangles, 1u);
    EXPECT_EQ(shape.numberOfTriangles(), original);
    EXPECT_EQ(agreement(shape, 1.5, [](const Vecd &p, Real m) { return insideSphere(p, m, 1.0); }, 0.02), 1.0);
}

TEST(BrokenMeshes, TwoOverlappingSpheresAreTheirUnion)
{
    SurfaceMesh mesh = sphereMesh(1.0, Vec3d(-0.5, 0, 0), 4);
    append(mesh, sphereMesh(1.0, Vec3d(0.5, 0, 0), 4));
    TriangleMeshShape shape("two spheres", mesh);
    EXPECT_EQ(shape.repairReport().shells, 2u);
    EXPECT_EQ(shape.repairReport().cavities, 0u);
    auto inside = [](const Vecd &p, Real m) {
        const int a = insideSphere(p, m, 1.0, Vecd(-0.5, 0, 0)), b = insideSphere(p, m, 1.0, Vecd(0.5, 0, 0));
        return (a < 0 || b < 0) ? -1 : (a || b);
    };
    EXPECT_EQ(agreement(shape, 2.0, inside, 0.02), 1.0);
    // In the overlap, the part of each sphere inside the other is not surface: the nearest surface
    // is the seam circle (x = 0, radius sqrt(3)/2), found to within a triangle's size.
    const Real edge = 0.08;
    EXPECT_NEAR(shape.signedDistance(Vecd(0.0, 0.0, 0.0)), -std::sqrt(0.75), edge);
    EXPECT_NEAR(shape.signedDistance(Vecd(0.4, 0.0, 0.0)), -std::sqrt(0.16 + 0.75), edge);
    EXPECT_NEAR(shape.signedDistance(Vecd(-1.2, 0.0, 0.0)), -0.3, 0.01); // away from the seam: exact
}

TEST(BrokenMeshes, BossStandingOnAPlateHidesThePlateFaceUnderIt)
{
    // A plate whose top face is two triangles, and a boss through its middle: no corner of those
    // triangles is inside the boss, but their middle is, and must not count as surface there.
    SurfaceMesh mesh = TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(2.0, 2.0, 0.25))->surface();
    append(mesh, TriangleMeshShape::brick(Vec3d(0.0, 0.0, 0.8), Vec3d(0.5, 0.5, 0.9))->surface());
    TriangleMeshShape shape("plate and boss", mesh);
    EXPECT_EQ(shape.repairReport().shells, 2u);
    // Just above the plate's top (z = 0.25) inside the boss its sides are 0.5 away; just below,
    // the plate's bottom 0.45.
    EXPECT_NEAR(shape.signedDistance(Vecd(0.0, 0.0, 0.3)), -0.5, 0.01);
    EXPECT_NEAR(shape.signedDistance(Vecd(0.0, 0.0, 0.2)), -0.45, 0.01);
    // On the plate away from the boss the top face is still there.
    EXPECT_NEAR(shape.signedDistance(Vecd(1.5, 0.0, 0.2)), -0.05, 1e-9);
    EXPECT_NEAR(shape.signedDistance(Vecd(1.5, 0.0, 0.3)), 0.05, 1e-9);
}

TEST(BrokenMeshes, SphereInsideASphereIsHollow)
{
    // Both shells exported facing outward, as many tools do: the inner one is a cavity.
    SurfaceMesh mesh = sphereMesh(1.0);
    append(mesh, sphereMesh(0.5));
    TriangleMeshShape shape("hollow sphere", mesh);
    EXPECT_EQ(shape.repairReport().cavities, 1u);
    EXPECT_FALSE(shape.contains(Vecd(0.1, 0.0, 0.0)));
    EXPECT_TRUE(shape.contains(Vecd(0.75, 0.0, 0.0)));
    EXPECT_NEAR(shape.signedDistance(Vecd(0.1, 0.0, 0.0)), 0.4, 0.02);
    EXPECT_NEAR(shape.signedDistance(Vecd(0.75, 0.0, 0.0)), -0.25, 0.02);
    EXPECT_NEAR(shape.enclosedVolume(), 4.0 / 3.0 * M_PI * (1.0 - 0.125), 0.05);
    // An island in the cavity is a body again.
    append(mesh, sphereMesh(0.2));
    TriangleMeshShape island("sphere in a hollow sphere", mesh);
    EXPECT_TRUE(island.contains(Vecd(0.05, 0.0, 0.0)));
    EXPECT_FALSE(island.contains(Vecd(0.35, 0.0, 0.0)));
}

TEST(BrokenMeshes, DisjointPartsShareOneQueryStructure)
{
    SurfaceMesh mesh = sphereMesh(1.0, Vec3d(-3, 0, 0));
    append(mesh, sphereMesh(1.0, Vec3d(3, 0, 0)));
    append(mesh, sphereMesh(0.5, Vec3d(0, 3, 0)));
    TriangleMeshShape shape("three balls", mesh);
    EXPECT_EQ(shape.repairReport().shells, 3u);
    EXPECT_TRUE(shape.contains(Vecd(-3, 0, 0)));
    EXPECT_TRUE(shape.contains(Vecd(3, 0.5, 0)));
    EXPECT_TRUE(shape.contains(Vecd(0, 3, 0)));
    EXPECT_FALSE(shape.contains(Vecd(0, 0, 0)));
    EXPECT_NEAR(shape.signedDistance(Vecd(0, 0, 0)), 2.0, 0.02);
}

TEST(BrokenMeshes, VolumeOfOverlappingSpheresIsTheUnionsVolume)
{
    SurfaceMesh mesh = sphereMesh(1.0, Vec3d(-0.5, 0, 0), 5);
    append(mesh, sphereMesh(1.0, Vec3d(0.5, 0, 0), 5));
    TriangleMeshShape shape("two spheres", mesh);
    // Two unit spheres with centres 1 apart: 2 * 4/3 pi - lens (5/12 pi).
    const Real exact = 8.0 / 3.0 * M_PI - 5.0 / 12.0 * M_PI;
    EXPECT_NEAR(shape.enclosedVolume() / exact, 1.0, 0.01);
}
