// `bodyfit generate` with several bodies: the particles equal, bit for bit, the case programs' own
// fitted start of the same shapes; the interface figures measure the bodies against each other's
// exact shapes; and a set-up that cannot be fitted is refused naming the body, before any file.
#include "body_set_generation.h"
#include "cli_options.h"
#include "generate.h"
#include "owsc_set_up.h"
#include "test_files.h"

#include "asset_path.h"
#include "hydrostatic_tank.h"
#include "owsc_bodies.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdio>
#include <filesystem>
#include <sstream>

using namespace bodyfit;
using namespace bodyfit_cli;
using bodyfit_test::inputErrorText;
using bodyfit_test::readWholeFile;

namespace
{
class BodySet : public bodyfit_test::FileTest
{
  protected:
    BodySet() : FileTest("body_set") {}
};

std::string box(const Vecd &lower, const Vecd &upper) { return boxShapeText(lower, upper); }
BodySpec body(const std::string &name, const std::string &shape, Role role) { return bodySpec(name, shape, role); }

GenerateOptions setUp(double dx, std::vector<BodySpec> bodies, const std::string &out)
{
    GenerateOptions options;
    options.dx = dx;
    options.bodies = std::move(bodies);
    options.output = out;
    options.formats = {"reload"};
    options.quiet = true;
    return options;
}

void setDomain(GenerateOptions &options, const BoundingBox &domain)
{
    options.domain = {domain.lower[0], domain.lower[1], domain.lower[2], domain.upper[0], domain.upper[1], domain.upper[2]};
}

int run(const GenerateOptions &options, std::string *printed = nullptr)
{
    std::ostringstream out, err;
    const int status = runGenerate(options, out, err);
    if (printed)
        *printed = out.str();
    return status;
}

} // namespace

/** The OWSC set-up's bodies as the command takes them (owsc_set_up.h) give the fitted start of
 *  the case's own OwscBodies::generate. */
void expectTheOwscCaseStart(const owsc::OwscGeometry &g, const std::string &case_folder, const std::string &command_folder)
{
    owsc::OwscBodies bodies(g, 30.0, 1e-6, 0, 1.3);
    FittingSettings fitting;
    fitting.relax_steps = 5;
    bodies.generate(owsc::InitialParticles::fitted, case_folder, fitting);

    GenerateOptions options = owscSetUp(g, assetFolder());
    options.steps = fitting.relax_steps;
    options.output = command_folder;
    options.formats = {"reload"};
    options.quiet = true;
    ASSERT_EQ(run(options), exit_success);
    for (const SPHBody *body : bodies.particleBodies())
    {
        const std::string made = readWholeFile(case_folder + "/" + body->name() + ".reload");
        ASSERT_GT(made.size(), 1000u) << body->name();
        EXPECT_TRUE(made == readWholeFile(command_folder + "/" + body->name() + ".reload")) << body->name() << " differs";
    }
}

TEST_F(BodySet, TheOwscTankWithItsFlapIsTheCaseProgramsFittedStartBitForBit)
{
    expectTheOwscCaseStart(owsc::OwscGeometry(0.06, true), path("case"), path("command"));
}

TEST_F(BodySet, TheOwscEmptyTankIsTheCaseProgramsFittedStartBitForBit)
{
    expectTheOwscCaseStart(owsc::OwscGeometry(0.12, false), path("case"), path("command"));
}

TEST_F(BodySet, TheHydrostaticTankIsTheCaseProgramsFittedStartBitForBit)
{
    const HydrostaticTankSetup hydrostatic{"tank", Vecd(0.5, 0.5, 1.2), 20, 1.0, 1e-3, 0.01};
    HydrostaticTankOptions case_options;
    case_options.run.resolution = 20;
    case_options.run.output = path("case");
    case_options.fitting.relax_steps = 20;
    HydrostaticTank tank(hydrostatic, case_options);
    tank.startAtRest(case_options);

    const Real dx = tank.dx, wall = 4.0 * dx;
    const Vecd size = hydrostatic.tank_size;
    GenerateOptions options =
        setUp(dx,
              {body("Water", box(Vecd::Zero(), tank.water_top), Role::fluid),
               body("Walls", box(Vecd::Constant(-wall), size.array() + wall) + " - " + box(Vecd::Zero(), size), Role::wall)},
              path("command"));
    setDomain(options, tank.system.domain());
    options.steps = case_options.fitting.relax_steps;
    options.smoothing_ratio = HydrostaticTank::smoothing_ratio;
    std::string printed;
    ASSERT_EQ(run(options, &printed), exit_success);
    const std::string folder = path("case/fitted_particles_dx" + std::to_string(dx));
    for (const std::string name : {"Water", "Walls"})
    {
        const std::string made = readWholeFile(folder + "/" + name + ".reload");
        ASSERT_GT(made.size(), 1000u) << name;
        EXPECT_TRUE(made == readWholeFile(path("command/" + name + ".reload"))) << name << " differs";
    }
}

