#include "cli_options.h"

#include "option_error_message.h"

#include <boost/program_options.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

#ifndef BODYFIT_VERSION
#define BODYFIT_VERSION "unknown"
#endif

namespace bodyfit_cli
{
namespace po = boost::program_options;
using bodyfit::InputError;

namespace
{
const char *const kFormats[] = {"vtp", "csv", "reload", "ply", "h5part", "sphinxsys", "pysph"};

// Options that take a value: "--name VALUE" is joined into "--name=VALUE" before boost sees it, so
// that values starting with '-' (--translate -5,0,0, --steps -1) reach our own checks.
const char *const kValueOptions[] = {"--dx",      "--scale",        "--translate", "--steps",
                                     "--tolerance", "--seed",       "--perturbation", "--threads",
                                     "--out",     "--format",       "--refinement", "--body",
                                     "--role",    "--smoothing-ratio", "--domain", "--up"};

std::string trim(const std::string &text)
{
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos)
        return "";
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

std::string quoted(const std::string &text) { return "'" + text + "'"; }

bool isValueOption(const std::string &token)
{
    for (const char *name : kValueOptions)
        if (token == name)
            return true;
    return false;
}

std::vector<std::string> joinValues(int argc, const char *const argv[], int first)
{
    std::vector<std::string> tokens;
    for (int i = first; i < argc; ++i)
    {
        std::string token = argv[i] ? argv[i] : "";
        if (token == "--")
        {
            for (++i; i < argc; ++i) // everything after "--" is positional
                tokens.push_back(argv[i] ? argv[i] : "");
            break;
        }
        if (isValueOption(token))
        {
            const std::string next = i + 1 < argc && argv[i + 1] ? argv[i + 1] : "";
            if (i + 1 >= argc || next.rfind("--", 0) == 0)
                throw InputError("option '" + token + "' needs a value (see 'bodyfit generate --help')");
            if (trim(next).empty())
                throw InputError("option '" + token + "' was given an empty value (see 'bodyfit generate --help')");
            token += "=" + next;
            ++i;
        }
        else if (!token.empty() && token.back() == '=' && isValueOption(token.substr(0, token.size() - 1)))
            throw InputError("option '" + token.substr(0, token.size() - 1) +
                             "' was given an empty value (see 'bodyfit generate --help')");
        tokens.push_back(token);
    }
    return tokens;
}

/** A path's file name without its last extension ("parts/flap.stl" -> "flap"). */
std::string stemOf(const std::string &path)
{
    const std::string file = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
    const auto dot = file.find_last_of('.');
    return dot == std::string::npos || dot == 0 ? file : file.substr(0, dot);
}

bool isBodyName(const std::string &name)
{
    return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](unsigned char c) {
               return std::isalnum(c) || c == '_' || c == '-' || c == '.';
           }) && name != "." && name != "..";
}

Role parseRole(const std::string &option, const std::string &text)
{
    for (const Role role : {Role::fluid, Role::wall, Role::solid})
        if (text == nameOf(role))
            return role;
    throw InputError(option + ": the role must be fluid, wall or solid, got " + quoted(text));
}

/** "NAME=VALUE" split at its first '='. */
std::pair<std::string, std::string> splitNamed(const std::string &option, const std::string &text, const std::string &what)
{
    const auto equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 >= text.size())
        throw InputError(option + " must be NAME=" + what + ", got " + quoted(text));
    return {trim(text.substr(0, equals)), trim(text.substr(equals + 1))};
}

