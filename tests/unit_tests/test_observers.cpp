// Observers and run output: the time-series CSV, VTP snapshots with their ParaView collection,
// the SVG plot, the energies of a body and the wave probe. Written for any dimension (the 2-D unit
// tests compile this file too).
#include "box_shape.h"
#include "body_part.h"
#include "free_surface_elevation.h"
#include "fluid_force_on_solid.h"
#include "fluid_particles.h"
#include "fluid_probe.h"
#include "contact_relation.h"
#include "inner_relation.h"
#include "lattice_generator.h"
#include "level_set_shape.h"
#include "material.h"
#include "mechanical_energy.h"
#include "snapshot_series.h"
#include "sph_body.h"
#include "svg_plot.h"
#include "weakly_compressible_fluid.h"
#include "time_series_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

using namespace bodyfit;

#ifndef BODYFIT_TEST_DATA_DIR // the 2-D unit-test program, which runs in its build folder
#define BODYFIT_TEST_DATA_DIR "unit_test_data"
#endif
#include "test_files.h" // after the data folder is known

using bodyfit_test::inputErrorText;

namespace
{
std::string observerTestFolder(const std::string &name)
{
    const std::string folder = std::string(BODYFIT_TEST_DATA_DIR) + "/observers_" + std::to_string(Dimensions) + "d_" + name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

std::string fileText(const std::string &path)
{
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::size_t occurrences(const std::string &text, const std::string &word)
{
    std::size_t count = 0;
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1))
        ++count;
    return count;
}

std::shared_ptr<LevelSetShape> box(const Vecd &lower, const Vecd &upper, Real dx)
{
    return std::make_shared<LevelSetShape>(std::make_shared<BoxShape>("box", lower, upper), dx);
}

// A block of water [0, width]^(D-1) x [0, height] at spacing dx, h = 1.3 dx as for fluids.
struct WaterBlock
{
    WaterBlock(Real width, Real height, Real dx, Real rho0 = 1000.0)
        : system(BoundingBox(Vecd::Constant(-0.5), Vecd::Constant(2.0)), dx),
          water(system, "water", box(Vecd::Zero(), upper(width, height), dx), 1.3)
    {
        water.setMaterial(std::make_shared<Material>("water", rho0));
        generateLatticeParticles(water);
        water.updateCellLinkedList();
    }
    static Vecd upper(Real width, Real height)
    {
        Vecd corner = Vecd::Constant(width);
        corner[Dimensions - 1] = height;
        return corner;
    }
    SPHSystem system;
    FluidBody water;
};
} // namespace

TEST(TimeSeriesCsv, WritesAHeaderAndRowsThatReadBackExactly)
{
    const std::string path = observerTestFolder("csv") + "/series.csv";
    {
        TimeSeriesCsv csv(path, {"time", "front", "P1"});
        csv.writeRow({0.0, 1.2, 0.1 + 0.2});
        csv.writeRow({1.0 / 3.0, 1.25e-7, -4.5e6});
        EXPECT_NE(inputErrorText([&] { csv.writeRow({1.0, 2.0}); }).find("3 columns"), std::string::npos);
    }
    std::vector<std::string> columns;
    const auto rows = readTimeSeriesCsv(path, columns);
    EXPECT_EQ(columns, (std::vector<std::string>{"time", "front", "P1"}));
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0][2], 0.1 + 0.2); // the shortest round-trip form, not a rounded one
    EXPECT_EQ(rows[1][0], 1.0 / 3.0);
    EXPECT_EQ(rows[1][2], -4.5e6);
    EXPECT_NE(inputErrorText([&] { TimeSeriesCsv(path, {"time", "time"}); }).find("twice"), std::string::npos);
}

