// Restart files: a run continued from a restart ends in the same state bit for bit as the run
// that went straight through, and a file of another system is refused with a message saying why.
#include "box_shape.h"
#include "inner_relation.h"
#include "lattice_generator.h"
#include "level_set_shape.h"
#include "particle_dynamics.h"
#include "restart_file.h"
#include "sph_body.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace bodyfit;

#ifndef BODYFIT_TEST_DATA_DIR // the 2-D unit-test program, which runs in its build folder
#define BODYFIT_TEST_DATA_DIR "unit_test_data"
#endif

namespace
{
std::string restartTestPath(const std::string &name)
{
    const std::string folder = std::string(BODYFIT_TEST_DATA_DIR) + "/restart_" + std::to_string(Dimensions) + "d";
    std::filesystem::create_directories(folder);
    return folder + "/" + name;
}

std::string restartErrorText(const std::function<void()> &f)
{
    try
    {
        f();
    }
    catch (const InputError &error)
    {
        return error.what();
    }
    return "";
}

// A block that falls under gravity and pushes its particles apart with the kernel gradient: a
// stand-in for fluid dynamics that moves particles between cells and sums over neighbours in the
// list's order, which is what a restart must reproduce.
class RepelAndFall : public LocalDynamics
{
  public:
    RepelAndFall(SPHBody &body, InnerRelation &inner)
        : LocalDynamics(body), inner_(inner), velocity_(particles_.getVariable<Vecd>("Velocity")),
          force_(particles_.getVariable<Vecd>("Force")), positions_(particles_.positions()) {}
    void interaction(std::size_t i, Real)
    {
        Vecd force = Vecd::Zero();
        force[Dimensions - 1] = -9.81;
        inner_.forEachNeighbor(i, [&](std::size_t, const Vecd &r_ij, Real distance) {
            force -= 50.0 * body_.kernel().dW(distance) * r_ij / (distance + 1e-12);
        });
        force_[i] = force;
    }
    void update(std::size_t i, Real dt)
    {
        velocity_[i] += force_[i] * dt;
        // A floor at 0 that reverses the fall, so particles keep moving between cells.
        positions_[i] += velocity_[i] * dt;
        if (positions_[i][Dimensions - 1] < 0.0)
        {
            positions_[i][Dimensions - 1] = -positions_[i][Dimensions - 1];
            velocity_[i][Dimensions - 1] = -velocity_[i][Dimensions - 1];
        }
    }

