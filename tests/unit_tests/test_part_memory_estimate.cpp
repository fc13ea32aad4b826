// A body of parts far apart holds the particles of its parts, not of the box around them: the
// memory check counts the lattice cells of each part's box. The level set's block index does cover
// the whole box, and says so when that does not fit.
#include "bodyfit_error.h"
#include "composite_shape.h"
#include "level_set_shape.h"
#include "memory_estimate.h"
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
