#include "bodyfit_error.h"
#include "cell_linked_list.h"
#include "verlet_list.h"

#include <gtest/gtest.h>
#include <random>
#include <set>
#include <stdexcept>

using namespace bodyfit;

namespace
{
std::set<std::pair<std::size_t, std::size_t>> bruteForcePairs(const std::vector<Vecd> &positions, Real cutoff)
{
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < positions.size(); ++i)
        for (std::size_t j = 0; j < positions.size(); ++j)
            if (j != i && (positions[i] - positions[j]).squaredNorm() < cutoff * cutoff)
                pairs.insert({i, j});
    return pairs;
}

std::set<std::pair<std::size_t, std::size_t>> listPairs(const VerletList &list, const std::vector<Vecd> &positions)
{
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < positions.size(); ++i)
        list.forEachNeighbor(i, [&](std::size_t j, const Vecd &displacement, Real distance) {
            EXPECT_EQ(displacement, positions[i] - positions[j]); // current positions of both
            EXPECT_EQ(distance, displacement.norm());
            pairs.insert({i, j});
        });
    return pairs;
}
} // namespace

// Particles moved by up to half the skin after the build: the list still gives exactly the pairs
// within the cut-off at the new positions; moved by more, it asks to be rebuilt.
TEST(VerletList, FindsTheCurrentPairsUntilSomeParticleMovedHalfTheSkin)
{
    std::mt19937_64 random(3);
    std::uniform_real_distribution<Real> coordinate(0.0, 2.0), unit(-1.0, 1.0);
    std::vector<Vecd> positions(2000);
    for (Vecd &p : positions)
        p = Vecd(coordinate(random), coordinate(random), 0.5 * coordinate(random));
    const Real cutoff = 0.3, skin = 0.1;
    CellLinkedList cells(BoundingBox(Vecd::Zero(), Vecd::Constant(2.0)), cutoff, skin);
    cells.build(positions);
    VerletList list(cutoff, skin);
    EXPECT_TRUE(list.needsRebuild(positions));
    // Cells sized for the cut-off alone do not reach the skin's candidates.
    CellLinkedList short_cells(BoundingBox(Vecd::Zero(), Vecd::Constant(2.0)), cutoff);
    short_cells.build(positions);
    EXPECT_THROW(list.build(short_cells, positions), std::logic_error);
    list.build(cells, positions);
    EXPECT_FALSE(list.needsRebuild(positions));
    EXPECT_EQ(listPairs(list, positions), bruteForcePairs(positions, cutoff));

    for (Vecd &p : positions) // each by at most 0.49 skin
        p += 0.49 * skin * Vecd(unit(random), unit(random), unit(random)).normalized();
    EXPECT_FALSE(list.needsRebuild(positions));
    const auto pairs = bruteForcePairs(positions, cutoff);
    EXPECT_GT(pairs.size(), 10000u);
    EXPECT_EQ(listPairs(list, positions), pairs);

    positions[5] += Vecd(0.02 * skin, 0.0, 0.0) + 0.5 * skin * Vecd::UnitY();
    EXPECT_TRUE(list.needsRebuild(positions));
    positions.pop_back();
    positions[5] -= 0.5 * skin * Vecd::UnitY();
    EXPECT_TRUE(list.needsRebuild(positions)); // another count: not the particles of the build
}

// The candidates come in the cell list's order whatever the thread count, so sums over them are
// reproducible; the cell search that builds them visits every cell a pair can lie in,
// including the boundary cells that hold points beyond the box.
TEST(VerletList, BuildIsTheCellSearchWithinCutoffPlusSkin)
{
    std::mt19937_64 random(11);
    std::uniform_real_distribution<Real> coordinate(-0.5, 1.5);
    std::vector<Vecd> positions(1500);
    for (Vecd &p : positions)
        p = Vecd(coordinate(random), coordinate(random), coordinate(random));
    const Real cutoff = 0.2, skin = 0.07;
    CellLinkedList cells(BoundingBox(Vecd::Zero(), Vecd::Ones()), cutoff, skin);
    cells.build(positions);
    VerletList list(cutoff, skin);
    list.build(cells, positions);
    const Real radius = cutoff + skin;
    for (std::size_t i = 0; i < positions.size(); ++i)
    {
        std::vector<std::size_t> expected;
        cells.forEachParticleNear(positions[i], radius, [&](std::size_t j) {
            if (j != i && (positions[i] - positions[j]).squaredNorm() < radius * radius)
                expected.push_back(j);
        });
        std::set<std::size_t> brute;
        for (std::size_t j = 0; j < positions.size(); ++j)
            if (j != i && (positions[i] - positions[j]).squaredNorm() < radius * radius)
                brute.insert(j);
        EXPECT_EQ(std::set<std::size_t>(expected.begin(), expected.end()), brute) << "particle " << i;
        std::vector<std::size_t> within_cutoff, listed;
        for (std::size_t j : expected)
            if ((positions[i] - positions[j]).squaredNorm() < cutoff * cutoff)
                within_cutoff.push_back(j);
        list.forEachNeighbor(i, [&](std::size_t j, const Vecd &, Real) { listed.push_back(j); });
        EXPECT_EQ(listed, within_cutoff) << "particle " << i;
    }
}

TEST(VerletList, RejectsABadCutoffOrSkin)
{
    EXPECT_THROW(VerletList(0.0, 0.1), InputError);
    EXPECT_THROW(VerletList(1.0, -0.1), InputError);
    EXPECT_THROW(VerletList(1.0, std::nan("")), InputError);
}
