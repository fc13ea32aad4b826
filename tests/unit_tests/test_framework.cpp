// The multi-body framework: bodies in a system, typed particle variables, the cell-linked list
// over the domain, contact relations, body parts and the executors.
#include "body_part.h"
#include "box_shape.h"
#include "contact_relation.h"
#include "inner_relation.h"
#include "lattice_generator.h"
#include "particle_dynamics.h"
#include "particle_sorting.h"
#include "relaxation_diagnostics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

using namespace bodyfit;

namespace
{
std::string inputErrorOf(const std::function<void()> &f)
{
    try
    {
        f();
    }
    catch (const InputError &error)
    {
        return error.what();
    }
    return "(no InputError)";
}

std::shared_ptr<LevelSetShape> boxBody(const Vecd &lower, const Vecd &upper, Real dx)
{
    return std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("box", lower, upper), dx);
}

/** Every pair closer than the cut-off, by brute force. */
std::size_t bruteForcePairs(const std::vector<Vecd> &a, const std::vector<Vecd> &b, Real cutoff)
{
    std::size_t pairs = 0;
    for (const Vecd &p : a)
        for (const Vecd &q : b)
            pairs += (p - q).norm() < cutoff;
    return pairs;
}
} // namespace

TEST(Framework, SystemKnowsItsBodiesAndTheirRoles)
{
    SPHSystem system(BoundingBox(Vecd::Constant(-2.0), Vecd::Constant(2.0)), 0.25);
    FluidBody water(system, "water", boxBody(Vecd::Constant(-1.0), Vecd::Constant(0.0), 0.25));
    {
        SolidBody wall(system, "wall");
        ASSERT_EQ(system.bodies().size(), 2u);
        EXPECT_EQ(system.bodies()[1], &wall);
        EXPECT_EQ(wall.role(), BodyRole::Solid);
        EXPECT_FALSE(wall.hasShape());
        EXPECT_NE(inputErrorOf([&] { wall.shape(); }).find("has no shape"), std::string::npos);
    }
    ASSERT_EQ(system.bodies().size(), 1u);
    EXPECT_EQ(system.bodies()[0]->role(), BodyRole::Fluid);
    EXPECT_NE(inputErrorOf([&] { water.material<Material>(); }).find("has none"), std::string::npos);
    water.setMaterial(std::make_shared<Material>("water", 1000.0));
    EXPECT_EQ(water.material<Material>().referenceDensity(), 1000.0);
    EXPECT_NE(inputErrorOf([] { Material("air", -1.0); }).find("density"), std::string::npos);
}

TEST(Framework, ParticleVariablesOfEveryTypeFollowReordering)
{
    BaseParticles particles;
    particles.setOwnerName("body 'test'");
    particles.resize(3);
    auto &tag = particles.registerVariable<int>("Tag", 0);
    auto &pressure = particles.registerVariable<Real>("Pressure", 0.0);
    auto &stress = particles.registerVariable<Matd>("Stress", Matd::Zero());
    for (int i = 0; i < 3; ++i)
    {
        tag[i] = 10 + i;
        pressure[i] = 0.5 * i;
        stress[i] = Matd::Identity() * i;
        particles.positions()[i] = Vecd::Constant(i);
    }
    particles.reorder({2, 0});
    ASSERT_EQ(particles.size(), 2u);
    EXPECT_EQ(tag[0], 12);
    EXPECT_EQ(tag[1], 10);
    EXPECT_EQ(pressure[0], 1.0);
    EXPECT_EQ(stress[0](0, 0), 2.0);
    EXPECT_EQ(particles.positions()[1], Vecd::Zero());
    EXPECT_EQ(particles.variableNames<int>(), std::vector<std::string>{"Tag"});

    const std::string missing = inputErrorOf([&] { particles.getVariable<Vecd>("Velocity", "PressureRelaxation"); });
    EXPECT_NE(missing.find("PressureRelaxation needs the Vecd particle variable 'Velocity' of body 'test'"),
              std::string::npos)
        << missing;
    EXPECT_NE(inputErrorOf([&] { particles.registerVariable<Vecd>("Pressure"); }).find("another type"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { particles.addOutputVariable("Density"); }).find("'Density'"), std::string::npos);
    EXPECT_TRUE(particles.isOutput("Tag")); // no choice made: everything is written
    particles.addOutputVariable("Pressure");
    EXPECT_TRUE(particles.isOutput("Pressure"));
    EXPECT_FALSE(particles.isOutput("Tag"));
}

