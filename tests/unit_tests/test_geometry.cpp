#include "ball_shape.h"
#include "box_shape.h"
#include "composite_shape.h"
#include "icosphere.h"
#include "level_set_shape.h"
#include "thin_feature_detection.h"
#include "triangle_mesh_shape.h"
#include "bodyfit_error.h"
#include "surface_mesh_file.h"
#include "triangle_tree.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <fstream>
#include <random>

using namespace bodyfit;

namespace
{
std::shared_ptr<TriangleMeshShape> icosphere(Real radius, int subdivisions, const Vec3d &centre = Vec3d::Zero())
{
    SurfaceMesh mesh = makeIcosphere(radius, subdivisions);
    for (Vec3d &v : mesh.vertices)
        v += centre;
    return std::make_shared<TriangleMeshShape>("icosphere", std::move(mesh));
}

SurfaceMesh reversed(SurfaceMesh mesh)
{
    for (auto &tri : mesh.triangles)
        std::swap(tri[1], tri[2]);
    return mesh;
}
} // namespace

TEST(ClosestPointOnTriangle, CoversFaceEdgeAndVertexRegions)
{
    const Vec3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_NEAR((closestPointOnTriangle(Vec3d(0.2, 0.2, 3), a, b, c) - Vec3d(0.2, 0.2, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR((closestPointOnTriangle(Vec3d(-1, -1, 1), a, b, c) - a).norm(), 0, 1e-15);
    EXPECT_NEAR((closestPointOnTriangle(Vec3d(0.5, -2, 0), a, b, c) - Vec3d(0.5, 0, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR((closestPointOnTriangle(Vec3d(1, 1, 0), a, b, c) - Vec3d(0.5, 0.5, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR((closestPointOnTriangle(Vec3d(3, 0.1, 0), a, b, c) - b).norm(), 0, 1e-15);
}

TEST(TriangleMeshShape, DistanceAndContainmentOfASphereMesh)
{
    auto sphere = icosphere(10.0, 5);
    std::mt19937_64 random(3);
    std::uniform_real_distribution<Real> coordinate(-14.0, 14.0);
    for (int n = 0; n < 2000; ++n)
    {
        const Vecd p(coordinate(random), coordinate(random), coordinate(random));
        const Real exact = p.norm() - 10.0;
        if (std::abs(exact) < 0.01)
            continue; // within the faceting error the sign is the mesh's, not the sphere's
        EXPECT_EQ(sphere->contains(p), exact < 0.0) << p.transpose();
        EXPECT_NEAR(sphere->signedDistance(p), exact, 0.01) << p.transpose();
        const Real bounded = sphere->signedDistanceWithin(p, 1.0);
        EXPECT_NEAR(bounded, std::abs(exact) < 0.99 ? exact : std::copysign(1.0, exact), 0.011);
    }
    EXPECT_NEAR(sphere->enclosedVolume(), 4.0 / 3.0 * M_PI * 1000.0, 0.01 * 4.0 / 3.0 * M_PI * 1000.0);
}

TEST(TriangleMeshShape, WindingNumberHandlesLatticeAlignedEdgesOverlapsAndCavities)
{
    // Simbody's brick has edges and vertices exactly on lattice lines: each must count once.
    auto brick = TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(1.0, 1.0, 1.0), 2);
    for (Real x : {-0.5, 0.0, 0.5})
        for (Real y : {-0.5, 0.0, 0.5})
        {
            EXPECT_TRUE(brick->contains(Vecd(x, y, 0.25)));
            EXPECT_FALSE(brick->contains(Vecd(x, y, 1.25)));
            EXPECT_FALSE(brick->contains(Vecd(x, y, -1.25)));
        }

    // Two overlapping spheres in one mesh: the union; a reversed inner sphere: a cavity.
    SurfaceMesh both = makeIcosphere(1.0, 3), inner = reversed(makeIcosphere(0.5, 3));
    const SurfaceMesh second = makeIcosphere(1.0, 3);
    auto append = [](SurfaceMesh &to, const SurfaceMesh &from, const Vec3d &shift) {
        const int offset = static_cast<int>(to.vertices.size());
        for (const Vec3d &v : from.vertices)
            to.vertices.push_back(v + shift);
        for (auto tri : from.triangles)
            to.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
    };
    append(both, second, Vec3d(1.2, 0.0, 0.0));
    TriangleMeshShape overlapping("overlap", both);
    EXPECT_TRUE(overlapping.contains(Vecd(0.6, 0.0, 0.0)));
    EXPECT_TRUE(overlapping.contains(Vecd(-0.5, 0.1, 0.1)));
    EXPECT_TRUE(overlapping.contains(Vecd(1.8, 0.1, 0.1)));
    EXPECT_FALSE(overlapping.contains(Vecd(0.6, 0.0, 1.0)));

    SurfaceMesh hollow = makeIcosphere(1.0, 3);
    append(hollow, inner, Vec3d::Zero());
    TriangleMeshShape shell("hollow", hollow);
    EXPECT_FALSE(shell.contains(Vecd(0.0, 0.01, 0.02)));
    EXPECT_TRUE(shell.contains(Vecd(0.0, 0.75, 0.0)));
    EXPECT_NEAR(shell.signedDistance(Vecd(0.0, 0.0, 0.0)), 0.5, 0.01);
}

TEST(CompositeShape, AddsAndSubtracts)
{
    auto composite = std::make_shared<CompositeShape>("ring");
    composite->add(icosphere(2.0, 4)).subtract(icosphere(1.0, 4));
    EXPECT_FALSE(composite->contains(Vecd(0.1, 0.0, 0.0)));
    EXPECT_TRUE(composite->contains(Vecd(1.5, 0.0, 0.0)));
    EXPECT_FALSE(composite->contains(Vecd(2.5, 0.0, 0.0)));
    EXPECT_NEAR(composite->signedDistance(Vecd(1.5, 0.0, 0.0)), -0.5, 0.01);
    EXPECT_NEAR(composite->signedDistance(Vecd(0.2, 0.0, 0.0)), 0.8, 0.01);
    EXPECT_NEAR(composite->boundingBox().upper.x(), 2.0, 1e-12);
}

TEST(CompositeShape, IntersectedWithAHalfSpaceKeepsOneSideAndItsBox)
{
    auto half_ball = std::make_shared<CompositeShape>("half ball");
    half_ball->add(icosphere(2.0, 4)).intersect(std::make_shared<BoxShape>("above", Vecd(-5.0, -5.0, 0.5), Vecd::Constant(5.0)));
    EXPECT_TRUE(half_ball->contains(Vecd(0.0, 0.0, 1.0)));
    EXPECT_FALSE(half_ball->contains(Vecd(0.0, 0.0, 0.4)));
    // The cut is a face: its distance and normal (down) inside, the sphere's farther up.
    Vecd normal;
    EXPECT_NEAR(half_ball->signedDistanceAndNormalWithin(Vecd(0.0, 0.0, 0.7), 10.0, normal), -0.2, 1e-12);
    EXPECT_NEAR(normal.z(), -1.0, 1e-12);
    EXPECT_NEAR(half_ball->signedDistance(Vecd(0.0, 0.0, 1.8)), -0.2, 0.01);
    EXPECT_NEAR(half_ball->signedDistance(Vecd(0.0, 0.0, 0.0)), 0.5, 1e-12);
    EXPECT_NEAR(half_ball->boundingBox().lower.z(), 0.5, 1e-12);
    EXPECT_NEAR(half_ball->boundingBox().upper.z(), 2.0, 1e-12);
    ASSERT_EQ(half_ball->partBoxes().size(), 1u);
    EXPECT_NEAR(half_ball->partBoxes()[0].lower.z(), 0.5, 1e-12);
}

TEST(LevelSet, MatchesTheExactDistanceAndNormalOfASphereInTheBand)
{
    const Real radius = 10.0, dx = 0.5;
    LevelSetShape level_set(icosphere(radius, 5), dx);
    std::mt19937_64 random(11);
    std::uniform_real_distribution<Real> unit(-1.0, 1.0);
    Real worst_phi = 0.0, worst_normal = 0.0;
    for (int n = 0; n < 5000; ++n)
    {
        Vecd direction(unit(random), unit(random), unit(random));
        if (direction.norm() < 1e-3)
            continue;
        direction.normalize();
        const Real exact = 3.0 * dx * unit(random); // anywhere within 3 dx of the surface
        const Vecd p = (radius + exact) * direction;
        worst_phi = std::max(worst_phi, std::abs(level_set.signedDistance(p) - exact));
        worst_normal = std::max(worst_normal, (level_set.normal(p) - direction).norm());
    }
    EXPECT_LE(worst_phi, 0.1 * dx);
    EXPECT_LE(worst_normal, 0.05);
    // Deep inside and far outside, the level set keeps only the sign.
    EXPECT_LT(level_set.signedDistance(Vecd::Zero()), -3.0 * dx);
    EXPECT_GT(level_set.signedDistance(Vecd(radius + 20.0, 0.0, 0.0)), 3.0 * dx);
}

TEST(LevelSet, InterpolatesTheDistanceToACurvedSurfaceWithoutBias)
{
    // Multilinear interpolation of the distance to a ball overestimates it by about
    // h^2 / (6 r) on average (0.008 dx at r = 20 dx), which put the surface layer that deep;
    // the second-order term leaves a bias of a small fraction of that.
    const Real dx = 1.0, radius = 20.0;
    LevelSetShape level_set(std::make_shared<BallShape>("ball", Vecd::Zero(), radius), dx);
    std::mt19937_64 random(5);
    std::uniform_real_distribution<Real> unit(-1.0, 1.0);
    Real bias = 0.0, worst = 0.0;
    const int samples = 20000;
    for (int n = 0; n < samples; ++n)
    {
        const Vecd direction = Vecd(unit(random), unit(random), unit(random)).normalized();
        const Real exact = -0.5 * dx + 0.5 * dx * unit(random); // the surface layer
        const Real error = level_set.signedDistance((radius + exact) * direction) - exact;
        bias += error;
        worst = std::max(worst, std::abs(error));
    }
    EXPECT_LE(std::abs(bias / samples), 0.001 * dx);
    EXPECT_LE(worst, 0.005 * dx);
}

TEST(LevelSet, MemoryGrowsWithSurfaceAreaNotVolume)
{
    const Real dx = 0.5;
    const LevelSetShape small(icosphere(8.0, 4), dx), large(icosphere(16.0, 4), dx);
    const double band_ratio = double(large.levelSet().numberOfBandBlocks()) / small.levelSet().numberOfBandBlocks();
    EXPECT_GT(band_ratio, 3.0); // area ratio 4, volume ratio 8
    EXPECT_LT(band_ratio, 5.0);
    EXPECT_LT(large.levelSet().numberOfBandBlocks(), large.levelSet().numberOfBlocks() / 2);
}

TEST(LevelSet, NormalsPointOutwardAtSharpEdgesAndCorners)
{
    const Real dx = 0.1;
    LevelSetShape brick(TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(1.0, 1.0, 1.0), 1), dx);
    std::mt19937_64 random(5);
    std::uniform_real_distribution<Real> offset(-0.3, 0.3);
    int checked = 0;
    for (int n = 0; n < 3000; ++n)
    {
        // Points near the 12 edges and 8 corners, inside and outside.
        Vecd p(offset(random), offset(random), offset(random));
        const int axis = n % 3;
        for (int d = 0; d < 3; ++d)
            if (d != axis || n % 4 == 0)
                p[d] += (random() % 2 ? 1.0 : -1.0);
        const Vecd normal = brick.normal(p);
        // The outward direction at a corner region is a positive combination of the face normals
        // whose faces the point is near: the normal must agree in sign on every such axis.
        for (int d = 0; d < 3; ++d)
            if (std::abs(p[d]) > 1.0 + 0.5 * dx)
            {
                EXPECT_GT(normal[d] * p[d], 0.0) << p.transpose() << " normal " << normal.transpose();
                ++checked;
            }
        EXPECT_GT(normal.dot(p), 0.0) << p.transpose(); // convex and centred: outward means away from 0
        EXPECT_NEAR(normal.norm(), 1.0, 1e-9) << p.transpose();
    }
    EXPECT_GT(checked, 500);
}

TEST(LevelSet, ResolvesBothSidesOfAPlateThinnerThanTwoDx)
{
    // A plate 1.25 dx thick: its phi = -dx/2 surfaces lie 0.125 dx either side of the middle,
    // inside the level-set cells that the middle runs through.
    const Real dx = 0.1, half_thickness = 0.0625;
    LevelSetShape plate(TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(1.0, 1.0, half_thickness), 1), dx, 2);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<Real> across(-0.5, 0.5), depth(0.005, half_thickness - 0.002);
    for (int n = 0; n < 2000; ++n)
    {
        const Real side = n % 2 ? 1.0 : -1.0;
        const Real distance_to_surface = depth(random);
        const Vecd p(across(random), across(random), side * (half_thickness - distance_to_surface));
        Real phi;
        Vecd normal;
        plate.levelSet().probe(p, phi, normal);
        EXPECT_NEAR(phi, -distance_to_surface, 0.02 * dx) << p.transpose();
        EXPECT_GT(normal.z() * side, 0.99) << p.transpose() << " normal " << normal.transpose();
    }
}

TEST(LevelSet, ResolvesBothSidesOfAPlateWhoseFacesLieOnNodes)
{
    // The level-set nodes start a whole number of spacings below the box, so the faces of an
    // axis-aligned plate pass through nodes. There the shape's normal is the face's, not the
    // direction to the nearest point, which is noise: without it the nodes beside the middle of
    // the plate went unflagged and phi was blurred across it.
    const Real dx = 0.1, half_thickness = 0.075;
    LevelSetShape plate(TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(1.0, 1.0, half_thickness), 1), dx, 1);
    Vecd normal;
    EXPECT_NEAR(plate.exactShape().signedDistanceAndNormalWithin(Vecd(0.3, 0.2, -half_thickness), dx, normal), 0.0, 1e-12);
    EXPECT_NEAR(normal.z(), -1.0, 1e-12);
    for (Real depth = 0.005; depth < half_thickness; depth += 0.01)
        for (Real side : {-1.0, 1.0})
        {
            Real phi;
            plate.levelSet().probe(Vecd(0.011, 0.03, side * (half_thickness - depth)), phi, normal);
            EXPECT_NEAR(phi, -depth, 0.02 * dx) << "depth " << depth << " side " << side;
            EXPECT_GT(normal.z() * side, 0.99) << "depth " << depth << " side " << side;
        }
}

TEST(SurfaceMeshFile, ReadsObjThroughSimbodyAndRejectsUnknownFormats)
{
    const std::string path = std::string(BODYFIT_TEST_DATA_DIR) + "/cube.obj";
    {
        std::ofstream obj(path);
        obj << "# unit cube, quads\n";
        for (int v = 0; v < 8; ++v)
            obj << "v " << (v & 1) << " " << ((v >> 1) & 1) << " " << ((v >> 2) & 1) << "\n";
        // Outward-facing quads (1-based vertex numbers).
        obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    }
    auto cube = TriangleMeshShape::fromFile(path, Vec3d(1.0, 0.0, 0.0), 2.0);
    EXPECT_EQ(cube->numberOfTriangles(), 12u);
    EXPECT_TRUE(cube->repairReport().isClosed());
    EXPECT_NEAR(cube->enclosedVolume(), 8.0, 1e-12);
    EXPECT_TRUE(cube->contains(Vecd(2.0, 1.0, 1.0)));
    EXPECT_FALSE(cube->contains(Vecd(0.5, 1.0, 1.0)));
    EXPECT_NEAR(cube->signedDistance(Vecd(2.0, 1.0, 1.0)), -1.0, 1e-12);
    EXPECT_THROW(TriangleMeshShape::fromFile(std::string(BODYFIT_TEST_DATA_DIR) + "/mesh.step"), InputError);
    EXPECT_THROW(TriangleMeshShape::fromFile(std::string(BODYFIT_TEST_DATA_DIR) + "/missing.obj"), InputError);
}

TEST(ThinFeatures, WallsThinnerThanDxAreFoundWhereTheyAre)
{
    // A plate 0.3 thick beside a block 2 thick: only the plate is thinner than dx = 0.5.
    auto plate = std::make_shared<TriangleMeshShape>("plate and block", [] {
        SurfaceMesh mesh = TriangleMeshShape::brick(Vec3d(0.0, 0.0, 0.0), Vec3d(2.0, 2.0, 0.15), 2)->surface();
        const SurfaceMesh block = TriangleMeshShape::brick(Vec3d(10.0, 0.0, 0.0), Vec3d(1.0, 1.0, 1.0), 2)->surface();
        const int offset = static_cast<int>(mesh.vertices.size());
        mesh.vertices.insert(mesh.vertices.end(), block.vertices.begin(), block.vertices.end());
        for (auto tri : block.triangles)
            mesh.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
        return mesh;
    }());
    const auto regions = findThinRegions(*plate, 0.5, 2.0);
    ASSERT_FALSE(regions.empty());
    for (const auto &region : regions)
    {
        EXPECT_NEAR(region.min_thickness, 0.3, 1e-9);
        EXPECT_LT(region.box.upper.x(), 2.0 + 1e-9); // all on the plate, none on the block
    }
    EXPECT_NE(thinRegionWarning(regions, 0.5).find("thinner than dx = 0.5"), std::string::npos);
    EXPECT_TRUE(findThinRegions(*plate, 0.25, 2.0).empty());
    EXPECT_EQ(thinRegionWarning({}, 0.5), "");
}

TEST(TriangleTree, RayHitsTheFirstTriangleAlongIt)
{
    auto brick = TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(1.0, 2.0, 3.0), 1);
    const TriangleTree &tree = brick->surfaceTree();
    EXPECT_NEAR(tree.rayHitDistance(Vec3d(0.2, 0.1, 0.0), Vec3d(0, 0, 1), 10.0), 3.0, 1e-12);
    EXPECT_NEAR(tree.rayHitDistance(Vec3d(0.2, 0.1, 0.0), Vec3d(-1, 0, 0), 10.0), 1.2, 1e-12);
    EXPECT_NEAR(tree.rayHitDistance(Vec3d(5.0, 0.1, 0.0), Vec3d(-1, 0, 0), 10.0), 4.0, 1e-12);
    EXPECT_EQ(tree.rayHitDistance(Vec3d(5.0, 0.1, 0.0), Vec3d(1, 0, 0), 10.0), 10.0);
    EXPECT_EQ(tree.rayHitDistance(Vec3d(0.2, 0.1, 0.0), Vec3d(0, 0, 1), 2.0), 2.0);
}

TEST(SurfaceMeshFile, ReadsVtp)
{
    const std::string path = std::string(BODYFIT_TEST_DATA_DIR) + "/cube.vtp";
    {
        std::ofstream vtp(path);
        vtp << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
               "<PolyData>\n<Piece NumberOfPoints=\"8\" NumberOfPolys=\"6\">\n<Points>\n"
               "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (int v = 0; v < 8; ++v)
            vtp << (v & 1) << " " << ((v >> 1) & 1) << " " << ((v >> 2) & 1) << "\n";
        vtp << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n"
               "0 2 3 1 4 5 7 6 0 1 5 4 2 6 7 3 0 4 6 2 1 3 7 5\n</DataArray>\n"
               "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n4 8 12 16 20 24\n</DataArray>\n"
               "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    }
    auto cube = TriangleMeshShape::fromFile(path);
    EXPECT_EQ(cube->numberOfTriangles(), 12u);
    EXPECT_NEAR(cube->enclosedVolume(), 1.0, 1e-12);
    EXPECT_TRUE(cube->contains(Vecd(0.5, 0.5, 0.5)));
    EXPECT_NEAR(cube->signedDistance(Vecd(0.5, 0.5, 0.5)), -0.5, 1e-12);
}

namespace
{
/** The message readSurfaceMesh throws for a VTP file of the given text ("" if none). */
std::string vtpError(const std::string &name, const std::string &text)
{
    const std::string path = std::string(BODYFIT_TEST_DATA_DIR) + "/" + name + ".vtp";
    {
        std::ofstream vtp(path, std::ios::binary);
        vtp << text;
    }
    try
    {
        readSurfaceMesh(path);
    }
    catch (const InputError &error)
    {
        return error.what();
    }
    return "";
}

/** A one-triangle piece with the given points, connectivity and offsets. */
std::string trianglePiece(const std::string &points, const std::string &connectivity, const std::string &offsets,
                          const std::string &format = "ascii")
{
    return "<Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\"><Points><DataArray type=\"Float64\" "
           "NumberOfComponents=\"3\" format=\"" + format + "\">" + points +
           "</DataArray></Points><Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">" +
           connectivity + "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" + offsets +
           "</DataArray></Polys></Piece>";
}
} // namespace

TEST(SurfaceMeshFile, ReadsEveryPieceOfAVtpFile)
{
    const std::string path = std::string(BODYFIT_TEST_DATA_DIR) + "/two_pieces.vtp";
    {
        std::ofstream vtp(path);
        vtp << "<?xml version=\"1.0\"?>\n<!-- two triangles --><VTKFile type='PolyData'><PolyData>"
            << trianglePiece("0 0 0 1 0 0 0 1 0", "0 1 2", "3") << trianglePiece("0 0 1 1 0 1 0 1 1", "0 1 2", "3")
            << "</PolyData></VTKFile>";
    }
    const SurfaceMesh mesh = readSurfaceMesh(path);
    ASSERT_EQ(mesh.vertices.size(), 6u);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.triangles[1], (std::array<int, 3>{3, 4, 5})); // the second piece's indices follow the first's
    EXPECT_EQ(mesh.vertices[5], Vec3d(0, 1, 1));
}

TEST(SurfaceMeshFile, DamagedVtpFilesAreRefusedNamingTheProblem)
{
    const std::string head = "<VTKFile type=\"PolyData\"><PolyData>", tail = "</PolyData></VTKFile>";
    const auto piece = [](const std::string &points, const std::string &connectivity, const std::string &offsets) {
        return trianglePiece(points, connectivity, offsets);
    };
    const std::string good = piece("0 0 0 1 0 0 0 1 0", "0 1 2", "3");
    EXPECT_EQ(vtpError("good", head + good + tail), "");
    EXPECT_NE(vtpError("cut", head + "<Piece NumberOfPoints=\"3\"").find("never closes"), std::string::npos);
    EXPECT_NE(vtpError("binary", head + trianglePiece("AAAA", "0 1 2", "3", "binary") + tail).find("ASCII"),
              std::string::npos);
    EXPECT_NE(vtpError("corner", head + piece("0 0 0 1 0 0 0 1 0", "0 1 7", "3") + tail).find("corner 7"),
              std::string::npos);
    EXPECT_NE(vtpError("offsets", head + piece("0 0 0 1 0 0 0 1 0", "0 1 2", "9") + tail).find("offsets"),
              std::string::npos);
    EXPECT_NE(vtpError("nan", head + piece("0 0 0 nan 0 0 0 1 0", "0 1 2", "3") + tail).find("NaN"), std::string::npos);
    EXPECT_NE(vtpError("count", head + piece("0 0 0 1 0 0", "0 1 2", "3") + tail).find("NumberOfPoints"),
              std::string::npos);
    EXPECT_NE(vtpError("mismatch", head + good + "</Points>" + tail).find("matches no open element"), std::string::npos);
    EXPECT_NE(vtpError("quote", head + "<Piece NumberOfPoints=\"3>" + tail).find("never closes"), std::string::npos);
    EXPECT_NE(vtpError("nul", head + std::string(1, '\0') + good + tail).find("NUL"), std::string::npos);
    EXPECT_NE(vtpError("image", "<VTKFile type=\"ImageData\"></VTKFile>").find("not PolyData"), std::string::npos);
}

TEST(LevelSet, IsInsideAPlateThinnerThanItsCellsWhoseNodesAreAllOutside)
{
    // A plate 0.3 level-set spacings thick, its lower face on a layer of nodes: every node
    // around its inside is on or outside the surface, and interpolation says phi >= 0 across
    // the whole plate. The largest of the corners' planes is right there as well; choosing
    // interpolation wherever it said outside made phi jump from -0.15 spacings to 0.
    const Real dx = 0.1, spacing = 0.5 * dx, half_thickness = 0.15 * spacing;
    LevelSetShape plate(TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(1.0, 1.0, half_thickness), 1), dx, 2);
    ASSERT_NEAR(plate.levelSet().spacing(), spacing, 1e-12);
    Real previous = 0.0;
    for (int n = 1; n < 30; ++n)
    {
        const Real height = 2.0 * half_thickness * n / 30.0; // above the lower face
        const Real expected = -std::min(height, 2.0 * half_thickness - height);
        const Real phi = plate.levelSet().probeSignedDistance(Vecd(0.013, 0.021, height - half_thickness));
        EXPECT_NEAR(phi, expected, 0.02 * spacing) << "height " << height;
        EXPECT_LT(phi, 0.0) << "height " << height;
        if (n > 1)
            EXPECT_LE(std::abs(phi - previous), 1.01 * 2.0 * half_thickness / 30.0) << "height " << height;
        previous = phi;
    }
}

TEST(LevelSet, FindsTheOppositeWallOfAThinPart)
{
    const Real dx = 0.25;
    LevelSetShape plate(TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(3.0, 3.0, 0.5), 2), dx, 2); // 1 thick
    const Vecd up(0.0, 0.0, 1.0);
    // From 0.2 below the top face the bottom face is 0.8 away; beyond reach, max_distance.
    EXPECT_NEAR(plate.levelSet().distanceToOppositeSurface(Vecd(0.3, 0.1, 0.3), up, 2.0), 0.8, 0.5 * dx / 2);
    EXPECT_EQ(plate.levelSet().distanceToOppositeSurface(Vecd(0.3, 0.1, 0.3), up, 0.5), 0.5);
    LevelSetShape thick(TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(3.0, 3.0, 3.0), 2), dx);
    EXPECT_EQ(thick.levelSet().distanceToOppositeSurface(Vecd(0.3, 0.1, 2.8), up, 1.0), 1.0);
}

namespace
{
/** A cube of half size 1 turned about two axes, so that its edges and corners cross the cells. */
std::shared_ptr<TriangleMeshShape> turnedCube()
{
    SurfaceMesh mesh = TriangleMeshShape::brick(Vec3d::Zero(), Vec3d(1.0, 1.0, 1.0), 1)->surface();
    const Eigen::Matrix3d turn =
        (Eigen::AngleAxisd(0.5, Vec3d::UnitZ()) * Eigen::AngleAxisd(0.3, Vec3d::UnitX())).toRotationMatrix();
    for (Vec3d &v : mesh.vertices)
        v = turn * v;
    return std::make_shared<TriangleMeshShape>("turned cube", mesh);
}

/** The largest |phi - exact| at points within [-0.75 dx, 0.5 dx] of the surface. */
Real worstErrorInTheSurfaceLayer(const LevelSetShape &level_set, const Shape &exact, Real dx)
{
    std::mt19937_64 random(3);
    std::uniform_real_distribution<Real> coordinate(-1.8, 1.8);
    Real worst = 0.0;
    for (int n = 0, found = 0; found < 20000 && n < 2000000; ++n)
    {
        const Vecd p(coordinate(random), coordinate(random), coordinate(random));
        const Real d = exact.signedDistance(p);
        if (d < -0.75 * dx || d > 0.5 * dx)
            continue;
        ++found;
        worst = std::max(worst, std::abs(level_set.signedDistance(p) - d));
    }
    return worst;
}
} // namespace

TEST(LevelSet, IsExactAtSharpEdgesAndCornersWhereBoundingLooks)
{
    // Across a sharp edge phi has a kink that no quadratic model follows: interpolated there it
    // errs by a good part of a cell. Where the model fails the exact distance takes over; where
    // it fades (h |phi_dd| from 1/8 to 1/4) interpolation's error h^2 |phi_dd| / 8 is at most h/32
    // along each bent axis, h/16 where two bend (beside a corner), and the blend takes part off.
    const Real dx = 0.1;
    const auto cube = turnedCube();
    const LevelSetShape interpolated(cube, dx, 1, 4.0, 0.0);
    const LevelSetShape sharp(cube, dx);
    EXPECT_GT(worstErrorInTheSurfaceLayer(interpolated, *cube, dx), 0.1 * dx); // what is fixed
    EXPECT_LT(worstErrorInTheSurfaceLayer(sharp, *cube, dx), dx / 16.0);
}

TEST(LevelSet, ExactDistancesNearSharpFeaturesLeaveASmoothSphereAlone)
{
    // A sphere at R/20 bends phi by h/R = 1/20 per cell, well within the quadratic model: the
    // level set answers as it did without exact distances, bit for bit.
    const Real radius = 10.0, dx = 0.5;
    const auto sphere = icosphere(radius, 5);
    const LevelSetShape plain(sphere, dx, 1, 4.0, 0.0), with_exact(sphere, dx);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<Real> unit(-1.0, 1.0);
    for (int n = 0; n < 5000; ++n)
    {
        const Vecd direction = Vecd(unit(random), unit(random), unit(random)).normalized();
        const Vecd p = (radius + 2.0 * dx * unit(random)) * direction;
        ASSERT_EQ(with_exact.signedDistance(p), plain.signedDistance(p)) << p.transpose();
    }
}