TEST_F(BodySet, WritesEveryBodysFilesAndOneParaViewCollection)
{
    // A 1 x 1 x 0.6 block of water in a box tank with walls 4 dx thick, both relaxed together.
    const Real dx = 0.1;
    GenerateOptions options =
        setUp(dx,
              {body("Water", "box(0,0,0,1,1,0.6)", Role::fluid),
               body("Tank", "box(-0.4,-0.4,-0.4,1.4,1.4,1) - box(0,0,0,1,1,5)", Role::wall)},
              path("out"));
    options.formats = {"vtp", "csv", "reload"};
    options.steps = 200;
    std::string printed;
    ASSERT_EQ(run(options, &printed), exit_success);
    for (const std::string file : {"Water.vtp", "Water.csv", "Water.reload", "Tank.vtp", "Tank.csv", "Tank.reload",
                                   "bodies.pvd", "summary.json"})
        EXPECT_TRUE(std::filesystem::exists(path("out/" + file))) << file;
    const std::string pvd = readWholeFile(path("out/bodies.pvd"));
    EXPECT_NE(pvd.find("name=\"Water\" file=\"Water.vtp\""), std::string::npos) << pvd;
    EXPECT_NE(pvd.find("name=\"Tank\" file=\"Tank.vtp\""), std::string::npos) << pvd;
    // Walls keep their normals; the water's files hold positions and volumes alone.
    const std::string water_csv = readWholeFile(path("out/Water.csv")), tank_csv = readWholeFile(path("out/Tank.csv"));
    EXPECT_EQ(water_csv.substr(0, water_csv.find('\n')), "x,y,z,volume");
    EXPECT_EQ(tank_csv.substr(0, tank_csv.find('\n')), "x,y,z,volume,Normal_x,Normal_y,Normal_z");

    const BodySetPlan plan = planBodySet(options);
    ASSERT_EQ(plan.bodies.size(), 2u);
    EXPECT_NEAR(plan.bodies[0].expected_particles, 600.0, 1e-9); // no mesh: sampled at dx, exact for a box on the lattice
    EXPECT_NE(printed.find("Water at Tank"), std::string::npos) << printed;
    EXPECT_NE(printed.find("Tank at Water"), std::string::npos) << printed;
}

TEST_F(BodySet, TheInterfaceFiguresMeasureEachBodyAgainstTheOthersExactShape)
{
    const Real dx = 0.1;
    GenerateOptions options =
        setUp(dx,
              {body("Water", "box(0,0,0,1,1,0.6)", Role::fluid),
               body("Tank", "box(-0.4,-0.4,-0.4,1.4,1.4,1) - box(0,0,0,1,1,5)", Role::wall)},
              "");
    options.steps = 200;
    GenerationObserver quiet;
    const FittedBodySet fitted = fitBodySet(options, quiet);
    ASSERT_EQ(fitted.interfaces.size(), 2u);
    // Each side's layer sits dx/2 from the interface to within a tenth of dx: a gap or an overlap
    // of the bodies (half a spacing) is five times that; and no pair across it comes closer than
    // the 0.8 dx the generator holds within one body.
    for (const InterfaceFigures &f : fitted.interfaces)
    {
        EXPECT_EQ(f.inside_other, 0u) << f.body;
        EXPECT_LT(std::abs(f.mean_offset), 0.1) << f.body << " at " << f.other;
        EXPECT_LT(f.mean_abs_offset, 0.1) << f.body << " at " << f.other;
        EXPECT_GE(f.min_distance, 0.8) << f.body << " at " << f.other;
    }
    EXPECT_EQ(fitted.interfaces[0].body, "Water");
    EXPECT_EQ(fitted.interfaces[0].other, "Tank");
    // The water's lattice has 280 particles next to the walls (600 less the 8 x 8 x 5 inside), dx/2
    // from them; perturbed by up to dx/4 and relaxed, most of them stay within dx of the walls.
    EXPECT_GE(fitted.interfaces[0].particles, 224u);
    EXPECT_LE(fitted.interfaces[0].particles, 308u);
    for (const RelaxationDiagnostics &d : fitted.diagnostics)
        EXPECT_EQ(d.particles_outside_exact, 0u);
}

