// The command line of the bodyfit tool: what `bodyfit generate MESH --dx DX ...` asks for, parsed
// and checked before any work starts. Every rejection is an InputError whose message names the
// option or value at fault; the program turns it into exit status 2.
#pragma once

#include "bodyfit_error.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bodyfit_cli
{
/** Exit statuses of the program (documented in --help and README.md). */
enum ExitStatus : int
{
    exit_success = 0,
    exit_bad_input = 2, // bad usage, impossible values, unreadable mesh, not enough memory
    exit_internal_error = 3,
    exit_degraded = 4, // finished and wrote its files, but the result is degraded (summary.json says where)
};

/** Relaxation steps at most when --tolerance is given instead of --steps. */
constexpr int tolerance_step_limit = 2000;
constexpr int default_steps = 200;

/** What a body is for in the SPH run the particles start: it decides the files' variables (walls
 *  and solids keep their surface normals) and the checks (a wall must be as thick as a fluid
 *  particle's kernel reaches into it). */
enum class Role
{
    fluid,
    wall,
    solid,
};
std::string nameOf(Role role);

/** One body of a set-up fitted together: a name and the shape it fills, a shape expression
 *  (shape_expression.h) or a mesh file given as it is. */
struct BodySpec
{
    std::string name;
    std::string shape;          // an expression, or a mesh path when shape_is_path
    bool shape_is_path = false; // a positional MESH: its path is used as it is, spaces and all
    Role role = Role::solid;
};

struct GenerateOptions
{
    std::string mesh;            // the one body's mesh, when bodies is empty
    std::vector<BodySpec> bodies; // two or more: the set-up fitted together (mesh unused)
    double smoothing_ratio = 0.0; // h / dx; 0: the method's 1.05
    std::vector<double> domain;   // lower then upper corner; empty: the bodies' box grown by 4 dx
    std::array<double, 3> up{0.0, 0.0, 0.0}; // against gravity, a unit axis; zero: not given
    double dx = 0.0;
    double scale = 1.0;
    std::array<double, 3> translation{0.0, 0.0, 0.0};
    int steps = default_steps;
    double tolerance = 0.0; // > 0: stop once the interior residual is below it
    std::uint64_t seed = 1;
    double perturbation = 0.25; // fraction of dx
    int threads = 0;            // 0: all cores
    std::string output = "bodyfit_output";
    std::vector<std::string> formats{"vtp", "csv", "reload"}; // in the order given, no duplicates
    int refinement = 0; // 0: decided by the mesh once it is read (runGenerate)
    bool dry_run = false;
    bool quiet = false;

    bool wantsFormat(const std::string &format) const;
    bool severalBodies() const { return !bodies.empty(); }
    /** The step limit of the run: --steps, or tolerance_step_limit with --tolerance. */
    int stepLimit() const { return tolerance > 0.0 ? tolerance_step_limit : steps; }
};

struct Command
{
    enum Kind
    {
        help,          // bodyfit --help
        generate_help, // bodyfit generate --help
        version,       // bodyfit --version
        generate,
    };
    Kind kind = help;
    GenerateOptions generate_options;
};

/** Parses argv; throws bodyfit::InputError for anything it cannot accept. */
Command parseCommandLine(int argc, const char *const argv[]);

std::string versionNumber();
std::string versionText();
std::string mainHelpText();
std::string generateHelpText();

// Value parsers, exposed for the tests: `option` is the option's name as the user typed it
// (e.g. "--dx"), used in the message.
double parseFiniteReal(const std::string &option, const std::string &text);
long long parseInteger(const std::string &option, const std::string &text, long long min, long long max);
std::uint64_t parseUnsigned(const std::string &option, const std::string &text);
std::array<double, 3> parseTriple(const std::string &option, const std::string &text);
std::vector<std::string> parseFormats(const std::string &option, const std::string &text);
} // namespace bodyfit_cli
