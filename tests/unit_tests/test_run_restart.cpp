// A whole fluid run's restart (RunRestart): the stepper's time and counts and the recorded series
// come back exactly, and a file of another run, a changed file or a missing series is refused.
#include "dam_break_bodies.h"
#include "fluid_time_stepper.h"
#include "run_restart.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace bodyfit;

namespace
{
std::string runRestartPath(const std::string &name)
{
    const std::string folder = std::string(BODYFIT_TEST_DATA_DIR) + "/run_restart_" + std::to_string(Dimensions) + "d";
    std::filesystem::create_directories(folder);
    return folder + "/" + name;
}

/** A coarse dam break with its stepper, as a case builds it. */
struct SmallRun
{
    SmallRun() : bodies(DamBreakSetup(8, 2.0), 1), inner(bodies.water), walls(bodies.water, {&bodies.walls}), complex(inner, walls),
                 stepper(complex, options())
    {
    }
    static FluidTimeStepperOptions options()
    {
        FluidTimeStepperOptions o;
        o.gravity = -9.81 * Vecd::Unit(Dimensions - 1), o.reference_speed = 2.0 * std::sqrt(9.81 * 0.6);
        return o;
    }
    DamBreakBodies bodies;
    InnerRelation inner;
    ContactRelation walls;
    ComplexRelation complex;
    FluidTimeStepper stepper;
};

RunIdentity identity(double wave_height)
{
    RunIdentity id;
    id.add("case", "small_run").add("resolution", 8).add("wave_height", wave_height).add("ramp", false);
    return id;
}

std::string errorOf(const std::function<void()> &f)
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

const std::vector<std::string> columns = {"time", "front"};
} // namespace

TEST(RunRestart, GivesBackTheStepperAndTheSeriesExactly)
{
    const std::string path = runRestartPath("same.restart");
    SmallRun first;
    first.stepper.advanceTo(0.02);
    const RecordedSeries series{columns, {{0.0, 0.01, 0.02}, {0.1, 1.0 / 3.0, NAN}}};
    RunRestart(path, first.bodies.system, first.stepper, identity(0.2)).save(series);

    SmallRun resumed;
    RunRestart restart(path, resumed.bodies.system, resumed.stepper, identity(0.2));
    const RecordedSeries back = restart.resume(columns);
    EXPECT_EQ(resumed.stepper.time(), first.stepper.time());
    EXPECT_EQ(resumed.stepper.statistics().acoustic_steps, first.stepper.statistics().acoustic_steps);
    EXPECT_EQ(resumed.stepper.statistics().advection_steps, first.stepper.statistics().advection_steps);
    ASSERT_EQ(back.values.size(), 2u);
    EXPECT_EQ(back.values[0], series.values[0]);
    EXPECT_EQ(back.values[1][1], 1.0 / 3.0);
    EXPECT_TRUE(std::isnan(back.values[1][2]));
    EXPECT_EQ(resumed.bodies.water.particles().positions(), first.bodies.water.particles().positions());
}

TEST(RunRestart, RefusesAnotherRunNamingTheSettingThatDiffers)
{
    const std::string path = runRestartPath("other.restart");
    SmallRun first;
    RunRestart(path, first.bodies.system, first.stepper, identity(0.2)).save({columns, {{0.0}, {0.0}}});
    SmallRun other;
    const std::string message = errorOf([&] { RunRestart(path, other.bodies.system, other.stepper, identity(0.1)).resume(columns); });
    EXPECT_NE(message.find("its wave_height is 0.2, this run's 0.1"), std::string::npos) << message;
    RunIdentity more = identity(0.2);
    more.add("seed", 2);
    EXPECT_NE(errorOf([&] { RunRestart(path, other.bodies.system, other.stepper, more).resume(columns); }).find("does not say its seed"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { RunRestart(path, other.bodies.system, other.stepper, identity(0.2)).resume({"time", "angle"}); })
                  .find("no series 'angle'"),
              std::string::npos);
}

TEST(RunRestart, RefusesAFileChangedAfterItWasWritten)
{
    const std::string path = runRestartPath("flipped.restart");
    SmallRun first;
    RunRestart(path, first.bodies.system, first.stepper, identity(0.2)).save({columns, {{0.0}, {0.0}}});
    const auto size = std::filesystem::file_size(path);
    {
        std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
        file.seekg(static_cast<std::streamoff>(size / 2));
        const char byte = static_cast<char>(file.get());
        file.seekp(static_cast<std::streamoff>(size / 2));
        file.put(static_cast<char>(byte ^ 0x10)); // one bit of a particle's data
    }
    SmallRun other;
    const std::string message = errorOf([&] { RunRestart(path, other.bodies.system, other.stepper, identity(0.2)).resume(columns); });
    EXPECT_NE(message.find("its hash does not match"), std::string::npos) << message;
}