namespace
{
/** A lattice block of spacing 0.1 in a domain twice its size, its cell list with a skin of 0.2 dx. */
struct BlockWithSkin
{
    static constexpr Real dx = 0.1, skin = 0.2 * dx;
    SPHSystem system{BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), dx};
    SPHBody body{system, "block", boxBody(Vecd::Constant(-0.5), Vecd::Constant(0.5), dx)};
    BlockWithSkin()
    {
        generateLatticeParticles(body);
        body.setNeighbourSkin(skin);
    }
};
} // namespace

TEST(Framework, NeighboursAreFoundFromCurrentPositionsWithinTheSkin)
{
    BlockWithSkin block;
    SPHBody &body = block.body;
    const Real skin = block.skin;
    InnerRelation inner(body);
    auto &positions = body.particles().positions();
    // Move every particle by less than the skin: the list is not rebuilt, yet every pair the loop
    // gives has the current distance, and no pair within the cut-off is missed.
    for (std::size_t i = 0; i < positions.size(); ++i)
        positions[i][0] += 0.9 * skin * std::sin(3.0 * i);
    EXPECT_FALSE(body.cellLinkedList().needsRebuild());
    const Real cutoff = body.kernel().cutoffRadius();
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < positions.size(); ++i)
        inner.forEachNeighbor(i, [&](std::size_t j, const Vecd &displacement, Real distance) {
            EXPECT_EQ(displacement, positions[i] - positions[j]);
            EXPECT_DOUBLE_EQ(distance, (positions[i] - positions[j]).norm());
            ++pairs;
        });
    EXPECT_EQ(pairs, bruteForcePairs(positions, positions, cutoff) - positions.size());
    positions[7][1] += 1.1 * skin;
    EXPECT_TRUE(body.cellLinkedList().needsRebuild());
}

TEST(Framework, APairListGivesTheCellSearchsPairsAndFollowsSortingAndRemoval)
{
    BlockWithSkin block;
    SPHBody &body = block.body;
    const Real skin = block.skin;
    body.keepPairList();
    InnerRelation inner(body);
    ASSERT_NE(body.pairList(), nullptr);
    auto &positions = body.particles().positions();
    const Real cutoff = body.kernel().cutoffRadius();
    const auto pairsOf = [&](bool from_pair_list) {
        std::set<std::pair<std::size_t, std::size_t>> pairs;
        for (std::size_t i = 0; i < positions.size(); ++i)
        {
            const auto add = [&](std::size_t j, const Vecd &displacement, Real distance) {
                EXPECT_EQ(displacement, positions[i] - positions[j]);
                EXPECT_DOUBLE_EQ(distance, displacement.norm());
                pairs.insert({i, j});
            };
            if (from_pair_list)
                inner.forEachNeighbor(i, add);
            else
                body.cellLinkedList().forEachNeighbor(positions[i], i, add);
        }
        return pairs;
    };
    // Within half the skin (each particle of a pair may move towards the other) the list holds
    // every pair now within the cut-off, at its current distance.
    for (std::size_t i = 0; i < positions.size(); ++i)
        positions[i][i % Dimensions] += 0.45 * skin * std::sin(3.0 * i);
    EXPECT_FALSE(body.neighboursNeedRebuild());
    EXPECT_GT(body.neighbourMoveAllowance(), 0.0);
    EXPECT_EQ(pairsOf(true), pairsOf(false));
    EXPECT_EQ(pairsOf(true).size(), bruteForcePairs(positions, positions, cutoff) - positions.size());
    positions[7][1] += 0.6 * skin;
    EXPECT_TRUE(body.neighboursNeedRebuild());
    EXPECT_LT(body.neighbourMoveAllowance(), 0.0);
    // Sorting and the removal of a particle that left the domain change indices: the list follows.
    body.sortParticlesByCell();
    EXPECT_FALSE(body.neighboursNeedRebuild());
    EXPECT_EQ(pairsOf(true), pairsOf(false));
    positions[11][0] = 5.0;
    inner.update();
    EXPECT_EQ(body.particlesLost(), 1u);
    EXPECT_EQ(pairsOf(true), pairsOf(false));
}

