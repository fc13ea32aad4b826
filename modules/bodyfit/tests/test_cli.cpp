// The bodyfit tool's option parsing and JSON writing, without running a generation.
#include "cli_options.h"
#include "generate.h"
#include "json_writer.h"
#include "progress.h"
#include "memory_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace bodyfit_cli;
using bodyfit::InputError;

namespace
{
Command parse(std::vector<std::string> args)
{
    args.insert(args.begin(), "bodyfit");
    std::vector<const char *> argv;
    for (const auto &a : args)
        argv.push_back(a.c_str());
    return parseCommandLine(static_cast<int>(argv.size()), argv.data());
}

// The message of the InputError that parsing throws, or "" if it does not throw.
std::string parseError(const std::vector<std::string> &args)
{
    try
    {
        parse(args);
    }
    catch (const InputError &e)
    {
        return e.what();
    }
    return "";
}
} // namespace

TEST(CliOptions, DefaultsAndAllOptions)
{
    const Command plain = parse({"generate", "m.stl", "--dx", "0.5"});
    ASSERT_EQ(plain.kind, Command::generate);
    const GenerateOptions &d = plain.generate_options;
    EXPECT_EQ(d.mesh, "m.stl");
    EXPECT_EQ(d.dx, 0.5);
    EXPECT_EQ(d.scale, 1.0);
    EXPECT_EQ(d.steps, default_steps);
    EXPECT_EQ(d.tolerance, 0.0);
    EXPECT_EQ(d.perturbation, 0.25);
    EXPECT_EQ(d.output, "bodyfit_output");
    EXPECT_EQ(d.formats, (std::vector<std::string>{"vtp", "csv", "reload"}));
    EXPECT_EQ(d.refinement, 0); // decided by the mesh
    EXPECT_FALSE(d.dry_run);
    EXPECT_FALSE(d.quiet);

    const Command all = parse({"generate", "--dx=2", "m.obj", "--scale", "0.001", "--translate", "-1.5,2,3e2",
                               "--steps", "0", "--seed", "18446744073709551615", "--perturbation", "0", "--threads",
                               "2", "--out", "o", "--format", "PLY,vtp,ply", "--refinement", "2", "--dry-run",
                               "--quiet"});
    const GenerateOptions &o = all.generate_options;
    EXPECT_EQ(o.dx, 2.0);
    EXPECT_EQ(o.scale, 0.001);
    EXPECT_EQ(o.translation[0], -1.5);
    EXPECT_EQ(o.translation[2], 300.0);
    EXPECT_EQ(o.steps, 0);
    EXPECT_EQ(o.seed, std::numeric_limits<std::uint64_t>::max());
    EXPECT_EQ(o.perturbation, 0.0);
    EXPECT_EQ(o.threads, 2);
    EXPECT_EQ(o.output, "o");
    EXPECT_EQ(o.formats, (std::vector<std::string>{"ply", "vtp"}));
    EXPECT_TRUE(o.wantsFormat("ply"));
    EXPECT_FALSE(o.wantsFormat("csv"));
    EXPECT_EQ(o.refinement, 2);
    EXPECT_TRUE(o.dry_run);
    EXPECT_TRUE(o.quiet);

    const Command tolerance = parse({"generate", "m.stl", "--dx", "1", "--tolerance", "0.002"});
    EXPECT_EQ(tolerance.generate_options.tolerance, 0.002);
    EXPECT_EQ(tolerance.generate_options.stepLimit(), tolerance_step_limit);

    EXPECT_EQ(parse({"generate", "a.stl", "b.stl", "--dx", "1"}).generate_options.up, (std::array<double, 3>{0, 0, 0}));
    EXPECT_EQ(parse({"generate", "a.stl", "b.stl", "--dx", "1", "--up", "-y"}).generate_options.up,
              (std::array<double, 3>{0, -1, 0}));
    EXPECT_EQ(parse({"generate", "a.stl", "b.stl", "--dx", "1", "--up", "+z"}).generate_options.up,
              (std::array<double, 3>{0, 0, 1}));
}

