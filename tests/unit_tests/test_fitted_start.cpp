// fitOrReload: a multi-body fitted start made once, kept in a folder with the key of what made it,
// and read back by the runs after; remade when the key differs, refused when a file was changed.
#include "ball_shape.h"
#include "body_output.h"
#include "box_shape.h"
#include "composite_shape.h"
#include "fitted_start.h"
#include "lattice_generator.h"
#include "particle_output.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace bodyfit;
using bodyfit_test::inputErrorText;

namespace
{
/** A ball of water in a round cavity of a block, both with their lattice particles. */
struct BallInBlock
{
    static constexpr Real dx = 0.1;
    SPHSystem system{BoundingBox(Vecd::Constant(-0.5), Vecd::Constant(1.5)), dx};
    FluidBody water{system, "Water", std::make_shared<LevelSetShape>(std::make_shared<BallShape>("ball", centre(), 0.35), dx), 1.3};
    SolidBody block{system, "Block", blockShape(), 1.3};

    BallInBlock()
    {
        generateLatticeParticles(water);
        generateLatticeParticles(block);
    }
    static Vecd centre() { return Vecd::Constant(0.5); }
    static std::shared_ptr<LevelSetShape> blockShape()
    {
        auto shape = std::make_shared<CompositeShape>("block");
        shape->add(std::make_shared<BoxShape>("box", Vecd::Constant(-0.1), Vecd::Constant(1.1)));
        shape->subtract(std::make_shared<BallShape>("cavity", centre(), 0.35));
        return std::make_shared<LevelSetShape>(shape, dx);
    }
    std::vector<SPHBody *> bodies() { return {&water, &block}; }
};

std::string folderFor(const std::string &name)
{
    const std::string folder = std::string(BODYFIT_TEST_DATA_DIR) + "/fitted_start_" + name;
    std::filesystem::remove_all(folder);
    return folder;
}

FittingSettings fewSteps()
{
    FittingSettings fitting;
    fitting.relax_steps = 20;
    return fitting;
}
} // namespace

TEST(FittedStart, IsMadeOnceAndReadBackBitForBitWithTheSameVariables)
{
    const std::string folder = folderFor("reuse");
    BallInBlock made, read;
    ASSERT_TRUE(fitOrReload(made.bodies(), folder, fewSteps(), "ball in block"));
    ASSERT_FALSE(fitOrReload(read.bodies(), folder, fewSteps(), "ball in block"));
    for (const auto &[a, b] : {std::pair<SPHBody *, SPHBody *>{&made.water, &read.water}, {&made.block, &read.block}})
    {
        EXPECT_EQ(a->particles().positions(), b->particles().positions()) << a->name();
        // A body that made the files holds what one that read them holds: restarts depend on it.
        EXPECT_EQ(a->particles().realVariableNames(), b->particles().realVariableNames()) << a->name();
        EXPECT_EQ(a->particles().vectorVariableNames(), b->particles().vectorVariableNames()) << a->name();
    }
    // Relaxed: no longer the lattice, which has every water particle on a cell centre.
    BallInBlock lattice;
    EXPECT_NE(made.water.particles().positions(), lattice.water.particles().positions());
}

TEST(FittedStart, IsRemadeWhenAnythingThatMadeItDiffers)
{
    const std::string folder = folderFor("key");
    BallInBlock first;
    ASSERT_TRUE(fitOrReload(first.bodies(), folder, fewSteps(), "ball in block"));
    FittingSettings more = fewSteps();
    more.relax_steps = 21;
    FittingSettings other_seed = fewSteps();
    other_seed.seed = 2;
    FittingSettings again = fewSteps();
    again.regenerate = true;
    for (const auto &[fitting, set_up] : {std::pair<FittingSettings, std::string>{more, "ball in block"},
                                          {other_seed, "ball in block"}, {fewSteps(), "another set-up"}, {again, "another set-up"}})
    {
        BallInBlock next;
        EXPECT_TRUE(fitOrReload(next.bodies(), folder, fitting, set_up)) << set_up;
    }
    // A missing file is remade too.
    std::filesystem::remove(folder + "/Block.reload");
    BallInBlock last;
    EXPECT_TRUE(fitOrReload(last.bodies(), folder, fewSteps(), "ball in block"));
}

TEST(FittedStart, RefusesAFileWithOtherParticlesNamingRegenerate)
{
    const std::string folder = folderFor("changed");
    BallInBlock made;
    ASSERT_TRUE(fitOrReload(made.bodies(), folder, fewSteps(), "ball in block"));
    // Half the water's particles, written as a valid reload file.
    BaseParticles half;
    half.resize(made.water.particles().size() / 2);
    std::copy_n(made.water.particles().positions().begin(), half.size(), half.positions().begin());
    std::fill(half.volumes().begin(), half.volumes().end(), std::pow(BallInBlock::dx, Dimensions));
    writeReloadFile(folder + "/Water.reload", half, reloadIdentityOf(made.water));
    BallInBlock read;
    const std::string message = inputErrorText([&] { fitOrReload(read.bodies(), folder, fewSteps(), "ball in block"); });
    EXPECT_NE(message.find("Water.reload"), std::string::npos) << message;
    EXPECT_NE(message.find("--regenerate"), std::string::npos) << message;
    // Doubled volumes likewise.
    half.resize(made.water.particles().size());
    std::copy(made.water.particles().positions().begin(), made.water.particles().positions().end(), half.positions().begin());
    std::fill(half.volumes().begin(), half.volumes().end(), 2.0 * std::pow(BallInBlock::dx, Dimensions));
    writeReloadFile(folder + "/Water.reload", half, reloadIdentityOf(made.water));
    BallInBlock doubled;
    EXPECT_NE(inputErrorText([&] { fitOrReload(doubled.bodies(), folder, fewSteps(), "ball in block"); }).find("volume"),
              std::string::npos);
}

TEST(FittedStart, RefusesNonsenseSettingsAndABodyWithoutShape)
{
    BallInBlock set_up;
    FittingSettings negative = fewSteps();
    negative.relax_steps = -1;
    EXPECT_NE(inputErrorText([&] { fitOrReload(set_up.bodies(), folderFor("bad"), negative, ""); }).find(">= 0"), std::string::npos);
    FittingSettings wild = fewSteps();
    wild.perturbation = 3.0;
    EXPECT_NE(inputErrorText([&] { fitOrReload(set_up.bodies(), folderFor("bad"), wild, ""); }).find("perturbation"),
              std::string::npos);
    SolidBody shapeless(set_up.system, "Shapeless");
    EXPECT_NE(inputErrorText([&] { fitOrReload({&set_up.water, &shapeless}, folderFor("bad"), fewSteps(), ""); }).find("no shape"),
              std::string::npos);
}
