// The missing neighbours' kernel-gradient integral that relaxation adds near the surface, against
// a brute-force integral over the outside of a brick: at a face, an edge, a corner and inside
// plates under two dx thick, with the flat wall's analytic term alone as the contrast.
#include "kernel_plane_integral.h"
#include "level_set_shape.h"
#include "triangle_mesh_shape.h"
#include "missing_neighbour_integral.h"
#include "wendland_c2_kernel.h"

#include <gtest/gtest.h>

using namespace bodyfit;

namespace
{
/** sum over the outside of the box |y| <= half_size of grad_x W(x - y) dV, on a grid of dx / 24. */
Vecd outsideIntegral(const WendlandC2Kernel &kernel, const Vecd &x, const Vecd &half_size, Real dx)
{
    const Real q = dx / 24.0, cutoff = kernel.cutoffRadius();
    const int reach = static_cast<int>(std::ceil(cutoff / q));
    Vecd sum = Vecd::Zero();
    for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j)
            for (int k = -reach; k <= reach; ++k)
            {
                const Vecd offset = Vecd(i, j, k) * q;
                const Real r = offset.norm();
                const Vecd y = x + offset;
                if (r == 0.0 || r >= cutoff || (y.array().abs() <= half_size.array()).all())
                    continue;
                sum -= (kernel.dW(r) / r) * q * q * q * offset;
            }
    return sum;
}

struct WallTerms
{
    Vecd flat, corrected, reference;
};

WallTerms wallTerms(const Vecd &half_size, const Vecd &x, Real dx, int refinement)
{
    const WendlandC2Kernel kernel(WendlandC2Kernel::default_h_ratio * dx);
    LevelSetShape shape(TriangleMeshShape::brick(Vec3d::Zero(), half_size, 1), dx, refinement);
    const MissingNeighbourIntegral integral(shape.levelSet(), kernel, dx);
    Real phi;
    Vecd normal;
    shape.levelSet().probe(x, phi, normal);
    WallTerms terms;
    terms.flat = kernelIntegralOverPlane(kernel, phi) * normal;
    terms.corrected = integral.at(x);
    terms.reference = outsideIntegral(kernel, x, half_size, dx);
    return terms;
}
} // namespace

TEST(MissingNeighbourIntegral, IsThePlaneIntegralOnAFlatFace)
{
    const Real dx = 0.1;
    const WallTerms face = wallTerms(Vecd(1.0, 1.0, 1.0), Vecd(0.013, -0.021, 1.0 - 0.043), dx, 2);
    const Real f0 = kernelIntegralOverPlane(WendlandC2Kernel(1.05 * dx), 0.0);
    EXPECT_LT((face.corrected - face.flat).norm(), 1e-5 * f0);
    EXPECT_LT((face.corrected - face.reference).norm(), 0.01 * f0);
}

TEST(MissingNeighbourIntegral, MatchesTheOutsideIntegralAtEdgesCornersAndInThinPlates)
{
    const Real dx = 0.1;
    const Real f0 = kernelIntegralOverPlane(WendlandC2Kernel(1.05 * dx), 0.0);
    struct Case
    {
        const char *where;
        Vecd half_size, x;
    };
    const Case cases[] = {
        {"convex edge", Vecd(1.0, 1.0, 1.0), Vecd(1.0 - 0.032, 1.0 - 0.061, 0.004)},
        {"convex edge, on its bisector", Vecd(1.0, 1.0, 1.0), Vecd(1.0 - 0.05, 1.0 - 0.05, -0.011)},
        {"corner", Vecd(1.0, 1.0, 1.0), Vecd(1.0 - 0.05, 1.0 - 0.045, 1.0 - 0.07)},
        {"plate 2 dx thick, half dx deep", Vecd(1.0, 1.0, 0.104), Vecd(0.017, 0.0, 0.054)},
        {"plate 2 dx thick, near the middle", Vecd(1.0, 1.0, 0.104), Vecd(0.0, 0.021, -0.008)},
        {"plate 1.5 dx thick", Vecd(1.0, 1.0, 0.075), Vecd(0.011, 0.03, 0.03)},
        {"plate 1.5 dx thick, near the middle", Vecd(1.0, 1.0, 0.075), Vecd(0.011, 0.03, 0.01)},
    };
    // At a level-set spacing of dx/2, as thin parts have it, the integral is within 7 % of a
    // wall's full push F(0), with a third of the flat wall's error on average; at dx (refinement
    // 1), coarse for edges and sub-2dx plates, within 14 %, with 60 % of it.
    for (int refinement : {1, 2})
    {
        Real flat_sum = 0.0, corrected_sum = 0.0;
        for (const Case &c : cases)
        {
            const WallTerms t = wallTerms(c.half_size, c.x, dx, refinement);
            const Real flat_error = (t.flat - t.reference).norm(), corrected_error = (t.corrected - t.reference).norm();
            flat_sum += flat_error;
            corrected_sum += corrected_error;
            EXPECT_LT(corrected_error, (refinement == 2 ? 0.07 : 0.14) * f0)
                << c.where << ", level-set refinement " << refinement << ": reference " << t.reference.transpose()
                << ", computed " << t.corrected.transpose() << ", flat wall " << t.flat.transpose();
        }
        EXPECT_LT(corrected_sum, (refinement == 2 ? 0.33 : 0.6) * flat_sum) << "level-set refinement " << refinement;
    }
}