std::vector<BodySpec> parseBodies(const std::vector<std::string> &meshes, const std::vector<std::string> &body_texts,
                                  const std::vector<std::string> &role_texts)
{
    std::vector<BodySpec> bodies;
    const auto add = [&](BodySpec body, const std::string &given_as) {
        if (!isBodyName(body.name))
            throw InputError(given_as + ": body name " + quoted(body.name) +
                             " must be 1 to 64 letters, digits, '_', '-' or '.' (it names the body's files)");
        for (const BodySpec &other : bodies)
            if (other.name == body.name)
                throw InputError("body name " + quoted(body.name) + " is given twice (" + given_as +
                                 "): every body of a set-up needs a name of its own (--body NAME=SHAPE)");
        bodies.push_back(body);
    };
    for (const std::string &mesh : meshes)
    {
        if (mesh.empty())
            throw InputError("MESH must name a file, got an empty string");
        BodySpec body;
        body.name = stemOf(mesh);
        body.shape = mesh;
        body.shape_is_path = true;
        add(body, "MESH " + quoted(mesh));
    }
    for (const std::string &text : body_texts)
    {
        const auto [name, shape] = splitNamed("--body", text, "SHAPE");
        BodySpec body;
        body.name = name;
        body.shape = shape;
        add(body, "--body " + quoted(text));
    }
    std::set<std::string> roled;
    for (const std::string &text : role_texts)
    {
        const auto named = splitNamed("--role", text, "ROLE");
        const std::string &name = named.first, &role = named.second;
        const auto body = std::find_if(bodies.begin(), bodies.end(), [&](const BodySpec &b) { return b.name == name; });
        if (body == bodies.end())
            throw InputError("--role " + quoted(text) + " names no body (the bodies are named by --body NAME=... or by "
                             "their mesh file's stem)");
        if (!roled.insert(name).second)
            throw InputError("--role gives body " + quoted(name) + " a role twice");
        body->role = parseRole("--role " + quoted(text), role);
    }
    return bodies;
}

/** "+x", "-y", "z", ...: a unit vector along an axis. */
std::array<double, 3> parseAxis(const std::string &option, const std::string &text)
{
    const std::string axis = trim(text);
    const bool minus = !axis.empty() && axis[0] == '-';
    const std::string letter = !axis.empty() && (axis[0] == '-' || axis[0] == '+') ? axis.substr(1) : axis;
    std::array<double, 3> direction{0.0, 0.0, 0.0};
    if (letter != "x" && letter != "y" && letter != "z")
        throw InputError(option + " must be an axis, +x, -x, +y, -y, +z or -z, got " + quoted(text));
    direction[letter[0] - 'x'] = minus ? -1.0 : 1.0;
    return direction;
}

