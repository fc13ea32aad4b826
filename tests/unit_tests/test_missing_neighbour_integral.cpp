// The missing neighbours' kernel-gradient integral that relaxation adds near the surface, against
// a brute-force integral over the outside of a brick: at a face, an edge, a corner and inside
// plates under two dx thick, with the flat wall's analytic term alone as the contrast; and across
// a strut-like beam turned 45 degrees to the level-set nodes.
#include "kernel_plane_integral.h"
#include "level_set_shape.h"
#include "triangle_mesh_shape.h"
#include "missing_neighbour_integral.h"
#include "wendland_c2_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace bodyfit;

namespace
{
/** sum over the points y outside (not inside(y)) of grad_x W(x - y) dV, on a grid of spacing q. */
template <class Inside>
Vecd outsideIntegral(const WendlandC2Kernel &kernel, const Vecd &x, Real q, const Inside &inside)
{
    const Real cutoff = kernel.cutoffRadius();
    const int reach = static_cast<int>(std::ceil(cutoff / q));
    Vecd sum = Vecd::Zero();
    for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j)
            for (int k = -reach; k <= reach; ++k)
            {
                const Vecd offset = Vecd(i, j, k) * q;
                const Real r = offset.norm();
                if (r == 0.0 || r >= cutoff || inside(Vecd(x + offset)))
                    continue;
                sum -= (kernel.dW(r) / r) * q * q * q * offset;
            }
    return sum;
}

/** The same over the outside of the box |y| <= half_size, on a grid of dx / 24. */
Vecd outsideIntegral(const WendlandC2Kernel &kernel, const Vecd &x, const Vecd &half_size, Real dx)
{
    return outsideIntegral(kernel, x, dx / 24.0,
                           [&](const Vecd &y) { return (y.array().abs() <= half_size.array()).all(); });
}

/** A beam along z, half_size across, turned by `angle` about z: a stent strut between two slots. */
std::shared_ptr<TriangleMeshShape> turnedBeam(const Vec3d &half_size, Real angle)
{
    SurfaceMesh mesh = TriangleMeshShape::brick(Vec3d::Zero(), half_size, 1)->surface();
    const Real c = std::cos(angle), s = std::sin(angle);
    for (Vec3d &v : mesh.vertices)
        v = Vec3d(c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]);
    return std::make_shared<TriangleMeshShape>("turned beam", mesh);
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
    LevelSet::Stencil stencil; // phi as the relaxation's wall term takes it: interpolated, with the stencil
    shape.levelSet().probe(x, phi, normal, &stencil);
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
    // At a level-set spacing of dx/2, as thin parts have it, the integral is within 11 % of a
    // wall's full push F(0), with a quarter of the flat wall's error on average (the convex edge
    // and the corner, 10 and 11 %, were 7 % before the inside of an edge counted as a middle;
    // the beam below is what that bought); at dx (refinement 1), coarse for edges and sub-2dx
    // plates, within 14 %, with 60 % of it.
    for (int refinement : {1, 2})
    {
        Real flat_sum = 0.0, corrected_sum = 0.0;
        for (const Case &c : cases)
        {
            const WallTerms t = wallTerms(c.half_size, c.x, dx, refinement);
            const Real flat_error = (t.flat - t.reference).norm(), corrected_error = (t.corrected - t.reference).norm();
            flat_sum += flat_error;
            corrected_sum += corrected_error;
            EXPECT_LT(corrected_error, (refinement == 2 ? 0.11 : 0.14) * f0)
                << c.where << ", level-set refinement " << refinement << ": reference " << t.reference.transpose()
                << ", computed " << t.corrected.transpose() << ", flat wall " << t.flat.transpose();
        }
        EXPECT_LT(corrected_sum, (refinement == 2 ? 0.25 : 0.6) * flat_sum) << "level-set refinement " << refinement;
    }
}

// A beam 3 x 3.25 dx across, turned 45 degrees, on level-set nodes at dx/2: the Palmaz-Schatz
// stent's struts at the coarse resolution. Inside, phi is the largest of the four faces' planes,
// which interpolation across the bisectors of the edges overestimated by up to 0.28 dx (on the
// axis, -1.22 dx for -1.5), and the integral was off by up to 7.5 % of F(0), 3.5 % on average
// over these points (now 5.0 and 2.4 %).
TEST(MissingNeighbourIntegral, FollowsTheInsideOfABeamTurnedToTheNodes)
{
    const Real dx = 0.1, angle = 0.25 * M_PI;
    const Real hu = 1.5 * dx, hv = 1.625 * dx;
    const WendlandC2Kernel kernel(WendlandC2Kernel::default_h_ratio * dx);
    LevelSetShape shape(turnedBeam(Vec3d(hu, hv, 10.0 * dx), angle), dx, 2);
    const MissingNeighbourIntegral integral(shape.levelSet(), kernel, dx);
    const Real f0 = kernelIntegralOverPlane(kernel, 0.0);
    const Real c = std::cos(angle), s = std::sin(angle);
    Real largest_phi_error = 0.0, largest_error = 0.0, error_sum = 0.0;
    int points = 0;
    // The points at least dx/2 inside, where particles sit, on a grid of dx/4 across.
    for (Real u = -hu + 0.5 * dx; u <= hu - 0.5 * dx + 1e-9; u += 0.25 * dx)
        for (Real v = -hv + 0.5 * dx; v <= hv - 0.5 * dx + 1e-9; v += 0.25 * dx)
        {
            const Vecd x(c * u - s * v, s * u + c * v, 0.37 * dx);
            const Vecd reference = outsideIntegral(kernel, x, dx / 16.0, [&](const Vecd &y) {
                return std::abs(c * y[0] + s * y[1]) <= hu && std::abs(-s * y[0] + c * y[1]) <= hv;
            });
            const Real exact_phi = std::max(std::abs(u) - hu, std::abs(v) - hv);
            largest_phi_error = std::max(largest_phi_error, std::abs(shape.levelSet().probeSignedDistance(x) - exact_phi));
            const Real error = (integral.at(x) - reference).norm() / f0;
            largest_error = std::max(largest_error, error);
            error_sum += error;
            ++points;
        }
    ASSERT_EQ(points, 9 * 10);
    EXPECT_LT(largest_phi_error, 0.01 * dx);
    EXPECT_LT(largest_error, 0.06);
    EXPECT_LT(error_sum / points, 0.03);
}