/** The water of a tank open at the top (0.1 spacing; with --up +z): its open surface is the top, less
 *  the strip whose surface points lie within dx of the walls, so 8 x 8 of its 10 x 10 top
 *  particles, each dx^2 of surface. A gap of 0.6 x 0.4 in a side wall opens 4 x 2 more, facing
 *  sideways: a warning without --up, a refusal with it. */
TEST_F(BodySet, AFluidsSurfaceBesideNoWallIsItsFreeSurfaceOrAGapInTheWalls)
{
    const std::string water = "box(0,0,0,1,1,0.6)", tank = "box(-0.4,-0.4,-0.4,1.4,1.4,1) - box(0,0,0,1,1,5)";
    GenerationObserver quiet;
    GenerateOptions whole = setUp(0.1, {body("Water", water, Role::fluid), body("Tank", tank, Role::wall)}, "");
    whole.steps = 1;
    whole.up = {0.0, 0.0, 1.0};
    const FittedBodySet tank_run = fitBodySet(whole, quiet);
    ASSERT_EQ(tank_run.open_surfaces.size(), 1u);
    const OpenSurface &top = tank_run.open_surfaces[0];
    EXPECT_EQ(top.body, "Water");
    EXPECT_NEAR(top.area, 0.64, 1e-12);
    EXPECT_LT((top.mean_normal - Vecd(0, 0, 1)).norm(), 1e-12);
    EXPECT_EQ(top.area_off_mean, 0.0);
    EXPECT_EQ(top.area_not_up, 0.0);
    EXPECT_TRUE(tank_run.warnings.empty());

    // The gap's wall as a solid, as a wall so cut is also refused for being thinner than the kernel's reach.
    GenerateOptions leaking = setUp(0.1, {body("Water", water, Role::fluid),
                                          body("Tank", tank + " - box(0.2,-1,0.1,0.8,0.5,0.5)", Role::solid)}, "");
    leaking.steps = 1;
    const FittedBodySet leak_run = fitBodySet(leaking, quiet);
    ASSERT_EQ(leak_run.open_surfaces.size(), 1u);
    const OpenSurface &open = leak_run.open_surfaces[0];
    EXPECT_NEAR(open.area, 0.72, 1e-12);
    EXPECT_NEAR(open.area_off_mean, 0.08, 1e-12);
    EXPECT_EQ(open.area_not_up, 0.0);
    EXPECT_NEAR(open.first_off[1], 0.05, 0.025 + 1e-12); // in the layer beside the gap
    const bool warned = std::any_of(leak_run.warnings.begin(), leak_run.warnings.end(), [](const std::string &w) {
        return w.find("fluid 'Water': 0.72 of its surface has no wall or solid within dx, and 0.08 of that faces more "
                      "than 30 degrees away from the rest") != std::string::npos &&
               w.find("a gap in the walls?") != std::string::npos;
    });
    EXPECT_TRUE(warned);

    leaking.up = {0.0, 0.0, 1.0};
    EXPECT_NE(inputErrorText([&] { fitBodySet(leaking, quiet); })
                  .find("fluid 'Water' is not enclosed by the walls: 0.72 of its surface has no wall or solid within dx, "
                        "and 0.08 of that faces sideways or down"),
              std::string::npos);
    // The same gap in a wall: refused as thin, and the message points at the gap.
    leaking.up = {0.0, 0.0, 0.0};
    leaking.bodies[1].role = Role::wall;
    leaking.output = path("gap");
    const std::string thin = inputErrorText([&] { run(leaking); });
    EXPECT_NE(thin.find("wall 'Tank' is thinner than"), std::string::npos) << thin;
    EXPECT_NE(thin.find("is there a gap in the walls?"), std::string::npos) << thin;
    EXPECT_FALSE(std::filesystem::exists(path("gap")));
}