  private:
    InnerRelation &inner_;
    ParticleVariable<Vecd> &velocity_, &force_, &positions_;
};

struct FallingBlock
{
    explicit FallingBlock(Real dx, const std::string &wall_name = "wall")
        : system(BoundingBox(Vecd::Constant(-1.0), Vecd::Constant(1.0)), dx),
          block(system, "block", std::make_shared<LevelSetShape>(
                                     std::make_shared<BoxShape>("block", Vecd::Constant(0.1), Vecd::Constant(0.5)), dx)),
          wall(system, wall_name)
    {
        generateLatticeParticles(block);
        block.particles().registerVariable<Vecd>("Velocity", Vecd::Zero());
        block.particles().registerVariable<Vecd>("Force", Vecd::Zero());
        block.particles().registerVariable<int>("Tag", 7);
        block.particles().registerVariable<Matd>("Stress", Matd::Identity());
        wall.particles().resize(3);
        for (std::size_t k = 0; k < 3; ++k)
            wall.particles().positions()[k] = Vecd::Constant(-0.5 + 0.1 * k);
    }
    void run(int steps)
    {
        InnerRelation inner(block);
        InteractionWithUpdate<RepelAndFall> step(block, inner);
        for (int k = 0; k < steps; ++k)
        {
            step.exec(2e-3);
            inner.update();
            if (steps_done % 7 == 3)
                block.sortParticlesByCell(); // indices change mid-run, as a fluid case sorts them
            ++steps_done;
        }
    }
    SPHSystem system;
    SolidBody block;
    SolidBody wall;
    std::int64_t steps_done = 0;
};

template <typename T>
bool sameBytes(const ParticleVariable<T> &a, const ParticleVariable<T> &b)
{
    // Empty variables have no data pointer, which memcmp must not be given.
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
} // namespace

TEST(RestartFile, ARunContinuedFromHalfwayEndsInTheSameStateBitForBit)
{
    const Real dx = 0.05;
    const int steps = 60;
    FallingBlock straight(dx);
    straight.run(steps);

    const std::string path = restartTestPath("halfway.restart");
    {
        FallingBlock first_half(dx);
        first_half.run(steps / 2);
        RestartState state;
        state.time = 2e-3 * first_half.steps_done;
        state.counters = {{"steps", first_half.steps_done}};
        state.values = {{"dt", 2e-3}};
        writeRestartFile(path, first_half.system, state);
    }
    FallingBlock resumed(dx);
    resumed.run(3); // whatever it held before is replaced
    const RestartState state = readRestartFile(path, resumed.system);
    EXPECT_EQ(state.counter("steps"), steps / 2);
    EXPECT_EQ(state.value("dt"), 2e-3);
    EXPECT_EQ(state.time, 2e-3 * (steps / 2));
    resumed.steps_done = state.counter("steps");
    resumed.run(steps - steps / 2);

    const BaseParticles &a = straight.block.particles(), &b = resumed.block.particles();
    ASSERT_EQ(a.size(), b.size());
    for (const auto &name : a.variableNames<Vecd>())
        EXPECT_TRUE(sameBytes(a.getVariable<Vecd>(name), b.getVariable<Vecd>(name))) << name;
    for (const auto &name : a.variableNames<Real>())
        EXPECT_TRUE(sameBytes(a.getVariable<Real>(name), b.getVariable<Real>(name))) << name;
    for (const auto &name : a.variableNames<int>())
        EXPECT_TRUE(sameBytes(a.getVariable<int>(name), b.getVariable<int>(name))) << name;
    EXPECT_TRUE(sameBytes(a.getVariable<Matd>("Stress"), b.getVariable<Matd>("Stress")));
    // The run moved: the comparison is not of two untouched lattices.
    FallingBlock untouched(dx);
    EXPECT_FALSE(sameBytes(untouched.block.particles().positions(), b.positions()));
}

TEST(RestartFile, RefusesAFileOfAnotherSystemSayingWhy)
{
    const Real dx = 0.05;
    const std::string path = restartTestPath("system.restart");
    FallingBlock original(dx);
    writeRestartFile(path, original.system, RestartState{});

    FallingBlock renamed(dx, "floor");
    const auto before = renamed.block.particles().positions();
    EXPECT_NE(restartErrorText([&] { readRestartFile(path, renamed.system); }).find("'wall', but this system's is the solid body 'floor'"),
              std::string::npos);
    EXPECT_TRUE(sameBytes(before, renamed.block.particles().positions())); // left unchanged

    FallingBlock finer(0.04);
    EXPECT_NE(restartErrorText([&] { readRestartFile(path, finer.system); }).find("particle spacing"), std::string::npos);

    FallingBlock more_variables(dx);
    more_variables.block.particles().registerVariable<Real>("Pressure");
    EXPECT_NE(restartErrorText([&] { readRestartFile(path, more_variables.system); }).find("lacks the Real variable 'Pressure'"),
              std::string::npos);

    std::filesystem::resize_file(path, std::filesystem::file_size(path) - 5);
    FallingBlock same(dx);
    EXPECT_NE(restartErrorText([&] { readRestartFile(path, same.system); }).find("truncated"), std::string::npos);
    std::ofstream(path, std::ios::trunc) << "not a restart file";
    EXPECT_NE(restartErrorText([&] { readRestartFile(path, same.system); }).find("not a bodyfit restart file"),
              std::string::npos);
    EXPECT_NE(restartErrorText([&] { readRestartFile(restartTestPath("missing.restart"), same.system); }).find("does not exist"),
              std::string::npos);
}
