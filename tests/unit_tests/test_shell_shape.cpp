// ShellShape: the layer of a given thickness around a shape (a tank's walls around the space it
// holds), against a box whose distances are known exactly.
#include "box_shape.h"
#include "shell_shape.h"
#include "bodyfit_error.h"

#include <gtest/gtest.h>

using namespace bodyfit;

TEST(ShellShape, IsTheLayerAroundTheShape)
{
    const auto inner = std::make_shared<BoxShape>("Space", Vecd(0.0, 0.0, 0.0), Vecd(1.0, 2.0, 3.0));
    const ShellShape walls("Walls", inner, 0.1);
    EXPECT_TRUE(walls.contains(Vecd(1.05, 1.0, 1.0)));
    EXPECT_TRUE(walls.contains(Vecd(0.5, -0.09, 1.0)));
    EXPECT_FALSE(walls.contains(Vecd(0.5, 1.0, 1.0)));  // inside the space
    EXPECT_FALSE(walls.contains(Vecd(1.2, 1.0, 1.0)));  // beyond the wall
    EXPECT_FALSE(walls.contains(Vecd(1.08, 2.08, 1.0))); // beyond the rounded edge: 0.113 from it
    // max(-d, d - t): the middle of the wall, its faces, a point in the space, one beyond.
    EXPECT_NEAR(walls.signedDistance(Vecd(1.05, 1.0, 1.0)), -0.05, 1e-12);
    EXPECT_NEAR(walls.signedDistance(Vecd(0.7, 1.0, 1.0)), 0.3, 1e-12);
    EXPECT_NEAR(walls.signedDistance(Vecd(1.3, 1.0, 1.0)), 0.2, 1e-12);
    Vecd normal;
    walls.signedDistanceAndNormalWithin(Vecd(1.02, 1.0, 1.0), 1.0, normal);
    EXPECT_NEAR((normal - Vecd(-1.0, 0.0, 0.0)).norm(), 0.0, 1e-12); // into the space: the wall's face there
    walls.signedDistanceAndNormalWithin(Vecd(1.08, 1.0, 1.0), 1.0, normal);
    EXPECT_NEAR((normal - Vecd(1.0, 0.0, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((walls.boundingBox().upper - Vecd(1.1, 2.1, 3.1)).norm(), 0.0, 1e-12);
    EXPECT_THROW(ShellShape("Bad", inner, 0.0), InputError);
}