/** A unit cube at the origin without its top face: an open box, its hole too large to close. */
std::string openBoxStl()
{
    const std::vector<std::array<Vecd, 3>> faces = {
        {Vecd(0, 0, 0), Vecd(1, 1, 0), Vecd(1, 0, 0)}, {Vecd(0, 0, 0), Vecd(0, 1, 0), Vecd(1, 1, 0)},
        {Vecd(0, 0, 0), Vecd(1, 0, 0), Vecd(1, 0, 1)}, {Vecd(0, 0, 0), Vecd(1, 0, 1), Vecd(0, 0, 1)},
        {Vecd(1, 0, 0), Vecd(1, 1, 0), Vecd(1, 1, 1)}, {Vecd(1, 0, 0), Vecd(1, 1, 1), Vecd(1, 0, 1)},
        {Vecd(1, 1, 0), Vecd(0, 1, 0), Vecd(0, 1, 1)}, {Vecd(1, 1, 0), Vecd(0, 1, 1), Vecd(1, 1, 1)},
        {Vecd(0, 1, 0), Vecd(0, 0, 0), Vecd(0, 0, 1)}, {Vecd(0, 1, 0), Vecd(0, 0, 1), Vecd(0, 1, 1)}};
    std::ostringstream stl;
    stl << "solid open_box\n";
    for (const auto &face : faces)
    {
        stl << " facet normal 0 0 0\n  outer loop\n";
        for (const Vecd &v : face)
            stl << "   vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
        stl << "  endloop\n endfacet\n";
    }
    stl << "endsolid open_box\n";
    return stl.str();
}

TEST_F(BodySet, BadSetUpsAreRefusedNamingTheBodyBeforeAnyFileIsWritten)
{
    bodyfit_test::writeWholeFile(path("open_box.stl"), openBoxStl());
    const std::string cube = "box(0,0,0,1,1,1)";
    struct BadSetUp
    {
        std::vector<BodySpec> bodies;
        std::string problem;
    };
    const std::vector<BadSetUp> cases = {
        {{body("A", cube, Role::solid), body("B", "box(0.5,0,0,1.5,1,1)", Role::solid)},
         "bodies 'A' and 'B' overlap by more than dx"},
        {{body("Water", "box(0,0,0,1,1,0.6)", Role::fluid),
          body("Tank", "box(-0.1,-0.1,-0.1,1.1,1.1,1) - box(0,0,0,1,1,5)", Role::wall)},
         "wall 'Tank' is thinner than the 2 particle layers"},
        {{body("A", cube, Role::solid), body("B", "box(2000,0,0,3000,1000,1000)", Role::solid)},
         "are its meshes in other units"},
        {{body("Tank", "box(0,0,0,30,0.3,0.3)", Role::solid), body("Flap", "box(1,0,0,1.2,0.2,0.2)", Role::solid)},
         "'Flap' is 150 times smaller: are its meshes in other units"},
        {{body("Water", "box(0,0,0,1,1,1.5)", Role::fluid),
          body("Tank", "box(-0.4,-0.4,-0.4,1.4,1.4,1) - box(0,0,0,1,1,5)", Role::wall)},
         "fluid 'Water' is not enclosed by the walls: 400 of its particles lie outside the box of the walls ('Tank'"},
        {{body("A", cube, Role::solid), body("B", "box(5,5,5,6,6,6)", Role::solid)},
         "'A' (box (0, 0, 0) to (1, 1, 1)) lies apart from every other body"},
        {{body("A", cube + " - A", Role::solid), body("B", cube, Role::solid)}, "body 'A' refers to itself"},
        {{body("A", cube + " - B", Role::solid), body("B", cube + " - A", Role::solid)}, "refers to itself"},
        {{body("A", cube + " - nothing.stl", Role::solid), body("B", cube, Role::solid)},
         "body 'A': 'nothing.stl' in its shape names no body and no file"},
        {{body("A", path("open_box.stl"), Role::solid), body("B", "box(0,0,1,1,1,2)", Role::solid)},
         "of body 'A' is not closed"},
        {{body("A", cube, Role::solid), body("B", "box(0,0,1,1,1,2) - box(0,0,0,", Role::solid)}, "shape of 'B'"},
    };
    for (const BadSetUp &bad : cases)
    {
        const GenerateOptions options = setUp(0.1, bad.bodies, path("out"));
        const std::string message = inputErrorText([&] { run(options); });
        EXPECT_NE(message.find(bad.problem), std::string::npos) << bad.problem << ": " << message;
        EXPECT_FALSE(std::filesystem::exists(path("out"))) << bad.problem;
    }
    // A solid thinner than the fluid's reach is a warning, not a refusal: a flap in the water.
    GenerateOptions flap = setUp(0.1, cases[1].bodies, path("flap"));
    flap.bodies[1].role = Role::solid;
    std::string printed;
    EXPECT_EQ(run(flap, &printed), exit_success);
    EXPECT_NE(printed.find("warning"), std::string::npos) << printed;
    // A domain that does not hold the bodies.
    GenerateOptions small = setUp(0.1, cases[1].bodies, path("out"));
    small.domain = {0, 0, 0, 0.5, 0.5, 0.5};
    EXPECT_NE(inputErrorText([&] { run(small); }).find("--domain does not hold body 'Water'"), std::string::npos);
}
