// Meshes as other tools write them: each triangle's own copies of its corners a rounding apart
// (welded, so the surface is closed), and small holes where triangles were lost (closed) or large
// openings (reported where they are).
#include "asset_path.h"
#include "icosphere.h"
#include "lattice_generator.h"
#include "relaxation_diagnostics.h"
#include "relaxation_step.h"
#include "stl_file.h"
#include "test_files.h"
#include "triangle_mesh_shape.h"
#include "vertex_welding.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

using namespace bodyfit;

namespace
{
/** Every triangle with its own copies of its corners, each coordinate moved by up to `relative`
 *  times the bounding-box diagonal: a double-precision exporter's rounding, seen through STL. */
SurfaceMesh triangleSoup(const SurfaceMesh &mesh, Real relative, std::uint64_t seed = 5)
{
    BoundingBox box;
    for (const Vec3d &v : mesh.vertices)
        box.add(v);
    const Real amplitude = relative * (box.upper - box.lower).norm();
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<Real> jitter(-amplitude, amplitude);
    SurfaceMesh soup;
    for (const auto &tri : mesh.triangles)
    {
        const int first = static_cast<int>(soup.vertices.size());
        for (int k = 0; k < 3; ++k)
            soup.vertices.push_back(mesh.vertices[tri[k]] + Vec3d(jitter(random), jitter(random), jitter(random)));
        soup.triangles.push_back({first, first + 1, first + 2});
    }
    return soup;
}

/** The mesh without the triangles that have a corner within `radius` of `centre`. */
SurfaceMesh withHole(SurfaceMesh mesh, const Vec3d &centre, Real radius)
{
    std::vector<std::array<int, 3>> kept;
    for (const auto &tri : mesh.triangles)
        if ((mesh.vertices[tri[0]] - centre).norm() > radius && (mesh.vertices[tri[1]] - centre).norm() > radius &&
            (mesh.vertices[tri[2]] - centre).norm() > radius)
            kept.push_back(tri);
    mesh.triangles = kept;
    return mesh;
}

/** Points in the box around the shapes, at least `margin` from the reference surface. */
std::vector<Vecd> samplePoints(const TriangleMeshShape &reference, Real margin, int count)
{
    const BoundingBox box = reference.boundingBox().expanded(margin);
    std::mt19937_64 random(11);
    std::uniform_real_distribution<Real> u(0.0, 1.0);
    std::vector<Vecd> points;
    while (static_cast<int>(points.size()) < count)
    {
        const Vecd p = box.lower + (box.upper - box.lower).cwiseProduct(Vecd(u(random), u(random), u(random)));
        if (std::abs(reference.signedDistance(p)) >= margin)
            points.push_back(p);
    }
    return points;
}

std::vector<Vecd> relaxedPositions(const std::shared_ptr<TriangleMeshShape> &mesh, Real dx, int steps,
                                   RelaxationDiagnostics &end)
{
    SPHSystem system(mesh->boundingBox().expanded(4.0 * dx), dx);
    SPHBody body(system, "sphere", std::make_shared<LevelSetShape>(mesh, dx));
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, 3);
    InnerRelation inner(body);
    RelaxationStep relaxation(inner);
    for (int step = 0; step < steps; ++step)
        relaxation.exec();
    end = measureRelaxation(inner, steps, relaxation.lastTimeStep());
    return body.particles().positions();
}
} // namespace

TEST(MeshWelding, CopiesARoundingApartBecomeOneVertex)
{
    const SurfaceMesh sphere = makeIcosphere(1.0, 3);
    SurfaceMesh soup = triangleSoup(sphere, 1e-12);
    const std::size_t copies = soup.vertices.size();
    EXPECT_EQ(weldNearbyVertices(soup), copies - sphere.vertices.size());
    EXPECT_EQ(soup.vertices.size(), sphere.vertices.size());
    ASSERT_EQ(soup.triangles.size(), sphere.triangles.size());
    EXPECT_EQ(soup.dropped_degenerate_triangles, 0u);
    // Each welded triangle has the corners of the original, to the rounding.
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_LT((soup.vertices[soup.triangles[t][k]] - sphere.vertices[sphere.triangles[t][k]]).norm(), 1e-11);
}