TEST(Framework, ParticleLeavingTheDomainIsRemovedAndCounted)
{
    const Real dx = 0.1;
    SPHSystem system(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), dx);
    SPHBody body(system, "block", boxBody(Vecd::Constant(-0.5), Vecd::Constant(0.5), dx));
    generateLatticeParticles(body);
    auto &tag = body.particles().registerVariable<int>("Tag", 0);
    for (std::size_t i = 0; i < tag.size(); ++i)
        tag[i] = static_cast<int>(i);
    const std::size_t n = body.particles().size();
    body.particles().positions()[3][0] = 2.0e10; // far beyond any cell index an int holds
    body.particles().positions()[5][1] = -1.0 - 1e-9;
    InnerRelation inner(body);
    EXPECT_EQ(body.particlesLost(), 2u);
    ASSERT_EQ(body.particles().size(), n - 2);
    EXPECT_EQ(tag[3], 4); // the rest keep their own values
    EXPECT_EQ(tag[4], 6);
    body.particles().positions()[0][2] = std::numeric_limits<Real>::quiet_NaN();
    EXPECT_THROW(inner.update(), std::runtime_error);
}

TEST(Framework, ContactNeighboursMatchBruteForce)
{
    const Real dx = 0.1;
    SPHSystem system(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), dx);
    Vecd wall_upper = Vecd::Constant(0.5);
    wall_upper[0] = -0.3;
    FluidBody water(system, "water", boxBody(Vecd::Constant(-0.3), Vecd::Constant(0.5), dx));
    SolidBody wall(system, "wall", boxBody(Vecd::Constant(-0.7), wall_upper, dx));
    generateLatticeParticles(water);
    generateLatticeParticles(wall);
    InnerRelation inner(water);
    ContactRelation contact(water, {&wall});
    ComplexRelation complex(inner, contact);
    std::size_t pairs = 0;
    Real kernel_sum = 0.0;
    for (std::size_t i = 0; i < water.particles().size(); ++i)
        complex.contact().forEachNeighbor(0, i, [&](std::size_t j, const Vecd &displacement, Real distance) {
            EXPECT_EQ(displacement, water.particles().positions()[i] - wall.particles().positions()[j]);
            kernel_sum += water.kernel().W(distance);
            ++pairs;
        });
    EXPECT_GT(pairs, 0u);
    EXPECT_EQ(pairs, bruteForcePairs(water.particles().positions(), wall.particles().positions(),
                                     water.kernel().cutoffRadius()));
    EXPECT_NE(inputErrorOf([&] { ContactRelation(water, {&water}); }).find("itself"), std::string::npos);
    SolidBody coarse(system, "coarse", nullptr, 2.0);
    EXPECT_NE(inputErrorOf([&] { ContactRelation(water, {&coarse}); }).find("smoothing lengths"), std::string::npos);
}

namespace
{
/** Adds 1 to a counter; runs on whatever particles its executor gives it. */
class CountVisits : public LocalDynamics
{
  public:
    template <class Region>
    explicit CountVisits(Region &region)
        : LocalDynamics(region), visits_(particles_.registerVariable<int>("Visits", 0)) {}
    void update(std::size_t i, Real) { ++visits_[i]; }