std::vector<double> parseDomain(const std::string &option, const std::string &text)
{
    std::vector<double> corners;
    std::string::size_type start = 0;
    while (true)
    {
        const auto comma = text.find(',', start);
        corners.push_back(parseFiniteReal(option, text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    if (corners.size() != 6 || !(corners[0] < corners[3] && corners[1] < corners[4] && corners[2] < corners[5]))
        throw InputError(option + " must be X0,Y0,Z0,X1,Y1,Z1: the lower corner, then the upper one above it in every "
                         "coordinate, got " + quoted(text));
    return corners;
}

GenerateOptions parseGenerate(const std::vector<std::string> &tokens, bool &help_requested)
{
    po::options_description visible;
    std::string dx, scale, translate, steps, tolerance, seed, perturbation, threads, out, format, refinement;
    bool dry_run = false, quiet = false;
    std::vector<std::string> meshes, body_texts, role_texts;
    std::string smoothing_ratio, domain, up;
    visible.add_options()                                 //
        ("help,h", "")                                    //
        ("dx", po::value<std::string>(&dx))               //
        ("scale", po::value<std::string>(&scale))         //
        ("translate", po::value<std::string>(&translate)) //
        ("steps", po::value<std::string>(&steps))         //
        ("tolerance", po::value<std::string>(&tolerance)) //
        ("seed", po::value<std::string>(&seed))           //
        ("perturbation", po::value<std::string>(&perturbation)) //
        ("threads", po::value<std::string>(&threads))     //
        ("out", po::value<std::string>(&out))             //
        ("format", po::value<std::string>(&format))       //
        ("refinement", po::value<std::string>(&refinement)) //
        ("body", po::value<std::vector<std::string>>(&body_texts)) //
        ("role", po::value<std::vector<std::string>>(&role_texts)) //
        ("smoothing-ratio", po::value<std::string>(&smoothing_ratio)) //
        ("domain", po::value<std::string>(&domain))       //
        ("up", po::value<std::string>(&up))               //
        ("dry-run", po::bool_switch(&dry_run))            //
        ("quiet", po::bool_switch(&quiet))                //
        ("mesh", po::value<std::vector<std::string>>(&meshes));
    po::positional_options_description positional;
    positional.add("mesh", -1);

    po::variables_map values;
    try
    {
        // No abbreviations: "--dr" must not silently mean --dry-run.
        const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
        po::store(po::command_line_parser(tokens).options(visible).positional(positional).style(style).run(), values);
        po::notify(values);
    }
    catch (const po::error &e)
    {
        throw InputError(bodyfit::optionErrorMessage(e) + " (see 'bodyfit generate --help')");
    }
    GenerateOptions options;
    if (values.count("help"))
    {
        help_requested = true;
        return options;
    }

    if (meshes.size() == 1 && body_texts.empty())
    {
        options.mesh = meshes[0];
        if (options.mesh.empty())
            throw InputError("MESH must name a file, got an empty string");
    }
    else
        options.bodies = parseBodies(meshes, body_texts, role_texts);
    if (meshes.empty() && body_texts.empty())
        throw InputError("missing MESH: give the surface mesh file (.stl, .obj or .vtp) to fill, e.g. "
                         "'bodyfit generate part.stl --dx 0.5', or several bodies with --body NAME=SHAPE");
    if (options.bodies.empty() && !role_texts.empty())
        throw InputError("--role names a body of a set-up: give two or more meshes or --body options");
    if (options.bodies.size() == 1)
        throw InputError("one body given with --body: a set-up fitted together needs two or more bodies (one mesh "
                         "alone is filled by 'bodyfit generate MESH --dx DX')");

    if (!values.count("dx"))
        throw InputError("missing --dx: give the particle spacing, e.g. --dx 0.5 (in the mesh's units after --scale)");
    options.dx = parseFiniteReal("--dx", dx);
    if (!(options.dx > 0.0))
        throw InputError("--dx must be a positive finite number (the particle spacing), got " + quoted(dx));

    if (values.count("scale"))
    {
        options.scale = parseFiniteReal("--scale", scale);
        if (!(options.scale > 0.0))
            throw InputError("--scale must be a positive finite number, got " + quoted(scale));
    }
    if (values.count("translate"))
        options.translation = parseTriple("--translate", translate);

    if (values.count("steps") && values.count("tolerance"))
        throw InputError("--steps and --tolerance exclude each other: give a fixed number of steps or a "
                         "tolerance (with at most " + std::to_string(tolerance_step_limit) + " steps), not both");
    if (values.count("steps"))
    {
        const long long n = parseInteger("--steps", steps, std::numeric_limits<long long>::min(), 100000000);
        if (n < 0)
            throw InputError("--steps must not be negative, got " + quoted(steps));
        options.steps = static_cast<int>(n);
    }
    if (values.count("tolerance"))
    {
        options.tolerance = parseFiniteReal("--tolerance", tolerance);
        if (!(options.tolerance > 0.0))
            throw InputError("--tolerance must be a positive finite number (the mean interior residual to stop "
                             "at, e.g. 0.002), got " + quoted(tolerance));
    }
    if (values.count("seed"))
        options.seed = parseUnsigned("--seed", seed);
    if (values.count("perturbation"))
    {
        options.perturbation = parseFiniteReal("--perturbation", perturbation);
        if (!(options.perturbation >= 0.0 && options.perturbation <= 1.0))
            throw InputError("--perturbation must be between 0 and 1 (a fraction of dx), got " + quoted(perturbation));
    }
    if (values.count("threads"))
    {
        const long long n = parseInteger("--threads", threads, std::numeric_limits<long long>::min(), 4096);
        if (n < 0)
            throw InputError("--threads must be 0 (all cores) or positive, got " + quoted(threads));
        options.threads = static_cast<int>(n);
    }
    if (values.count("out"))
    {
        options.output = out;
        if (trim(out).empty())
            throw InputError("--out must name a folder, got " + quoted(out));
    }
    if (values.count("format"))
        options.formats = parseFormats("--format", format);
    if (values.count("refinement"))
        options.refinement = static_cast<int>(parseInteger("--refinement", refinement, 1, 8));
    if (values.count("smoothing-ratio"))
    {
        options.smoothing_ratio = parseFiniteReal("--smoothing-ratio", smoothing_ratio);
        if (!(options.smoothing_ratio >= 1.0 && options.smoothing_ratio <= 2.0))
            throw InputError("--smoothing-ratio must lie in [1, 2] (h / dx), got " + quoted(smoothing_ratio));
    }
    if (values.count("domain"))
        options.domain = parseDomain("--domain", domain);
    if (values.count("up"))
    {
        if (!options.severalBodies())
            throw InputError("--up says which way a set-up's fluids face their free surface: give two or more bodies");
        options.up = parseAxis("--up", up);
    }
    if (options.severalBodies())
    {
        if (options.tolerance > 0.0)
            throw InputError("--tolerance stops one body's relaxation at a residual; bodies fitted together relax for "
                             "--steps (default " + std::to_string(default_steps) + ")");
        if (options.perturbation > 0.5)
            throw InputError("--perturbation must be at most 0.5 for bodies fitted together (each lattice particle must "
                             "stay in its own cell's half), got " + quoted(perturbation));
    }
    options.dry_run = dry_run;
    options.quiet = quiet;
    return options;
}
} // namespace

std::string nameOf(Role role)
{
    switch (role)
    {
    case Role::fluid: return "fluid";
    case Role::wall: return "wall";
    case Role::solid: return "solid";
    }
    return "solid";
}

bool GenerateOptions::wantsFormat(const std::string &format) const
{
    return std::find(formats.begin(), formats.end(), format) != formats.end();
}

double parseFiniteReal(const std::string &option, const std::string &text)
{
    const std::string value = trim(text);
    if (value.empty())
        throw InputError(option + " needs a number, got an empty value");
    errno = 0;
    char *end = nullptr;
    const double result = std::strtod(value.c_str(), &end);
    if (end != value.c_str() + value.size())
        throw InputError(option + " must be a number, got " + quoted(text));
    if (!std::isfinite(result) || (errno == ERANGE && std::abs(result) > 1.0))
        throw InputError(option + " must be a finite number, got " + quoted(text));
    return result;
}

long long parseInteger(const std::string &option, const std::string &text, long long min, long long max)
{
    const std::string value = trim(text);
    if (value.empty())
        throw InputError(option + " needs a whole number, got an empty value");
    errno = 0;
    char *end = nullptr;
    const long long result = std::strtoll(value.c_str(), &end, 10);
    if (end != value.c_str() + value.size())
        throw InputError(option + " must be a whole number, got " + quoted(text));
    if (errno == ERANGE || result < min || result > max)
    {
        std::string range = "at most " + std::to_string(max);
        if (min != std::numeric_limits<long long>::min())
            range = "between " + std::to_string(min) + " and " + std::to_string(max);
        throw InputError(option + " must be " + range + ", got " + quoted(text));
    }
    return result;
}

std::uint64_t parseUnsigned(const std::string &option, const std::string &text)
{
    const std::string value = trim(text);
    if (value.empty() || !std::all_of(value.begin(), value.end(), [](unsigned char c) { return std::isdigit(c); }))
        throw InputError(option + " must be a whole number >= 0, got " + quoted(text));
    errno = 0;
    const unsigned long long result = std::strtoull(value.c_str(), nullptr, 10);
    if (errno == ERANGE)
        throw InputError(option + " must be below 2^64, got " + quoted(text));
    return static_cast<std::uint64_t>(result);
}

std::array<double, 3> parseTriple(const std::string &option, const std::string &text)
{
    std::vector<std::string> fields;
    std::string::size_type start = 0;
    while (true)
    {
        const auto comma = text.find(',', start);
        fields.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    const std::string expected = option + " must be X,Y,Z: three finite numbers separated by commas, got " + quoted(text);
    if (fields.size() != 3)
        throw InputError(expected);
    std::array<double, 3> result{};
    for (int d = 0; d < 3; ++d)
    {
        try
        {
            result[d] = parseFiniteReal(option, fields[d]);
        }
        catch (const InputError &)
        {
            throw InputError(expected);
        }
    }
    return result;
}

std::vector<std::string> parseFormats(const std::string &option, const std::string &text)
{
    std::vector<std::string> formats;
    std::string::size_type start = 0;
    while (start <= text.size())
    {
        const auto comma = text.find(',', start);
        std::string name = trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
        if (name.empty())
            throw InputError(option +
                             " must list output formats separated by commas (vtp, csv, reload, ply, h5part, sphinxsys, pysph), got " +
                             quoted(text));
        if (std::find(std::begin(kFormats), std::end(kFormats), name) == std::end(kFormats))
            throw InputError("unknown output format " + quoted(name) + " in " + option +
                             " (known formats: vtp, csv, reload, ply, h5part, sphinxsys, pysph)");
        if (std::find(formats.begin(), formats.end(), name) == formats.end())
            formats.push_back(name);
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    return formats;
}

Command parseCommandLine(int argc, const char *const argv[])
{
    Command command;
    if (argc < 2)
        throw InputError("missing subcommand: usage is 'bodyfit generate MESH --dx DX [options]' (see 'bodyfit --help')");
    const std::string first = argv[1] ? argv[1] : "";
    if (first == "--help" || first == "-h" || first == "help")
    {
        if (argc > 2 && std::string(argv[2] ? argv[2] : "") == "generate")
            command.kind = Command::generate_help;
        else
            command.kind = Command::help;
        return command;
    }
    if (first == "--version" || first == "-V")
    {
        command.kind = Command::version;
        return command;
    }
    if (first != "generate")
    {
        if (!first.empty() && first[0] == '-')
            throw InputError("unknown option " + quoted(first) +
                             " (expected a subcommand: 'bodyfit generate MESH --dx DX'; see 'bodyfit --help')");
        throw InputError("unknown subcommand " + quoted(first) + " (the subcommand is 'generate'; see 'bodyfit --help')");
    }
    bool help_requested = false;
    command.generate_options = parseGenerate(joinValues(argc, argv, 2), help_requested);
    command.kind = help_requested ? Command::generate_help : Command::generate;
    return command;
}

std::string versionNumber() { return BODYFIT_VERSION; }
std::string versionText() { return "bodyfit " + versionNumber() + "\n"; }

namespace
{
const char *const kExitStatusText = "Exit status:\n"
                                    "  0  success (for --dry-run: the mesh was read and the estimate printed)\n"
                                    "  2  bad usage or bad input: unknown subcommand or option, an impossible value,\n"
                                    "     an unreadable or corrupt mesh, an output folder that cannot be made, or a\n"
                                    "     run that would not fit in memory; the message names the problem\n"
                                    "  3  internal error (a bug: please report it with the command line)\n"
                                    "  4  finished and wrote its files, but the result is degraded: the mesh stays\n"
                                    "     open where its holes are too large to close (summary.json: degraded_because,\n"
                                    "     mesh.open_holes)\n"
                                    "  130, 143  interrupted by SIGINT or SIGTERM; no partial output file is left\n";
}

std::string mainHelpText()
{
    return std::string("bodyfit: body-fitted SPH particles from a CAD surface (CAD-BPG method)\n"
                       "\n"
                       "Usage:\n"
                       "  bodyfit generate MESH --dx DX [options]   fill MESH with relaxed particles\n"
                       "  bodyfit generate --body NAME=SHAPE ...    several bodies relaxed together\n"
                       "  bodyfit generate --help                   the options of generate\n"
                       "  bodyfit --help                            this text\n"
                       "  bodyfit --version                         the version\n"
                       "\n"
                       "generate reads a closed surface mesh (.stl, .obj, .vtp), builds its level set,\n"
                       "puts one particle in every lattice cell of size DX inside, perturbs them and\n"
                       "relaxes them into a body-fitted, isotropic distribution; it writes the particles,\n"
                       "the diagnostics history and summary.json into the output folder.\n"
                       "\n") +
           kExitStatusText;
}

std::string generateHelpText()
{
    return std::string(
               "Usage: bodyfit generate MESH --dx DX [options]\n"
               "       bodyfit generate MESH MESH ... | --body NAME=SHAPE ... --dx DX [options]\n"
               "\n"
               "Fills the closed surface MESH (.stl, .obj or .vtp) with particles at spacing DX and\n"
               "relaxes them onto the surface. The domain is the mesh's bounding box (after --scale\n"
               "and --translate) grown by 4 DX on every side.\n"
               "\n"
               "Options:\n"
               "  --dx DX             particle spacing (required; > 0, in mesh units after --scale)\n"
               "  --scale S           multiply the mesh coordinates by S (> 0; default 1)\n"
               "  --translate X,Y,Z   then add this offset (default 0,0,0)\n"
               "  --steps N           relaxation steps (>= 0; default 200)\n"
               "  --tolerance T       instead of --steps: stop once the mean interior residual\n"
               "                      |sum V grad W| dx is below T (> 0), after at most 2000 steps\n"
               "  --seed S            seed of the random initial perturbation (default 1)\n"
               "  --perturbation F    perturbation amplitude as a fraction of DX (0..1; default 0.25)\n"
               "  --threads N         worker threads (0: all cores; default 0)\n"
               "  --out DIR           output folder, made if missing (default bodyfit_output)\n"
               "  --format LIST       particle files to write, comma-separated from vtp, csv,\n"
               "                      reload, ply, h5part, sphinxsys, pysph (default\n"
               "                      vtp,csv,reload); sphinxsys: NAME_rld.xml, the reload file a\n"
               "                      SPHinXsys case starts a body from; pysph: the .hdf5 file\n"
               "                      pysph.solver.utils.load reads, a particle array per body\n"
               "  --refinement K      level-set node spacing DX/K (1..8; default 2 where parts\n"
               "                      are thinner than 3 DX, else 1)\n"
               "  --smoothing-ratio R h / DX of the relaxation's kernel (1..2; default 1.05)\n"
               "  --dry-run           read the mesh, print its bounding box, triangle count,\n"
               "                      enclosed volume, the expected particle count (volume / DX^3)\n"
               "                      and a peak-memory estimate, then exit; writes nothing\n"
               "  --quiet             no progress output on stderr\n"
               "  -h, --help          this text\n"
               "\n"
               "Output (in DIR): particles.vtp, particles.csv, particles.reload, particles.ply,\n"
               "particles.h5part (as chosen by --format), history.csv (diagnostics every ~10 % of\n"
               "the steps) and summary.json (written last). Every file is written to a temporary\n"
               "name and renamed when whole. A summary is printed on stdout; progress goes to\n"
               "stderr (a bar on a terminal, a line every ~10 % of the steps otherwise).\n"
               "\n"
               "Several bodies (a set-up: water, tank, flap, ...), relaxed together so that they\n"
               "meet without gaps or overlaps:\n"
               "  bodyfit generate MESH MESH ... --dx DX     a body per mesh, named by its stem\n"
               "  --body NAME=SHAPE   a body filling SHAPE: meshes, other bodies' names, boxes and\n"
               "                      shells, added and subtracted (\"+\" and \"-\" between spaces):\n"
               "                        --body \"Water=tank_inside.stl - Flap\"\n"
               "                        --body \"Tank=shell(0.12, tank_inside.stl) - box(X0,Y0,Z0,X1,Y1,Z1)\"\n"
               "                      lengths in the meshes' units, moved by --scale and --translate\n"
               "  --role NAME=ROLE    fluid, wall or solid (default solid); walls and solids keep\n"
               "                      their surface normals; a wall must hold every particle layer\n"
               "                      a fluid beside it reaches (a thinner solid is a warning)\n"
               "  --domain X0,Y0,Z0,X1,Y1,Z1  the lattice's and cell lists' box (default the bodies'\n"
               "                      box grown by 4 DX): a case program's own domain gives its\n"
               "                      particles bit for bit\n"
               "  --up AXIS           +x, -x, +y, -y, +z or -z: against gravity. A fluid's surface\n"
               "                      with no wall or solid beside it must then face up (a free\n"
               "                      surface), or the set-up is refused as leaking\n"
               "  They relax for --steps (default 200; no --tolerance); each body's particles go to\n"
               "  NAME.vtp, NAME.csv, ... as --format says, with bodies.pvd (ParaView) and\n"
               "  summary.json: each body against its own shape, and every interface (the gap to\n"
               "  the body across it, particles inside it, the closest pair). Bodies that overlap\n"
               "  by more than DX, lie apart from all others, or whose meshes are open are refused\n"
               "  before anything is relaxed.\n"
               "\n") +
           kExitStatusText;
}
} // namespace bodyfit_cli
