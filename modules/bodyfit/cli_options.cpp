#include "cli_options.h"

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
const char *const kFormats[] = {"vtp", "csv", "reload", "ply", "h5part"};

// Options that take a value: "--name VALUE" is joined into "--name=VALUE" before boost sees it, so
// that values starting with '-' (--translate -5,0,0, --steps -1) reach our own checks.
const char *const kValueOptions[] = {"--dx",      "--scale",        "--translate", "--steps",
                                     "--tolerance", "--seed",       "--perturbation", "--threads",
                                     "--out",     "--format",       "--refinement"};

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

GenerateOptions parseGenerate(const std::vector<std::string> &tokens, bool &help_requested)
{
    po::options_description visible;
    std::string dx, scale, translate, steps, tolerance, seed, perturbation, threads, out, format, refinement;
    bool dry_run = false, quiet = false;
    std::vector<std::string> meshes;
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
        throw InputError(std::string(e.what()) + " (see 'bodyfit generate --help')");
    }
    GenerateOptions options;
    if (values.count("help"))
    {
        help_requested = true;
        return options;
    }

    if (meshes.empty())
        throw InputError("missing MESH: give the surface mesh file (.stl, .obj or .vtp) to fill, e.g. "
                         "'bodyfit generate part.stl --dx 0.5'");
    if (meshes.size() > 1)
        throw InputError("more than one MESH given (" + quoted(meshes[0]) + ", " + quoted(meshes[1]) +
                         "): bodyfit generate fills one mesh per run");
    options.mesh = meshes[0];
    if (options.mesh.empty())
        throw InputError("MESH must name a file, got an empty string");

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
    options.dry_run = dry_run;
    options.quiet = quiet;
    return options;
}
} // namespace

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
                             " must list output formats separated by commas (vtp, csv, reload, ply, h5part), got " +
                             quoted(text));
        if (std::find(std::begin(kFormats), std::end(kFormats), name) == std::end(kFormats))
            throw InputError("unknown output format " + quoted(name) + " in " + option +
                             " (known formats: vtp, csv, reload, ply, h5part)");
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
               "                      reload, ply, h5part (default vtp,csv,reload)\n"
               "  --refinement K      level-set node spacing DX/K (1..8; default 2 where parts\n"
               "                      are thinner than 3 DX, else 1)\n"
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
               "\n") +
           kExitStatusText;
}
} // namespace bodyfit_cli