TEST(MeshWelding, CopiesRoundedToNineDigitsBecomeOneVertex)
{
    // Each coordinate moved by up to 2e-9 of the size, as an exporter rounding to 9 significant
    // digits leaves it: copies up to 2 sqrt(3) 2e-9 = 6.9e-9 of the size apart, within the welding
    // distance, are one vertex again and the sphere is closed.
    const SurfaceMesh sphere = makeIcosphere(1.0, 3);
    TriangleMeshShape soup("rounded", triangleSoup(sphere, 2e-9));
    EXPECT_EQ(soup.repairReport().open_edges, 0u);
    EXPECT_TRUE(soup.repairReport().isClosed());
    EXPECT_EQ(soup.repairReport().welded_vertices, 3 * sphere.triangles.size() - sphere.vertices.size());
}

TEST(MeshWelding, VerticesFartherApartThanTheToleranceStayApart)
{
    // A sliver triangle whose short edge is 1e-7 of the mesh's size (10 times the welding
    // distance) keeps its three corners.
    SurfaceMesh mesh = makeIcosphere(1.0, 2);
    const int n = static_cast<int>(mesh.vertices.size());
    const Real diagonal = 2.0 * std::sqrt(3.0) * 0.99; // about: the icosphere's box is at most [-1, 1]^3
    mesh.vertices.push_back(Vec3d(0.0, 0.0, 2.0));
    mesh.vertices.push_back(Vec3d(1e-7 * diagonal, 0.0, 2.0));
    mesh.vertices.push_back(Vec3d(0.0, 0.5, 2.0));
    mesh.triangles.push_back({n, n + 1, n + 2});
    const std::size_t vertices = mesh.vertices.size();
    EXPECT_EQ(weldNearbyVertices(mesh), 0u);
    EXPECT_EQ(mesh.vertices.size(), vertices);
}

TEST(MeshWelding, ASoupOfTrianglesIsAClosedSurfaceWithTheOriginalsInside)
{
    const SurfaceMesh sphere = makeIcosphere(6.0, 4);
    TriangleMeshShape clean("sphere", sphere);
    TriangleMeshShape soup("soup", triangleSoup(sphere, 1e-12));
    EXPECT_EQ(soup.repairReport().open_edges, 0u);
    EXPECT_TRUE(soup.repairReport().isClosed());
    EXPECT_EQ(soup.repairReport().shells, 1u);
    EXPECT_EQ(soup.repairReport().welded_vertices, 3 * sphere.triangles.size() - sphere.vertices.size());
    EXPECT_NEAR(soup.enclosedVolume(), clean.enclosedVolume(), 1e-9 * clean.enclosedVolume());
    // Inside is decided by the exact test on both: the same answer at every point farther from
    // the surface than the rounding, and distances equal to it.
    for (const Vecd &p : samplePoints(clean, 1e-6, 4000))
    {
        ASSERT_EQ(soup.contains(p), clean.contains(p)) << p.transpose();
        ASSERT_NEAR(soup.signedDistance(p), clean.signedDistance(p), 1e-9);
    }
}

TEST(MeshWelding, ParticlesInAWeldedSoupAreThoseOfTheCleanMesh)
{
    // The meshes differ by 1e-12 of their size and the level set stores phi in single precision
    // (a unit of the last place is 6e-8 dx): the relaxed particles agree to far below what the
    // relaxation resolves, and none lies outside the exact mesh.
    const Real dx = 1.0;
    const SurfaceMesh sphere = makeIcosphere(6.0, 4);
    RelaxationDiagnostics clean_end, soup_end;
    const auto clean = relaxedPositions(std::make_shared<TriangleMeshShape>("sphere", sphere), dx, 40, clean_end);
    const auto soup =
        relaxedPositions(std::make_shared<TriangleMeshShape>("soup", triangleSoup(sphere, 1e-12)), dx, 40, soup_end);
    ASSERT_EQ(soup.size(), clean.size());
    Real largest = 0.0;
    for (std::size_t i = 0; i < soup.size(); ++i)
        largest = std::max(largest, (soup[i] - clean[i]).norm());
    EXPECT_LT(largest, 1e-4 * dx);
    EXPECT_EQ(soup_end.particles_outside_exact, 0u);
    EXPECT_EQ(soup_end.particles_outside, 0u);
    EXPECT_NEAR(soup_end.spacing_min, clean_end.spacing_min, 1e-4);
}

