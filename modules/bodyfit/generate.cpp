#include "generate.h"
#include "json_writer.h"
#include "progress.h"

#include "atomic_file.h"
#include "bodyfit.h"
#include "memory_estimate.h"
#include "particle_ply.h"
#include "thin_feature_detection.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace bodyfit_cli
{
using namespace bodyfit;

namespace
{
// ---------------------------------------------------------------------------------------------
// Interrupts: nothing is lost by ending at once, except while a file is written.
std::atomic<int> g_pending_signal{0};
std::atomic<bool> g_writing_files{false};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

void onInterrupt(int signal_number)
{
    if (g_writing_files.load())
    {
        g_pending_signal.store(signal_number);
        return;
    }
    static const char message[] = "\nbodyfit: interrupted\n";
    [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, message, sizeof(message) - 1);
    ::_exit(128 + signal_number);
}

/** While alive, SIGINT/SIGTERM are held; throwIfInterrupted() turns a held one into Interrupted. */
class WritingFiles
{
  public:
    WritingFiles() { g_writing_files.store(true); }
    ~WritingFiles() { g_writing_files.store(false); }
    void throwIfInterrupted() const
    {
        if (const int signal_number = g_pending_signal.load())
            throw Interrupted(signal_number);
    }
};

// ---------------------------------------------------------------------------------------------
MeshFacts describeMesh(const TriangleMeshShape &shape, const std::string &path)
{
    MeshFacts facts;
    facts.path = path;
    facts.triangles = shape.numberOfTriangles();
    facts.box = shape.boundingBox();
    facts.enclosed_volume = shape.enclosedVolume();
    const SurfaceMesh &surface = shape.surface();
    facts.surface_area = 0.0;
    for (const auto &t : surface.triangles)
        facts.surface_area +=
            0.5 * (surface.vertices[t[1]] - surface.vertices[t[0]]).cross(surface.vertices[t[2]] - surface.vertices[t[0]]).norm();
    facts.warnings = shape.repairReport().warnings();
    return facts;
}

/** A FIFO or a device as MESH would block the reader: only regular files are read. */
void requireRegularFile(const std::string &path)
{
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (error || !std::filesystem::exists(status))
        return; // the reader names a missing or inaccessible file
    if (std::filesystem::is_directory(status))
        throw InputError("mesh '" + path + "' is a directory, not a mesh file");
    if (!std::filesystem::is_regular_file(status))
        throw InputError("mesh '" + path + "' is not a regular file (a pipe or device cannot be read as a mesh)");
}

std::string stemOf(const std::string &path)
{
    const std::string stem = std::filesystem::path(path).stem().string();
    return stem.empty() ? std::string("body") : stem;
}

// ---------------------------------------------------------------------------------------------
// Text output.
std::string formatG(double value, int digits = 6)
{
    char text[64];
    std::snprintf(text, sizeof(text), "%.*g", digits, value);
    return text;
}

std::string formatVector(const Vecd &v)
{
    std::string text;
    for (int d = 0; d < Dimensions; ++d)
        text += (d ? " " : "") + formatG(v[d]);
    return text;
}

std::string formatBytes(double bytes)
{
    char text[64];
    if (!std::isfinite(bytes))
        return "unbounded";
    if (bytes < 1.0e6)
        std::snprintf(text, sizeof(text), "%.3g kB", bytes / 1.0e3);
    else if (bytes < 1.0e9)
        std::snprintf(text, sizeof(text), "%.3g MB", bytes / 1.0e6);
    else
        std::snprintf(text, sizeof(text), "%.3g GB", bytes / 1.0e9);
    return text;
}

void line(std::ostream &out, const std::string &name, const std::string &value)
{
    char text[64];
    std::snprintf(text, sizeof(text), "  %-30s ", name.c_str());
    out << text << value << "\n";
}

void printMeshFacts(std::ostream &out, const MeshFacts &mesh)
{
    line(out, "mesh", mesh.path);
    line(out, "triangles", std::to_string(mesh.triangles));
    line(out, "bounding box lower", formatVector(mesh.box.lower));
    line(out, "bounding box upper", formatVector(mesh.box.upper));
    line(out, "bounding box size", formatVector(mesh.box.size()));
    line(out, "enclosed volume", formatG(mesh.enclosed_volume));
    for (const auto &warning : mesh.warnings)
        line(out, "mesh warning", warning);
}

void printDryRun(std::ostream &out, const GenerateOptions &options, const MeshFacts &mesh, const RunEstimate &estimate,
                 double read_seconds)
{
    out << "bodyfit generate --dry-run: the mesh was read; nothing is generated or written\n";
    printMeshFacts(out, mesh);
    line(out, "surface area", formatG(mesh.surface_area));
    line(out, "dx", formatG(options.dx));
    line(out, "expected particles", formatG(std::round(estimate.expected_particles), 15) +
                                        "  (enclosed volume / dx^3 = " + formatG(estimate.expected_particles) + ")");
    line(out, "lattice cells in the box", formatG(estimate.lattice_cells) + "  (the most particles there can be)");
    line(out, "level-set spacing", formatG(options.dx / options.refinement) + "  (dx / " +
                                       std::to_string(options.refinement) + ")");
    line(out, "estimated peak memory",
         formatBytes(estimate.peakBytes()) + "  (particles " + formatBytes(estimate.particle_bytes) + " at " +
             formatG(estimated_bytes_per_particle) + " B each, level set " + formatBytes(estimate.level_set_bytes) + ")");
    line(out, "memory in use (mesh read)", formatBytes(peakResidentMemoryBytes()));
    line(out, "memory available", formatBytes(availableMemoryBytes()));
    line(out, "relaxation steps", options.tolerance > 0.0
                                      ? "until the interior residual < " + formatG(options.tolerance) + ", at most " +
                                            std::to_string(tolerance_step_limit)
                                      : std::to_string(options.steps));
    line(out, "reading the mesh took", formatG(read_seconds, 3) + " s");
    if (estimate.expected_particles < 1.0)
        out << "  warning: dx is larger than the body: no lattice cell centre may fall inside it\n";
}

// ---------------------------------------------------------------------------------------------
// summary.json
void jsonVector(JsonWriter &json, const std::string &name, const Vecd &v)
{
    json.key(name).beginArray();
    for (int d = 0; d < Dimensions; ++d)
        json.value(double(v[d]));
    json.endArray();
}

void jsonDiagnostics(JsonWriter &json, const std::string &name, const RelaxationDiagnostics &d)
{
    json.key(name).beginObject();
    json.member("step", d.step);
    json.member("particles", std::uint64_t(d.particles));
    json.member("surface_particles", std::uint64_t(d.surface_particles));
    json.member("interior_particles", std::uint64_t(d.interior_particles));
    json.member("D_avg", d.surface_distance);
    json.member("residual_interior", d.residual_interior);
    json.member("residual_surface", d.residual_surface);
    json.member("spacing_mean", d.spacing_mean);
    json.member("spacing_std_over_mean", d.spacing_relative_std);
    json.member("spacing_min", d.spacing_min);
    json.member("max_acceleration", d.max_acceleration);
    json.member("kinetic_energy", d.kinetic_energy);
    json.member("particles_outside_level_set", std::uint64_t(d.particles_outside));
    json.endObject();
}

struct RunRecord
{
    const GenerateOptions *options = nullptr;
    MeshFacts mesh;
    RunEstimate estimate;
    BoundingBox domain;
    std::size_t particles = 0;
    int steps_run = 0;
    bool converged = false;
    std::size_t outside_mesh = 0;
    int threads = 0;
    double read_seconds = 0, level_set_seconds = 0, generation_seconds = 0, relaxation_seconds = 0,
           output_seconds = 0, total_seconds = 0;
    double level_set_bytes = 0;
    const DiagnosticsHistory *history = nullptr;
    std::vector<std::pair<std::string, std::string>> files; // what, file name in the output folder
};

void writeSummaryJson(const std::string &path, const RunRecord &run)
{
    const GenerateOptions &o = *run.options;
    AtomicFileWriter file(path);
    JsonWriter json(file.stream());
    json.beginObject();
    json.member("bodyfit_version", versionNumber());
    json.key("mesh").beginObject();
    json.member("path", run.mesh.path);
    json.member("triangles", std::uint64_t(run.mesh.triangles));
    json.key("bounding_box").beginObject();
    jsonVector(json, "lower", run.mesh.box.lower);
    jsonVector(json, "upper", run.mesh.box.upper);
    json.endObject();
    json.member("enclosed_volume", run.mesh.enclosed_volume);
    json.key("warnings").beginArray();
    for (const auto &warning : run.mesh.warnings)
        json.value(warning);
    json.endArray();
    json.endObject();

    json.key("options").beginObject();
    json.member("dx", o.dx);
    json.member("scale", o.scale);
    json.key("translate").beginArray();
    for (double t : o.translation)
        json.value(t);
    json.endArray();
    json.key("steps");
    if (o.tolerance > 0.0)
        json.null();
    else
        json.value(o.steps);
    json.key("tolerance");
    if (o.tolerance > 0.0)
        json.value(o.tolerance);
    else
        json.null();
    json.member("seed", std::uint64_t(o.seed));
    json.member("perturbation", o.perturbation);
    json.member("refinement", o.refinement);
    json.member("threads", o.threads);
    json.member("out", o.output);
    json.key("format").beginArray();
    for (const auto &format : o.formats)
        json.value(format);
    json.endArray();
    json.endObject();

    json.key("domain").beginObject();
    jsonVector(json, "lower", run.domain.lower);
    jsonVector(json, "upper", run.domain.upper);
    json.endObject();
    json.member("particles", std::uint64_t(run.particles));
    json.member("expected_particles", run.estimate.expected_particles);
    json.member("steps_run", run.steps_run);
    json.member("converged", run.converged);
    json.member("particles_outside_mesh", std::uint64_t(run.outside_mesh));
    json.member("threads_used", run.threads);

    json.key("timings_s").beginObject();
    json.member("read_mesh", run.read_seconds);
    json.member("level_set", run.level_set_seconds);
    json.member("generation", run.generation_seconds);
    json.member("relaxation", run.relaxation_seconds);
    json.member("output", run.output_seconds);
    json.member("total", run.total_seconds);
    json.endObject();
    json.member("particle_steps_per_second",
                run.relaxation_seconds > 0 ? double(run.particles) * run.steps_run / run.relaxation_seconds : 0.0);

    json.key("memory_bytes").beginObject();
    json.member("estimated_peak", run.estimate.peakBytes());
    json.member("level_set", run.level_set_bytes);
    json.member("peak_resident", peakResidentMemoryBytes());
    json.endObject();

    json.key("diagnostics").beginObject();
    jsonDiagnostics(json, "start", run.history->rows().front());
    jsonDiagnostics(json, "end", run.history->rows().back());
    json.endObject();

    json.key("files").beginObject();
    for (const auto &[what, name] : run.files)
        json.member(what, name);
    json.endObject();
    json.endObject();
    file.commit();
}

void printSummary(std::ostream &out, const RunRecord &run, const std::string &folder)
{
    out << "bodyfit generate: done\n";
    printMeshFacts(out, run.mesh);
    line(out, "domain lower", formatVector(run.domain.lower));
    line(out, "domain upper", formatVector(run.domain.upper));
    line(out, "dx", formatG(run.options->dx));
    if (run.options->tolerance > 0.0)
        line(out, "tolerance", formatG(run.options->tolerance) +
                                   (run.converged ? "  (reached)" : "  (not reached in the step limit)"));
    line(out, "threads", std::to_string(run.threads));
    const double steps = run.steps_run;
    printRunSummary(out,
                    {{"particles", double(run.particles)},
                     {"expected (volume / dx^3)", run.estimate.expected_particles},
                     {"relaxation steps", steps},
                     {"reading the mesh [s]", run.read_seconds},
                     {"level set [s]", run.level_set_seconds},
                     {"particle generation [s]", run.generation_seconds},
                     {"relaxation [s]", run.relaxation_seconds},
                     {"writing files [s]", run.output_seconds},
                     {"total [s]", run.total_seconds},
                     {"particle-steps per second",
                      run.relaxation_seconds > 0 ? double(run.particles) * steps / run.relaxation_seconds : 0.0},
                     {"particles outside the mesh", double(run.outside_mesh)},
                     {"estimated peak memory [MB]", run.estimate.peakBytes() / 1.0e6},
                     {"peak resident memory [MB]", peakResidentMemoryBytes() / 1.0e6}},
                    run.history->rows().front(), run.history->rows().back());
    out << "\n  files in " << folder << ":";
    for (const auto &[what, name] : run.files)
        out << " " << name;
    out << "\n";
}
} // namespace

// ---------------------------------------------------------------------------------------------
RunEstimate estimateRun(const MeshFacts &mesh, double dx, int refinement)
{
    RunEstimate estimate;
    const double cell_volume = std::pow(dx, Dimensions);
    estimate.expected_particles = std::abs(mesh.enclosed_volume) / cell_volume;
    estimate.lattice_cells = latticeCellsInBox(mesh.box, dx);
    estimate.particle_bytes = estimate.expected_particles * estimated_bytes_per_particle;

    // The level set as LevelSet builds it: a flag per block of block_size^d nodes over the box grown
    // by the band, and phi, gradient and a flag at every node of the blocks within the band.
    const double spacing = dx / refinement, band = 4.0 * dx;
    const double block_length = LevelSet::block_size * spacing;
    const double half_diagonal = 0.5 * block_length * std::sqrt(double(Dimensions));
    const double margin = band + 2.0 * spacing;
    double total_blocks = 1.0, nodes_per_block = 1.0;
    for (int d = 0; d < Dimensions; ++d)
    {
        total_blocks *= (mesh.box.size()[d] + 2.0 * margin) / block_length + 2.0;
        nodes_per_block *= LevelSet::block_size;
    }
    const double shell_thickness = 2.0 * (band + half_diagonal) + block_length;
    const double band_blocks =
        std::min(total_blocks, mesh.surface_area * shell_thickness / std::pow(block_length, Dimensions));
    // And the missing-neighbour integral: a vector per node of the band blocks within a cut-off
    // (2.1 dx) of the surface, on its inside.
    const double integral_shell = 2.1 * dx + 2.0 * half_diagonal + block_length;
    const double integral_blocks =
        std::min(band_blocks, mesh.surface_area * integral_shell / std::pow(block_length, Dimensions));
    estimate.level_set_bytes = total_blocks * (sizeof(int) + 1.0) +
                               band_blocks * (nodes_per_block * LevelSet::bytes_per_node + sizeof(std::size_t) + sizeof(long)) +
                               integral_blocks * nodes_per_block * sizeof(LevelSet::StoredVector);
    if (!std::isfinite(estimate.level_set_bytes)) // a box or dx beyond double range: no machine has that memory
        estimate.level_set_bytes = std::numeric_limits<double>::infinity();
    return estimate;
}

void installInterruptHandlers()
{
    struct sigaction action = {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

int runGenerate(const GenerateOptions &given, std::ostream &out, std::ostream &err)
{
    GenerateOptions options = given; // with the level-set refinement decided once the mesh is read
    Timer total_timer, timer;
    std::unique_ptr<tbb::global_control> thread_limit;
    if (options.threads > 0)
        thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                             static_cast<std::size_t>(options.threads));
    const int threads =
        static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    const double dx = options.dx;
    Progress progress(err, Progress::chooseMode(options.quiet), options.stepLimit(), options.tolerance > 0.0);

    // 1. The surface mesh.
    requireRegularFile(options.mesh);
    const Vec3d translation(options.translation[0], options.translation[1], options.translation[2]);
    const auto mesh = TriangleMeshShape::fromFile(options.mesh, translation, options.scale);
    RunRecord run;
    run.options = &options;
    run.threads = threads;
    run.read_seconds = timer.lap();
    run.mesh = describeMesh(*mesh, options.mesh);
    const std::string thin_parts = thinRegionWarning(findThinRegions(*mesh, dx, 4.0 * dx), dx);
    if (!thin_parts.empty())
        run.mesh.warnings.push_back(thin_parts);
    // Walls and struts a few dx thick need level-set nodes closer than dx to keep both sides
    // apart (the stents: 3 to 4 dx across); thicker bodies do as well with nodes at dx.
    if (options.refinement == 0)
        options.refinement = !thin_parts.empty() || !findThinRegions(*mesh, 3.0 * dx, 4.0 * dx).empty() ? 2 : 1;
    if (run.mesh.box.isEmpty() || !run.mesh.box.lower.allFinite() || !run.mesh.box.upper.allFinite())
        throw InputError("mesh '" + options.mesh + "' has coordinates that are not finite after --scale " +
                         formatG(options.scale) + " and --translate (choose a smaller scale or offset)");
    run.domain = run.mesh.box.expanded(4.0 * dx);
    if (!run.domain.lower.allFinite() || !run.domain.upper.allFinite())
        throw InputError("--dx " + formatG(dx) + " is too large: the domain (the mesh's box grown by 4 dx) is not finite");
    run.estimate = estimateRun(run.mesh, dx, options.refinement);
    const std::string name = stemOf(options.mesh);
    std::ostringstream what;
    what.precision(3);
    what << "about " << run.estimate.expected_particles << " particles at dx = " << dx << " and their level set";

    if (options.dry_run)
    {
        printDryRun(out, options, run.mesh, run.estimate, run.read_seconds);
        out.flush();
        requireMemory(run.estimate.peakBytes(), what.str());
        requireMemoryForParticles(run.mesh.box, dx, name);
        line(out, "fits in memory", "yes");
        return exit_success;
    }
    requireMemory(run.estimate.peakBytes(), what.str());
    progress.note("read " + options.mesh + ": " + std::to_string(run.mesh.triangles) + " triangles in " +
                  formatG(run.read_seconds, 3) + " s");
    for (const auto &warning : run.mesh.warnings)
        progress.note("mesh: " + warning);

    // 2. The system and the narrow-band level set.
    SPHSystem system(run.domain, dx);
    system.setOutputFolder(options.output);
    timer.lap();
    auto shape = std::make_shared<LevelSetShape>(mesh, dx, options.refinement);
    run.level_set_seconds = timer.lap();
    run.level_set_bytes = double(shape->levelSet().memoryBytes());
    progress.note("level set: " + formatBytes(run.level_set_bytes) + " in " + formatG(run.level_set_seconds, 3) + " s");

    // 3. Lattice particles inside the body, perturbed.
    SPHBody body(system, name, shape);
    generateLatticeParticles(body);
    perturbPositions(body.particles(), options.perturbation * dx, options.seed);
    run.generation_seconds = timer.lap();
    run.particles = body.particles().size();
    progress.note(std::to_string(run.particles) + " particles (expected " +
                  formatG(std::round(run.estimate.expected_particles), 15) + ") in " +
                  formatG(run.generation_seconds, 3) + " s");

    // 4.-6. Relaxation, measured at the start, every ~10 % of the steps and at the end.
    InnerRelation inner(body);
    RelaxationStep relaxation(inner);
    DiagnosticsHistory history;
    history.add(measureRelaxation(inner, 0, 0.0));
    const int limit = options.stepLimit();
    const int every = Progress::milestoneInterval(limit);
    double d_avg = history.rows().back().surface_distance;
    progress.restartClock();
    run.converged = options.tolerance > 0.0 && history.rows().back().residual_interior < options.tolerance;
    for (int step = 1; step <= limit && !run.converged; ++step)
    {
        relaxation.exec();
        double residual = relaxation.interiorResidual();
        run.steps_run = step;
        run.converged = options.tolerance > 0.0 && residual < options.tolerance;
        const bool milestone = step % every == 0 || step == limit || run.converged;
        if (milestone)
        {
            history.add(measureRelaxation(inner, step, relaxation.lastTimeStep()));
            d_avg = history.rows().back().surface_distance;
            residual = history.rows().back().residual_interior;
        }
        progress.step(step, d_avg, residual, milestone);
    }
    run.relaxation_seconds = timer.lap();
    progress.finish();
    if (options.tolerance > 0.0)
        progress.note(run.converged ? "converged after " + std::to_string(run.steps_run) + " steps"
                                    : "tolerance not reached in " + std::to_string(limit) + " steps");

    // Particles checked against the mesh itself, not its level set.
    const auto &positions = body.particles().positions();
    std::vector<char> outside(positions.size(), 0);
    tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t i) { outside[i] = !mesh->contains(positions[i]); });
    for (char o : outside)
        run.outside_mesh += o;

    // Output: each file whole or absent; summary.json last.
    {
        WritingFiles writing;
        const auto writeFile = [&](const std::string &what, const std::string &file_name, const auto &writer) {
            writer(system.outputPath(file_name));
            run.files.emplace_back(what, file_name);
            writing.throwIfInterrupted();
        };
        const BaseParticles &particles = body.particles();
        for (const std::string &format : options.formats)
        {
            if (format == "vtp")
                writeFile("vtp", "particles.vtp", [&](const std::string &p) { writeParticlesVtp(p, particles); });
            else if (format == "csv")
                writeFile("csv", "particles.csv", [&](const std::string &p) { writeParticlesCsv(p, particles); });
            else if (format == "reload")
                writeFile("reload", "particles.reload", [&](const std::string &p) { writeReloadFile(p, particles); });
            else if (format == "ply")
                writeFile("ply", "particles.ply", [&](const std::string &p) { writeParticlesPly(p, particles); });
            else
                throw std::logic_error("format '" + format + "' passed the option check but has no writer");
        }
        writeFile("history", "history.csv", [&](const std::string &p) { history.writeCsv(p); });
        run.output_seconds = timer.lap();
        run.total_seconds = total_timer.lap();
        run.history = &history;
        run.files.emplace_back("summary", "summary.json");
        writeSummaryJson(system.outputPath("summary.json"), run);
        writing.throwIfInterrupted();
    }
    printSummary(out, run, options.output);
    return exit_success;
}
} // namespace bodyfit_cli