  private:
    ParticleVariable<int> &visits_;
};

/** value_i <- sum_j value_j W_ij V_j: the interaction must read the values of before the sweep. */
class SmoothValue : public LocalDynamics
{
  public:
    explicit SmoothValue(InnerRelation &inner)
        : LocalDynamics(inner.body()), inner_(inner), value_(particles_.getVariable<Real>("Value", "SmoothValue")),
          smoothed_(particles_.registerVariable<Real>("Smoothed", 0.0)) {}
    void interaction(std::size_t i, Real)
    {
        Real sum = 0.0;
        inner_.forEachNeighbor(i, [&](std::size_t j, const Vecd &, Real r) {
            sum += value_[j] * body_.kernel().W(r) * particles_.volumes()[j];
        });
        smoothed_[i] = sum;
    }
    void update(std::size_t i, Real) { value_[i] = smoothed_[i]; }

  private:
    InnerRelation &inner_;
    ParticleVariable<Real> &value_;
    ParticleVariable<Real> &smoothed_;
};
} // namespace

TEST(Framework, ExecutorsRunOnTheBodyOrOnlyOnAPart)
{
    const Real dx = 0.1;
    SPHSystem system(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), dx);
    SPHBody body(system, "block", boxBody(Vecd::Constant(-0.5), Vecd::Constant(0.5), dx));
    generateLatticeParticles(body);
    InnerRelation inner(body);
    const BoxShape region("corner", Vecd::Constant(-0.5), Vecd::Constant(-0.2));
    BodyPartByParticle part(body, "corner", region);
    EXPECT_EQ(part.particleIndices().size(), std::size_t(std::pow(3, Dimensions))); // centres at -0.45, -0.35, -0.25
    body.sortParticlesByCell();
    SimpleDynamics<CountVisits> count_part(part);
    count_part.exec();
    const auto &visits = body.particles().getVariable<int>("Visits");
    std::size_t visited = 0;
    for (std::size_t i = 0; i < visits.size(); ++i)
    {
        visited += visits[i];
        EXPECT_EQ(visits[i], region.contains(body.particles().positions()[i]) ? 1 : 0);
    }
    EXPECT_EQ(visited, part.particleIndices().size());

    // By cell: every particle inside the region is in the part; none farther than a cell away.
    BodyPartByCell cells(body, "corner cells", region);
    const auto &indices = cells.particleIndices();
    std::size_t inside = 0;
    for (std::size_t i : indices)
    {
        inside += region.contains(body.particles().positions()[i]);
        EXPECT_LT(region.signedDistance(body.particles().positions()[i]),
                  std::sqrt(Real(Dimensions)) * body.cellLinkedList().cellSize());
    }
    EXPECT_EQ(inside, visited);
    EXPECT_NE(inputErrorOf([&] { BodyPartByParticle(body, "none", BoxShape("far", Vecd::Constant(0.8), Vecd::Constant(0.9))); })
                  .find("holds no particle"),
              std::string::npos);
}

TEST(Framework, InteractionWithUpdateReadsTheValuesOfBeforeTheSweep)
{
    const Real dx = 0.1;
    SPHSystem system(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), dx);
    SPHBody body(system, "block", boxBody(Vecd::Constant(-0.5), Vecd::Constant(0.5), dx));
    generateLatticeParticles(body);
    auto &value = body.particles().registerVariable<Real>("Value", 0.0);
    const auto &positions = body.particles().positions();
    for (std::size_t i = 0; i < value.size(); ++i)
        value[i] = 1.0 + positions[i][0];
    const std::vector<Real> before = value;
    InnerRelation inner(body);
    InteractionWithUpdate<SmoothValue> smooth(inner);
    smooth.exec();
    const Real cutoff = body.kernel().cutoffRadius();
    for (std::size_t i = 0; i < value.size(); i += 37)
    {
        Real expected = 0.0;
        for (std::size_t j = 0; j < value.size(); ++j)
        {
            const Real r = (positions[i] - positions[j]).norm();
            if (j != i && r < cutoff)
                expected += before[j] * body.kernel().W(r) * body.particles().volumes()[j];
        }
        EXPECT_NEAR(value[i], expected, 1e-12);
    }
    EXPECT_NE(inputErrorOf([&] {
                  SPHBody bare(system, "bare");
                  InnerRelation bare_inner(bare);
                  SmoothValue needs_value(bare_inner);
              }).find("SmoothValue needs the Real particle variable 'Value'"),
              std::string::npos);
}