TEST(CliOptions, HelpAndVersion)
{
    EXPECT_EQ(parse({"--help"}).kind, Command::help);
    EXPECT_EQ(parse({"-h"}).kind, Command::help);
    EXPECT_EQ(parse({"--version"}).kind, Command::version);
    EXPECT_EQ(parse({"generate", "--help"}).kind, Command::generate_help);
    EXPECT_EQ(parse({"generate", "m.stl", "--help"}).kind, Command::generate_help);
    EXPECT_NE(mainHelpText().find("Exit status"), std::string::npos);
    EXPECT_NE(generateHelpText().find("--refinement"), std::string::npos);
    EXPECT_NE(generateHelpText().find("  3  internal error"), std::string::npos);
    EXPECT_EQ(versionText().rfind("bodyfit ", 0), 0u);
}

TEST(CliOptions, BadUsageNamesTheProblem)
{
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{}, "subcommand"},
        {{"frobnicate"}, "unknown subcommand"},
        {{"--frobnicate"}, "unknown option"},
        {{"generate", "m.stl", "--dx", "1", "--frobnicate"}, "unrecognised option"},
        {{"generate", "m.stl", "--dx", "1", "--dr"}, "unrecognised option"}, // no abbreviations
        // Quoted as typed, where Boost's own message would expand the placeholder without end.
        {{"generate", "m.stl", "--d%original_token%"}, "unrecognised option '--d%original_token%'"},
        {{"generate", "m.stl", "--dx", "1", "--%canonical_option%"}, "unrecognised option '--%canonical_option%'"},
        {{"generate", "--dx", "1"}, "MESH"},
        // Several bodies: names, roles and what a set-up fitted together cannot take.
        {{"generate", "a.stl", "parts/a.stl", "--dx", "1"}, "'a' is given twice"},
        {{"generate", "--body", "W=a.stl", "--dx", "1"}, "two or more bodies"},
        {{"generate", "--body", "W", "--body", "T=b.stl", "--dx", "1"}, "NAME=SHAPE"},
        {{"generate", "--body", "W/x=a.stl", "--body", "T=b.stl", "--dx", "1"}, "body name 'W/x'"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--role", "c=fluid"}, "names no body"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--role", "a=gas"}, "fluid, wall or solid"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--role", "a=fluid", "--role", "a=wall"}, "a role twice"},
        {{"generate", "a.stl", "--dx", "1", "--role", "a=fluid"}, "--role names a body of a set-up"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--tolerance", "0.01"}, "--tolerance"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--perturbation", "0.6"}, "--perturbation"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--domain", "0,0,0,1,1"}, "--domain"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--domain", "0,0,0,1,-1,1"}, "--domain"},
        {{"generate", "a.stl", "--dx", "1", "--smoothing-ratio", "0.5"}, "--smoothing-ratio"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--up", "w"}, "--up must be an axis"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--up", "++z"}, "--up must be an axis"},
        {{"generate", "a.stl", "b.stl", "--dx", "1", "--up", ""}, "--up"},
        {{"generate", "a.stl", "--dx", "1", "--up", "z"}, "give two or more bodies"},
        {{"generate", "m.stl"}, "--dx"},
        {{"generate", "m.stl", "--dx", "0"}, "--dx"},
        {{"generate", "m.stl", "--dx", "-1"}, "--dx"},
        {{"generate", "m.stl", "--dx", "nan"}, "--dx"},
        {{"generate", "m.stl", "--dx", "inf"}, "--dx"},
        {{"generate", "m.stl", "--dx", "1e999"}, "--dx"},
        {{"generate", "m.stl", "--dx", "abc"}, "--dx"},
        {{"generate", "m.stl", "--dx", "1x"}, "--dx"},
        {{"generate", "m.stl", "--dx", "1", "--dx", "2"}, "dx"},
        {{"generate", "m.stl", "--dx"}, "dx"},
        {{"generate", "m.stl", "--dx", "1", "--scale", "0"}, "--scale"},
        {{"generate", "m.stl", "--dx", "1", "--scale", "-2"}, "--scale"},
        {{"generate", "m.stl", "--dx", "1", "--steps", "-1"}, "--steps"},
        {{"generate", "m.stl", "--dx", "1", "--steps", "2.5"}, "--steps"},
        {{"generate", "m.stl", "--dx", "1", "--steps", "99999999999999999999"}, "--steps"},
        {{"generate", "m.stl", "--dx", "1", "--steps", "10", "--tolerance", "0.01"}, "--tolerance"},
        {{"generate", "m.stl", "--dx", "1", "--tolerance", "0"}, "--tolerance"},
        {{"generate", "m.stl", "--dx", "1", "--seed", "-1"}, "--seed"},
        {{"generate", "m.stl", "--dx", "1", "--perturbation", "2"}, "--perturbation"},
        {{"generate", "m.stl", "--dx", "1", "--threads", "-1"}, "--threads"},
        {{"generate", "m.stl", "--dx", "1", "--out", ""}, "--out"},
        {{"generate", "m.stl", "--dx", "1", "--format", "vtk"}, "format"},
        {{"generate", "m.stl", "--dx", "1", "--format", "vtp,,csv"}, "format"},
        {{"generate", "m.stl", "--dx", "1", "--format", ""}, "format"},
        {{"generate", "m.stl", "--dx", "1", "--translate", "1,2"}, "--translate"},
        {{"generate", "m.stl", "--dx", "1", "--translate", "1,2,3,4"}, "--translate"},
        {{"generate", "m.stl", "--dx", "1", "--translate", "1,,3"}, "--translate"},
        {{"generate", "m.stl", "--dx", "1", "--translate", "1,nan,3"}, "--translate"},
        {{"generate", "m.stl", "--dx", "1", "--translate", "a,b,c"}, "--translate"},
        {{"generate", "m.stl", "--dx", "1", "--refinement", "0"}, "--refinement"},
        {{"generate", "m.stl", "--dx", "1", "--refinement", "9"}, "--refinement"},
    };
    for (const auto &[args, word] : cases)
    {
        std::string joined;
        for (const auto &a : args)
            joined += " " + a;
        const std::string message = parseError(args);
        EXPECT_NE(message, "") << "accepted:" << joined;
        EXPECT_NE(message.find(word), std::string::npos) << "for" << joined << ": " << message;
    }
}

