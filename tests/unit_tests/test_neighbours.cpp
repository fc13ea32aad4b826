#include "cell_linked_list.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <random>
#include <set>

using namespace bodyfit;

TEST(CellLinkedList, FindsExactlyTheBruteForcePairs)
{
    std::mt19937_64 random(42);
    std::uniform_real_distribution<Real> coordinate(-1.0, 3.0);
    std::vector<Vecd> positions(3000);
    for (Vecd &p : positions)
        p = Vecd(coordinate(random), coordinate(random), 0.5 * coordinate(random));
    positions[7] = Vecd(10.0, -5.0, 0.0); // outside the box: goes to a boundary cell, still found
    positions[8] = positions[7] + Vecd(0.1, 0.0, 0.0);

    const Real cutoff = 0.37;
    CellLinkedList cells(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(3.0)), cutoff);
    cells.build(positions);

    std::set<std::pair<std::size_t, std::size_t>> found, expected;
    for (std::size_t i = 0; i < positions.size(); ++i)
    {
        cells.forEachNeighbor(positions[i], i, [&](std::size_t j, const Vecd &displacement, Real distance) {
            EXPECT_NEAR((positions[i] - positions[j] - displacement).norm(), 0.0, 1e-14);
            EXPECT_NEAR(distance, displacement.norm(), 1e-14);
            found.insert({i, j});
        });
        for (std::size_t j = 0; j < positions.size(); ++j)
            if (j != i && (positions[i] - positions[j]).norm() < cutoff)
                expected.insert({i, j});
    }
    EXPECT_GT(expected.size(), 1000u);
    EXPECT_EQ(found, expected);
    EXPECT_TRUE(found.count({7, 8}));
}

TEST(CellLinkedList, RejectsNonFinitePositions)
{
    CellLinkedList cells(BoundingBox(Vecd::Zero(), Vecd::Ones()), 0.1);
    std::vector<Vecd> positions{Vecd(0.5, 0.5, 0.5), Vecd(std::nan(""), 0.0, 0.0)};
    EXPECT_THROW(cells.build(positions), std::runtime_error);
}
