#include "kernel_plane_integral.h"
#include "wendland_c2_kernel.h"

#include <gtest/gtest.h>
#include <cmath>

using namespace bodyfit;

TEST(WendlandC2Kernel, IntegratesToOneOverItsSupport)
{
    const WendlandC2Kernel kernel(1.05 * 0.3);
    // Radial Simpson rule: integral of W over 3-D space = 4 pi integral W r^2 dr.
    const int n = 2000;
    const Real width = kernel.cutoffRadius() / n;
    Real sum = 0.0;
    for (int k = 0; k <= n; ++k)
    {
        const Real r = k * width;
        sum += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * kernel.W(r) * r * r;
    }
    EXPECT_NEAR(4.0 * M_PI * sum * width / 3.0, 1.0, 1e-10);
}

TEST(WendlandC2Kernel, LatticeSumIsCloseToOne)
{
    // The discrete sum over a lattice of spacing dx approximates the integral too.
    const Real dx = 1.0;
    const WendlandC2Kernel kernel(1.05 * dx);
    Real sum = 0.0;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
            for (int k = -3; k <= 3; ++k)
                sum += kernel.W(dx * std::sqrt(Real(i * i + j * j + k * k))) * dx * dx * dx;
    // With h = 1.05 dx the lattice over-counts by about 3 %, a known trait of short kernels.
    EXPECT_NEAR(sum, 1.0, 0.03);
}

TEST(WendlandC2Kernel, GradientMatchesFiniteDifferences)
{
    const WendlandC2Kernel kernel(1.05);
    for (Real r : {0.05, 0.3, 0.77, 1.0, 1.5, 1.9, 2.05})
    {
        const Real step = 1e-6;
        const Real finite_difference = (kernel.W(r + step) - kernel.W(r - step)) / (2.0 * step);
        EXPECT_NEAR(kernel.dW(r), finite_difference, 1e-7) << "at r = " << r;
        EXPECT_LT(kernel.dW(r), 0.0);
    }
}

TEST(WendlandC2Kernel, VanishesAtTheCutoff)
{
    const WendlandC2Kernel kernel(0.5);
    EXPECT_DOUBLE_EQ(kernel.cutoffRadius(), 1.0);
    EXPECT_EQ(kernel.W(1.0), 0.0);
    EXPECT_EQ(kernel.dW(1.0), 0.0);
    EXPECT_EQ(kernel.W(1.5), 0.0);
    EXPECT_EQ(kernel.dW(0.0), 0.0);
    EXPECT_NEAR(kernel.W(0.0), 21.0 / (16.0 * M_PI * 0.125), 1e-12);
}

TEST(KernelPlaneIntegral, IsTheDerivativeOfTheMassBeyondAPlane)
{
    // F(s) = mass of W beyond a plane at distance s; -dF/ds must equal the integral over the plane.
    const WendlandC2Kernel kernel(1.05);
    auto massBeyond = [&](Real s) {
        const int n = 400;
        Real sum = 0.0; // integrate the plane integral from s to the cut-off
        const Real width = (kernel.cutoffRadius() - s) / n;
        for (int k = 0; k <= n; ++k)
            sum += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * kernelIntegralOverPlane(kernel, s + k * width);
        return sum * width / 3.0;
    };
    EXPECT_NEAR(massBeyond(0.0), 0.5, 1e-6); // half the kernel lies beyond a plane through its centre
    const Real s = 0.6, step = 1e-4;
    EXPECT_NEAR(-(massBeyond(s + step) - massBeyond(s - step)) / (2 * step), kernelIntegralOverPlane(kernel, s), 1e-5);
}