TEST(CliOptions, ValueParsers)
{
    EXPECT_EQ(parseFiniteReal("--x", " 1.5 "), 1.5);
    EXPECT_EQ(parseInteger("--n", "42", 0, 100), 42);
    EXPECT_THROW(parseInteger("--n", "101", 0, 100), InputError);
    EXPECT_EQ(parseUnsigned("--s", "0"), 0u);
    EXPECT_THROW(parseUnsigned("--s", "18446744073709551616"), InputError);
    const auto t = parseTriple("--t", "1, -2 ,3");
    EXPECT_EQ(t[1], -2.0);
    EXPECT_EQ(parseFormats("--f", "csv, reload"), (std::vector<std::string>{"csv", "reload"}));
    EXPECT_EQ(parseFormats("--f", "H5Part,vtp"), (std::vector<std::string>{"h5part", "vtp"}));
}

TEST(JsonWriter, EscapesStringsAndWritesFiniteNumbers)
{
    EXPECT_EQ(jsonString("plain"), "\"plain\"");
    EXPECT_EQ(jsonString("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(jsonString("tab\there\nline\r"), "\"tab\\there\\nline\\r\"");
    EXPECT_EQ(jsonString(std::string("nul\0x", 5)), "\"nul\\u0000x\"");
    EXPECT_EQ(jsonString("\x01\x1f\x7f"), "\"\\u0001\\u001f\\u007f\"");
    EXPECT_EQ(jsonString("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), "\"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"");
    EXPECT_EQ(jsonString("bad \xff\xc3 end"), "\"bad \\ufffd\\ufffd end\"");
    EXPECT_EQ(jsonString("\xc0\xaf"), "\"\\ufffd\\ufffd\"");        // overlong
    EXPECT_EQ(jsonString("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\""); // surrogate

    EXPECT_EQ(jsonNumber(0.1), "0.1");
    EXPECT_EQ(jsonNumber(512), "512");
    EXPECT_EQ(jsonNumber(std::nan("")), "null");
    EXPECT_EQ(jsonNumber(std::numeric_limits<double>::infinity()), "null");
    EXPECT_EQ(std::stod(jsonNumber(1.0 / 3.0)), 1.0 / 3.0);

    std::ostringstream out;
    JsonWriter json(out);
    json.beginObject();
    json.member("n", 3);
    json.key("list").beginArray().value(1.5).value("x").null().value(true).endArray();
    json.key("empty").beginObject().endObject();
    json.endObject();
    EXPECT_TRUE(json.complete());
    EXPECT_EQ(out.str(), "{\n  \"n\": 3,\n  \"list\": [\n    1.5,\n    \"x\",\n    null,\n    true\n  ],\n"
                         "  \"empty\": {}\n}\n");
    EXPECT_THROW(json.value(1.0), std::logic_error);
}

TEST(Progress, MilestonesAndDurations)
{
    EXPECT_EQ(Progress::milestoneInterval(0), 1);
    EXPECT_EQ(Progress::milestoneInterval(5), 1);
    EXPECT_EQ(Progress::milestoneInterval(20), 2);
    EXPECT_EQ(Progress::milestoneInterval(200), 20);
    EXPECT_EQ(Progress::milestoneInterval(2000), 200);
    EXPECT_EQ(formatDuration(1.25), "1.2 s");
    EXPECT_EQ(formatDuration(125), "2 min 05 s");
    EXPECT_EQ(formatDuration(7800), "2 h 10 min");

    std::ostringstream lines;
    {
        Progress progress(lines, Progress::Mode::lines, 20, false);
        for (int step = 1; step <= 20; ++step)
            progress.step(step, 0.01, 0.02, step % 2 == 0);
    }
    int count = 0;
    for (char c : lines.str())
        count += c == '\n';
    EXPECT_EQ(count, 10);
    EXPECT_EQ(lines.str().find('\r'), std::string::npos);

    std::ostringstream terminal;
    {
        Progress progress(terminal, Progress::Mode::terminal, 3, false);
        for (int step = 1; step <= 3; ++step)
            progress.step(step, 0.01, 0.02, true);
    }
    EXPECT_NE(terminal.str().find('\r'), std::string::npos);
    EXPECT_NE(terminal.str().find("3/3 100%"), std::string::npos);
    EXPECT_EQ(terminal.str().back(), '\n');

    std::ostringstream quiet;
    Progress progress(quiet, Progress::Mode::off, 3, false);
    progress.note("x");
    progress.step(3, 0, 0, true);
    EXPECT_EQ(quiet.str(), "");
}

TEST(RunEstimate, ParticlesAndLevelSetOfABox)
{
    MeshFacts mesh;
    mesh.box = bodyfit::BoundingBox(bodyfit::Vecd::Constant(-1.0), bodyfit::Vecd::Constant(1.0));
    mesh.enclosed_volume = 8.0;
    mesh.surface_area = 24.0;
    const RunEstimate estimate = estimateRun(mesh, 0.1, 1, 1.05);
    EXPECT_NEAR(estimate.expected_particles, 8000.0, 1e-6);
    EXPECT_NEAR(estimate.particle_bytes, 8000.0 * bodyfit::relaxationBytesPerParticle(1.05), 1e-3);
    EXPECT_GT(estimate.level_set_bytes, 0.0);
    EXPECT_GE(estimate.lattice_cells, 8000.0);
    // Finer level-set nodes cost more.
    EXPECT_GT(estimateRun(mesh, 0.1, 2, 1.05).level_set_bytes, estimate.level_set_bytes);
}
