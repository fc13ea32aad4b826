// A body of parts far apart holds the particles of its parts, not of the box around them: the
// memory check counts the lattice cells of each part's box. The level set's block index does cover
// the whole box, and says so when that does not fit; its estimate before the build matches it.
#include "ball_shape.h"
#include "bodyfit_error.h"
#include "composite_shape.h"
#include "level_set_shape.h"
#include "memory_estimate.h"
#include "missing_neighbour_integral.h"
#include "triangle_mesh_shape.h"

#include <gtest/gtest.h>

using namespace bodyfit;

namespace
{
/** Two unit cubes, one at the origin and one `apart` away along the diagonal, in one mesh. */
std::shared_ptr<TriangleMeshShape> twoCubes(Real apart)
{
    SurfaceMesh mesh = TriangleMeshShape::brick(Vec3d::Zero(), Vec3d::Constant(0.5), 1)->surface();
    const SurfaceMesh one = mesh;
    const int offset = static_cast<int>(mesh.vertices.size());
    for (const Vec3d &v : one.vertices)
        mesh.vertices.push_back(v + Vec3d::Constant(apart));
    for (const auto &tri : one.triangles)
        mesh.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
    return std::make_shared<TriangleMeshShape>("two cubes", mesh);
}
} // namespace

TEST(PartMemoryEstimate, PartsFarApartCountTheirOwnLatticeCells)
{
    const auto cubes = twoCubes(1000.0);
    const std::vector<BoundingBox> parts = cubes->partBoxes();
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_NEAR((parts[0].size() - Vecd::Constant(1.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((parts[1].lower - Vecd::Constant(999.5)).norm(), 0.0, 1e-9);
    // At dx = 0.05 each cube spans 20 cells (21 lattice lines) a side.
    const Real dx = 0.05;
    EXPECT_DOUBLE_EQ(latticeCellsInBoxes(parts, dx), 2.0 * 21 * 21 * 21);
    // The box around both holds 2e4^3 cells: at 256 bytes each, beyond any machine.
    EXPECT_GT(latticeCellsInBox(cubes->boundingBox(), dx), 8.0e12);
    EXPECT_THROW(requireMemoryForParticles(cubes->boundingBox(), dx, "two cubes"), InputError);
    EXPECT_NO_THROW(requireMemoryForParticles(parts, dx, "two cubes"));
    // Seen through a composite or a level set the parts stay apart.
    CompositeShape both("both");
    both.add(cubes);
    EXPECT_EQ(both.partBoxes().size(), 2u);
}

TEST(PartMemoryEstimate, TheLevelSetsBlockIndexOverTheWholeBoxIsNamedWhenItDoesNotFit)
{
    // Block index: a flag per 4^3 nodes over the whole box, (1e6 / (4 * 0.05))^3 ~ 1.3e17 blocks.
    const auto cubes = twoCubes(1.0e6);
    try
    {
        LevelSetShape level_set(cubes, 0.05);
        FAIL() << "a level set of 1e17 blocks was built";
    }
    catch (const InputError &error)
    {
        const std::string message = error.what();
        EXPECT_NE(message.find("block index"), std::string::npos) << message;
        EXPECT_NE(message.find("whole bounding box"), std::string::npos) << message;
    }
}

TEST(PartMemoryEstimate, LevelSetEstimateMatchesTheLevelSetBuilt)
{
    // The estimate the bodyfit command checks memory with, before anything is built, against the
    // level set and missing-neighbour integral of a ball 20 dx in radius. The estimates count
    // the blocks of a shell around the surface: off by the blocks' quantisation, and by the
    // curvature of a shell 3/4 of the radius thick (its volume is 5 % over area times thickness).
    const Real radius = 1.0, dx = 0.05, band = LevelSetShape::default_band_in_dx * dx;
    auto ball = std::make_shared<BallShape>("ball", Vecd::Zero(), radius);
    const LevelSet level_set(*ball, dx, band);
    const WendlandC2Kernel kernel(WendlandC2Kernel::default_h_ratio * dx);
    const MissingNeighbourIntegral integral(level_set, kernel, dx);
    const Real area = 4.0 * M_PI * radius * radius;
    const BoundingBox box = ball->boundingBox();
    const double band_blocks = LevelSet::estimatedBandBlocks(box, area, dx, band);
    EXPECT_NEAR(band_blocks / level_set.numberOfBandBlocks(), 1.0, 0.15);
    EXPECT_NEAR(LevelSet::estimatedMemoryBytes(box, area, dx, band) / level_set.memoryBytes(), 1.0, 0.15);
    EXPECT_NEAR(MissingNeighbourIntegral::estimatedMemoryBytes(band_blocks, area, dx, kernel.cutoffRadius()) /
                    integral.memoryBytes(),
                1.0, 0.15);
}