class MeshWeldingFiles : public bodyfit_test::FileTest
{
  protected:
    MeshWeldingFiles() : FileTest("mesh_welding") {}
};

TEST_F(MeshWeldingFiles, AsciiStlWithCornersARoundingApartIsReadClosed)
{
    const SurfaceMesh sphere = makeIcosphere(40.0, 3);
    const SurfaceMesh soup = triangleSoup(sphere, 1e-12);
    {
        std::ofstream out(path("soup.stl"));
        out << "solid soup\n";
        char line[128];
        for (const auto &tri : soup.triangles)
        {
            out << "facet normal 0 0 0\nouter loop\n";
            for (int k = 0; k < 3; ++k)
            {
                const Vec3d &v = soup.vertices[tri[k]];
                std::snprintf(line, sizeof line, "vertex %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
                out << line;
            }
            out << "endloop\nendfacet\n";
        }
        out << "endsolid soup\n";
    }
    const auto shape = TriangleMeshShape::fromFile(path("soup.stl"));
    EXPECT_EQ(shape->repairReport().open_edges, 0u);
    EXPECT_EQ(shape->repairReport().shells, 1u);
    EXPECT_EQ(shape->numberOfTriangles(), sphere.triangles.size());
}

TEST(HoleClosing, ASmallHoleIsPatchedAndTheInsideIsExactAgain)
{
    // A hole of the 5 triangles around a vertex of a sphere of radius 1 (subdivided 4 times, edges of
    // about 0.08): its flat patch lies at most r^2 / 2R = 0.0032 inside the sphere's facets.
    const SurfaceMesh sphere = makeIcosphere(1.0, 4);
    TriangleMeshShape clean("sphere", sphere);
    const Vec3d top = sphere.vertices[0];
    TriangleMeshShape holey("holey sphere", withHole(sphere, top, 0.01));
    const MeshRepairReport &report = holey.repairReport();
    EXPECT_EQ(report.closed_holes, 1u);
    EXPECT_EQ(report.closed_hole_edges, 5u); // vertex 0 is one of the icosahedron's, with five triangles
    EXPECT_EQ(report.open_edges, 0u);
    EXPECT_TRUE(report.isClosed());
    EXPECT_TRUE(report.open_holes.empty());
    for (const Vecd &p : samplePoints(clean, 0.004, 4000))
        ASSERT_EQ(holey.contains(p), clean.contains(p)) << p.transpose();
    // Right under the patch, distances as the intact sphere's, to the patch's sag.
    // The patch bulges with the sphere: r^2 / 8R = 0.0008 from it, a quarter of a flat cap's sag.
    EXPECT_NEAR(holey.signedDistance(0.95 * top), clean.signedDistance(0.95 * top), 0.0008);
}

TEST(HoleClosing, AHoleOfTwentyThreeEdgesInTheHeartIsClosed)
{
    // The project's heart with the triangles within 3.5 mm of one of its vertices cut out: a
    // loop of 23 edges, 30 mm around (0.21 of the heart's diagonal), as an exporter loses them.
    const SurfaceMesh heart = readStlFile(assetPath("heart.stl"));
    TriangleMeshShape intact("heart", heart);
    const Vec3d centre = heart.vertices[heart.vertices.size() / 3];
    const SurfaceMesh cut = withHole(heart, centre, 3.5);
    ASSERT_GT(heart.triangles.size() - cut.triangles.size(), 10u);
    TriangleMeshShape holey("holey heart", cut);
    const MeshRepairReport &report = holey.repairReport();
    EXPECT_EQ(report.closed_holes, 1u);
    EXPECT_EQ(report.closed_hole_edges, 23u);
    EXPECT_EQ(report.open_edges, 0u);
    // Away from the patch (a flat cap across a 10 mm hole on a heart whose surface bends with radii
    // of 10 mm and more sags under 1 mm), the inside is the intact heart's.
    for (const Vecd &p : samplePoints(intact, 1.0, 3000))
        ASSERT_EQ(holey.contains(p), intact.contains(p)) << p.transpose();
}

TEST(HoleClosing, ALargeOpeningIsLeftAndReportedWhereItIs)
{
    // A cap of radius 0.6 cut off a unit sphere: its rim (perimeter 3.8) is an opening a body
    // may really have, larger than a quarter of the box's diagonal; it stays open and is named.
    const SurfaceMesh sphere = makeIcosphere(1.0, 4);
    SurfaceMesh cut = sphere;
    std::vector<std::array<int, 3>> kept;
    for (const auto &tri : cut.triangles)
        if (cut.vertices[tri[0]].z() < 0.8 && cut.vertices[tri[1]].z() < 0.8 && cut.vertices[tri[2]].z() < 0.8)
            kept.push_back(tri);
    cut.triangles = kept;
    TriangleMeshShape open("open sphere", cut);
    const MeshRepairReport &report = open.repairReport();
    EXPECT_EQ(report.closed_holes, 0u);
    EXPECT_GT(report.open_edges, 30u);
    ASSERT_EQ(report.open_holes.size(), 1u);
    const BoundaryLoop &rim = report.open_holes.front();
    EXPECT_EQ(rim.vertices.size(), report.open_edges);
    EXPECT_NEAR(rim.centre.z(), 0.77, 0.04); // the rim's vertices lie just below z = 0.8
    EXPECT_NEAR(rim.centre.x(), 0.0, 0.02);
    EXPECT_NE(report.openSurfaceDescription().find("holes around ("), std::string::npos);
    EXPECT_FALSE(report.isClosed());
}

namespace
{
/** A unit cube whose side face x-z at y = 0 has its bottom edge split at (0.5, 0, 0) while the
 *  bottom face keeps it whole: a T-junction, the crack closed by a zero-area sliver if asked. */
SurfaceMesh cubeWithTJunction(bool sliver)
{
    SurfaceMesh cube;
    cube.vertices = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(1, 1, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1),
                     Vec3d(1, 0, 1), Vec3d(1, 1, 1), Vec3d(0, 1, 1), Vec3d(0.5, 0, 0)};
    cube.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 8, 5}, {8, 1, 5}, {0, 5, 4},
                      {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    if (sliver)
        cube.triangles.push_back({0, 1, 8});
    return cube;
}

void expectAClosedUnitCube(const TriangleMeshShape &shape)
{
    EXPECT_TRUE(shape.repairReport().isClosed());
    EXPECT_TRUE(shape.repairReport().open_holes.empty());
    EXPECT_NEAR(shape.signedDistance(Vecd(0.5, 0.5, 0.5)), -0.5, 1e-12);
    EXPECT_NEAR(shape.signedDistance(Vecd(0.5, 0.1, 0.2)), -0.1, 1e-12); // beside the split edge
    EXPECT_TRUE(shape.contains(Vecd(0.5, 0.01, 0.01)));
    EXPECT_FALSE(shape.contains(Vecd(0.5, -0.01, 0.01)));
}
} // namespace

TEST(HoleClosing, ACrackAtATJunctionIsClosedBySplittingTheTriangleBesideIt)
{
    TriangleMeshShape cube("cube", cubeWithTJunction(false));
    const MeshRepairReport &report = cube.repairReport();
    EXPECT_EQ(report.closed_cracks, 1u);
    EXPECT_EQ(report.closed_holes, 0u);     // a patch of the crack would have no area ...
    EXPECT_EQ(report.degenerate_triangles, 0u); // ... and be removed again, opening the crack
    expectAClosedUnitCube(cube);
}

TEST(HoleClosing, ASliverOverATJunctionIsCountedOnceAndLeavesNoHole)
{
    SurfaceMesh mesh = cubeWithTJunction(true);
    mesh.triangles.push_back({2, 2, 3}); // repeated corners, dropped as read
    mesh.dropped_degenerate_triangles = 0;
    TriangleMeshShape cube("cube", mesh);
    const MeshRepairReport &report = cube.repairReport();
    EXPECT_EQ(report.degenerate_triangles, 2u);
    EXPECT_EQ(report.closed_cracks, 1u);
    EXPECT_EQ(report.open_edges, 0u);
    expectAClosedUnitCube(cube);
}