TEST(TimeSeriesCsv, AFailedWriteSaysWhyAndHowManyRowsAreWhole)
{
    // /dev/full takes the open and refuses every write with ENOSPC, as a full disk does.
    if (!std::filesystem::exists("/dev/full"))
        GTEST_SKIP() << "no /dev/full";
    const std::string message = inputErrorText([&] {
        TimeSeriesCsv csv("/dev/full", {"time", "value"});
        csv.writeRow({0.0, 1.0});
    });
    EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
    EXPECT_NE(message.find("keeps its 0 whole rows"), std::string::npos) << message;
}

TEST(SnapshotSeries, WritesTheChosenVariablesAtTheIntervalAndACollection)
{
    const std::string folder = observerTestFolder("snapshots");
    WaterBlock block(0.2, 0.2, 0.05);
    BaseParticles &particles = block.water.particles();
    particles.registerVariable<Real>("Pressure", 1.0);
    particles.registerVariable<Real>("Density", 1000.0);
    particles.registerVariable<Vecd>("Velocity", Vecd::Zero());
    particles.addOutputVariable("Pressure");
    particles.addOutputVariable("Velocity");

    SnapshotSeries snapshots({&block.water}, folder, 0.1);
    int written = 0;
    for (int step = 0; step <= 25; ++step) // times 0, 0.013, ..., 0.325: outputs at 0, 0.1, 0.2, 0.3
        written += snapshots.writeIfDue(0.013 * step);
    EXPECT_EQ(written, 4);
    const std::string pvd = fileText(folder + "/water.pvd");
    EXPECT_EQ(occurrences(pvd, "<DataSet "), 4u);
    EXPECT_NE(pvd.find("file=\"water_000003.vtp\""), std::string::npos);
    EXPECT_NE(pvd.find("timestep=\"0.20799999999999999\""), std::string::npos); // step 16, the first past 0.2
    const std::string vtp = fileText(folder + "/water_000003.vtp");
    EXPECT_NE(vtp.find("Name=\"Pressure\""), std::string::npos);
    EXPECT_NE(vtp.find("Name=\"Velocity\""), std::string::npos);
    EXPECT_EQ(vtp.find("Name=\"Density\""), std::string::npos);
    EXPECT_EQ(vtp.find("Name=\"Volume\""), std::string::npos);

    // A restart at 0.25 keeps the three snapshots before it and goes on with index 3.
    SnapshotSeries resumed({&block.water}, folder, 0.1);
    resumed.resumeAt(0.25);
    EXPECT_EQ(resumed.snapshots(), 3u);
    EXPECT_NEAR(resumed.nextOutputTime(), 0.3, 1e-12);
    EXPECT_TRUE(resumed.writeIfDue(0.31));
    EXPECT_EQ(occurrences(fileText(folder + "/water.pvd"), "<DataSet "), 4u);
    EXPECT_NE(fileText(folder + "/water.pvd").find("timestep=\"0.31\" group=\"\" part=\"0\" file=\"water_000003.vtp\""),
              std::string::npos);
}

TEST(SvgPlot, DrawsLinesAndMarkersWithRoundTicks)
{
    EXPECT_EQ(niceTicks(0.0, 2.7), (std::vector<Real>{0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}));
    EXPECT_EQ(niceTicks(-30.0, 95.0), (std::vector<Real>{-50.0, 0.0, 50.0, 100.0}));
    const std::string path = observerTestFolder("svg") + "/plot.svg";
    SvgPlot plot("front", "T", "Z");
    plot.addLine("SPH", {0.0, 1.0, 2.0}, {1.0, 1.5, 2.5});
    plot.addPoints("Martin & Moyce", {0.5, 1.5}, {1.1, 2.0});
    plot.write(path);
    const std::string svg = fileText(path);
    EXPECT_EQ(occurrences(svg, "<polyline"), 1u);
    EXPECT_EQ(occurrences(svg, "<circle"), 3u); // two markers and the legend's
    EXPECT_NE(svg.find("Martin &amp; Moyce"), std::string::npos);
    EXPECT_NE(inputErrorText([&] { plot.addLine("bad", {1.0}, {1.0, 2.0}); }).find("1 x values"), std::string::npos);
}