TEST(Framework, BoxShapeDistancesAndNormalsAreExact)
{
    const BoxShape box("box", Vecd::Constant(0.0), Vecd::Constant(2.0));
    Vecd normal;
    Vecd p = Vecd::Constant(1.0);
    p[0] = 0.25;
    EXPECT_DOUBLE_EQ(box.signedDistanceAndNormalWithin(p, 1.0, normal), -0.25);
    EXPECT_EQ(normal[0], -1.0);
    p = Vecd::Constant(3.0); // beyond the corner
    EXPECT_DOUBLE_EQ(box.signedDistanceAndNormalWithin(p, 1.0, normal), std::sqrt(Real(Dimensions)));
    EXPECT_NEAR(normal.norm(), 1.0, 1e-15);
    EXPECT_TRUE(box.contains(Vecd::Constant(2.0)));
    EXPECT_FALSE(box.contains(Vecd::Constant(2.0 + 1e-12)));
    EXPECT_NE(inputErrorOf([] { BoxShape("flat", Vecd::Zero(), Vecd::Zero()); }).find("lower < upper"),
              std::string::npos);
}

TEST(Framework, MortonSortKeepsTheParticlesAndOrdersTheirCells)
{
    EXPECT_EQ(mortonCode(Arrayi::Zero()), 0u);
    Arrayi unit = Arrayi::Zero();
    unit[0] = 1;
    EXPECT_EQ(mortonCode(unit), 1u);
    unit = Arrayi::Zero();
    unit[Dimensions - 1] = 1;
    EXPECT_EQ(mortonCode(unit), 1u << (Dimensions - 1));
    EXPECT_EQ(mortonCode(Arrayi::Constant(1)), (1u << Dimensions) - 1); // all low bits: the first block's last cell

    const Real dx = 0.1;
    SPHSystem system(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), dx);
    SPHBody body(system, "block", boxBody(Vecd::Constant(-0.5), Vecd::Constant(0.5), dx));
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, 7);
    auto &tag = body.particles().registerVariable<int>("Tag", 0);
    for (std::size_t i = 0; i < tag.size(); ++i)
        tag[i] = static_cast<int>(i);
    const std::vector<Vecd> before = body.particles().positions();
    sortParticlesAlongMortonCurve(body);
    const auto &positions = body.particles().positions();
    ASSERT_EQ(positions.size(), before.size());
    std::vector<char> seen(before.size(), 0);
    for (std::size_t k = 0; k < positions.size(); ++k)
    {
        EXPECT_EQ(positions[k], before[tag[k]]); // every variable moved together
        seen[tag[k]] = 1;
        if (k > 0)
            EXPECT_LE(mortonCode(body.cellLinkedList().cellOf(positions[k - 1])),
                      mortonCode(body.cellLinkedList().cellOf(positions[k])));
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), long(before.size()));
}

TEST(Framework, SpacingStatisticsCountOnlyParticlesWithANeighbour)
{
    const Real dx = 0.1;
    SPHSystem system(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), dx);
    SPHBody body(system, "block", boxBody(Vecd::Constant(-0.5), Vecd::Constant(0.5), dx));
    generateLatticeParticles(body);
    const std::size_t n = body.particles().size();
    body.particles().resize(n + 1); // one particle alone, far from the rest
    body.particles().positions()[n] = Vecd::Constant(0.9);
    body.particles().volumes()[n] = latticeCellVolume(dx);
    InnerRelation inner(body);
    const RelaxationDiagnostics d = measureRelaxation(inner, 0, 0.0);
    EXPECT_NEAR(d.spacing_mean, 1.0, 1e-9); // the lattice's, not lowered by the lone particle
    EXPECT_NEAR(d.spacing_relative_std, 0.0, 1e-6);
}