TEST(MechanicalEnergy, OfALatticeAtRestIsThePotentialEnergyOfItsParticles)
{
    const Real dx = 0.05, width = 0.4, height = 0.3, rho0 = 1000.0, g = 9.81;
    WaterBlock block(width, height, dx, rho0);
    block.water.particles().registerVariable<Vecd>("Velocity", Vecd::Zero());
    Vecd gravity = Vecd::Zero();
    gravity[Dimensions - 1] = -g;
    const MechanicalEnergy at_rest = mechanicalEnergy(block.water, gravity);
    EXPECT_EQ(at_rest.kinetic, 0.0);
    // Cell centres integrate a linear field exactly: rho g A H^2 / 2, A the base area.
    const Real base = std::pow(width, Dimensions - 1);
    EXPECT_NEAR(at_rest.potential, rho0 * g * base * height * height / 2.0, 1e-9 * at_rest.potential);

    // A uniform velocity u: E_k = rho V u^2 / 2.
    Vecd u = Vecd::Zero();
    u[0] = 2.0;
    for (auto &v : block.water.particles().getVariable<Vecd>("Velocity"))
        v = u;
    EXPECT_NEAR(mechanicalEnergy(block.water, gravity).kinetic, 0.5 * rho0 * base * height * 4.0, 1e-9);
}

TEST(FreeSurfaceElevation, FindsTheSurfaceOfABlockAtRestAndFollowsItContinuously)
{
    const Real dx = 0.02, width = 0.4, height = 0.3;
    WaterBlock block(width, height, dx);
    Vecd centre = Vecd::Constant(0.5 * width);
    FreeSurfaceElevation probe(block.water, centre);
    // The indicator falls to 1/2 at the surface, half a spacing above the top centres. The lattice
    // sum is a midpoint rule for the half-space integral of W (exactly 1/2): its error is far below
    // a spacing for a kernel 2.6 dx wide.
    EXPECT_NEAR(probe.measure(), height, 0.02 * dx);
    // Lifting the block by a third of a spacing lifts the surface by as much: no jump to a layer.
    for (auto &position : block.water.particles().positions())
        position[Dimensions - 1] += dx / 3.0;
    block.water.updateCellLinkedList();
    EXPECT_NEAR(probe.measure(), height + dx / 3.0, 0.02 * dx);
    // No fluid near the line: no surface.
    Vecd outside = Vecd::Constant(1.5);
    EXPECT_TRUE(std::isnan(FreeSurfaceElevation(block.water, outside).measure()));
    EXPECT_NE(inputErrorText([&] { FreeSurfaceElevation(block.water, centre, Dimensions); }).find("up axis"),
              std::string::npos);
}

TEST(FluidForceOnSolid, TheFloorUnderAHydrostaticColumnCarriesRhoGHTimesItsArea)
{
    const Real dx = 0.025, width = 0.4, height = 0.5, rho0 = 1000.0, g = 9.81;
    WaterBlock block(width, height, dx, rho0);
    block.water.setMaterial(std::make_shared<WeaklyCompressibleFluid>("water", rho0, 10.0 * std::sqrt(g * height), 1e-3));
    initializeFluidParticles(block.water);
    BaseParticles &water = block.water.particles();
    auto &pressure = water.getVariable<Real>("Pressure");
    Vecd gravity = Vecd::Zero();
    gravity[Dimensions - 1] = -g;
    for (std::size_t i = 0; i < water.size(); ++i)
    {
        pressure[i] = rho0 * g * (height - water.positions()[i][Dimensions - 1]);
        water.getVariable<Vecd>("PriorAcceleration")[i] = gravity;
    }

    // A floor four layers thick (deeper than the cut-off, 2.6 dx) reaching a cut-off past the
    // water on every side, so each fluid particle sees a whole half-space of wall.
    Vecd lower = Vecd::Constant(-4 * dx), upper = Vecd::Constant(width + 4 * dx);
    upper[Dimensions - 1] = 0.0;
    SolidBody floor(block.system, "floor", box(lower, upper, dx), 1.3);
    generateLatticeParticles(floor);
    initializeWallParticles(floor);
    floor.updateCellLinkedList();

    FluidForceOnSolid observer(floor, block.water);
    Vecd centre = Vecd::Constant(0.5 * width);
    centre[Dimensions - 1] = 0.0;
    const FluidLoad load = observer.measure(centre);
    const Real area = std::pow(width, Dimensions - 1);
    const Real expected = rho0 * g * height * area;
    // The pair sum is a lattice quadrature of the half-space integral of the kernel gradient,
    // 1 in the continuum: at h = 1.3 dx the lattice gives 0.974 in 2-D and 0.979 in 3-D, so a
    // prescribed hydrostatic field loads the floor 2 to 3 % short (a settled fluid's pressure
    // makes up for it, as its weight must be carried).
    EXPECT_NEAR(load.pressure_force[Dimensions - 1], -expected, 0.03 * expected);
    EXPECT_LT(-load.pressure_force[Dimensions - 1], expected);
    for (int d = 0; d + 1 < Dimensions; ++d)
        EXPECT_NEAR(load.pressure_force[d], 0.0, 1e-9 * expected);
    EXPECT_EQ(load.viscous_force.norm(), 0.0); // water at rest on a wall at rest
    // Symmetric about the centre: no torque about it.
    EXPECT_NEAR(load.torque.norm(), 0.0, 1e-9 * expected * width);

    // A uniform slide along the floor: the viscous force drags the floor along with it.
    for (auto &v : water.getVariable<Vecd>("Velocity"))
        v[0] = 1.0;
    EXPECT_GT(observer.measure(centre).viscous_force[0], 0.0);
    // A part: the floor's left half under the water carries half the load.
    Vecd half_upper = upper;
    half_upper[0] = 0.5 * width;
    BodyPartByParticle left(floor, "left", BoxShape("left", lower, half_upper));
    FluidForceOnSolid on_left(left, block.water);
    EXPECT_NEAR(on_left.measure(centre).pressure_force[Dimensions - 1], 0.5 * load.pressure_force[Dimensions - 1],
                1e-9 * expected);
}

TEST(FluidProbe, ProbingThePositionLeavesTheProbePointsWhereTheyAre)
{
    // At the centre of a block the lattice is symmetric: the interpolated position is the point.
    // Near the top the fluid lies below the point: the interpolated height is lower.
    WaterBlock block(0.4, 0.4, 0.05);
    ObserverBody probe(block.system, "probe", nullptr, 1.3);
    probe.particles().resize(2);
    const Vecd centre = Vecd::Constant(0.2);
    Vecd near_top = centre;
    near_top[Dimensions - 1] = 0.39;
    probe.particles().positions()[0] = centre;
    probe.particles().positions()[1] = near_top;
    ContactRelation probe_water(probe, {&block.water});
    InteractionDynamics<FluidProbe<Vecd>> position(probe_water, "Position");
    for (int pass = 0; pass < 2; ++pass)
    {
        position.exec();
        EXPECT_EQ(probe.particles().positions()[0], centre);
        EXPECT_EQ(probe.particles().positions()[1], near_top);
        EXPECT_LT((position.value(0) - centre).norm(), 1e-12);
        EXPECT_LT(position.value(1)[Dimensions - 1], near_top[Dimensions - 1] - 0.01);
    }
    EXPECT_TRUE(probe.particles().hasVariable<Vecd>("ProbedPosition"));
    // Likewise the volume: the probe's own stays.
    probe.particles().volumes()[0] = 0.5;
    InteractionDynamics<FluidProbe<Real>> volume(probe_water, "Volume");
    volume.exec();
    EXPECT_EQ(probe.particles().volumes()[0], 0.5);
    EXPECT_NEAR(volume.value(0), std::pow(0.05, Dimensions), 1e-15);
}
