#include "generate.h"
#include "body_generation.h"
#include "file_checksum.h"
#include "json_writer.h"
#include "output_folder.h"
#include "progress.h"
#include "summary_json.h"

#include "atomic_file.h"
#include "bodyfit.h"
#include "memory_estimate.h"
#include "particle_h5part.h"
#include "particle_ply.h"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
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
    OutputFolder::removeEmptyFoldersOnSignal(); // nothing was written into them yet
    static const char message[] = "\nbodyfit: interrupted\n";
    [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, message, sizeof(message) - 1);
    ::_exit(128 + signal_number);
}

// ---------------------------------------------------------------------------------------------
// Text output.

void printMeshFacts(std::ostream &out, const MeshFacts &mesh)
{
    summaryLine(out, "mesh", mesh.path);
    summaryLine(out, "triangles", std::to_string(mesh.triangles));
    summaryLine(out, "bounding box lower", vectorText(mesh.box.lower));
    summaryLine(out, "bounding box upper", vectorText(mesh.box.upper));
    summaryLine(out, "bounding box size", vectorText(mesh.box.size()));
    summaryLine(out, "enclosed volume", formatG(mesh.enclosed_volume));
    for (const auto &warning : mesh.warnings)
        summaryLine(out, "mesh warning", warning);
}

void printDryRun(std::ostream &out, const GenerateOptions &options, const MeshFacts &mesh, const RunEstimate &estimate,
                 double read_seconds)
{
    out << "bodyfit generate --dry-run: the mesh was read; nothing is generated or written\n";
    printMeshFacts(out, mesh);
    summaryLine(out, "surface area", formatG(mesh.surface_area));
    summaryLine(out, "dx", formatG(options.dx));
    summaryLine(out, "expected particles", formatG(std::round(estimate.expected_particles), 15) +
                                               "  (enclosed volume / dx^3 = " + formatG(estimate.expected_particles) + ")");
    summaryLine(out, "lattice cells in the box", formatG(estimate.lattice_cells) + "  (the most particles there can be)");
    summaryLine(out, "level-set spacing", formatG(options.dx / options.refinement) + "  (dx / " +
                                              std::to_string(options.refinement) + ")");
    summaryLine(out, "estimated peak memory",
                formatBytes(estimate.peakBytes()) + "  (the mesh as read " + formatBytes(estimate.mesh_bytes) + ", particles " +
                    formatBytes(estimate.particle_bytes) + " at " + formatG(relaxationBytesPerParticle(smoothingRatioOf(options)), 4) + " B each, level set " +
                    formatBytes(estimate.level_set_bytes) + ")");
    summaryLine(out, "memory available", formatBytes(availableMemoryBytes()));
    summaryLine(out, "relaxation steps", options.tolerance > 0.0
                                             ? "until the interior residual < " + formatG(options.tolerance) + ", at most " +
                                                   std::to_string(tolerance_step_limit)
                                             : std::to_string(options.steps));
    summaryLine(out, "reading the mesh took", formatG(read_seconds, 3) + " s");
    if (estimate.expected_particles < 1.0)
        out << "  warning: dx is larger than the body: no lattice cell centre may fall inside it\n";
}

// ---------------------------------------------------------------------------------------------
// summary.json

void jsonDiagnostics(JsonWriter &json, const std::string &name, const RelaxationDiagnostics &d)
{
    json.key(name).beginObject();
    forEachDiagnostic(d, [&json](const char *figure, auto value) { json.member(figure, value); });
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
    const MeshRepairReport *repair = nullptr;
    std::vector<std::string> degraded; // why the particles may not fill the body as asked, if they may not
    int threads = 0;
    double read_seconds = 0, level_set_seconds = 0, generation_seconds = 0, relaxation_seconds = 0,
           output_seconds = 0, total_seconds = 0;
    double level_set_bytes = 0;
    const DiagnosticsHistory *history = nullptr;
    std::vector<std::pair<std::string, std::string>> files; // what, file name in the output folder
    std::vector<std::pair<std::string, FileChecksum>> checksums; // file name, its size and checksum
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
    json.member("closed", run.repair->isClosed());
    json.member("open_edges", std::uint64_t(run.repair->open_edges));
    json.member("closed_holes", std::uint64_t(run.repair->closed_holes));
    json.member("closed_cracks", std::uint64_t(run.repair->closed_cracks));
    json.key("open_holes").beginArray(); // the loops of open edges left, largest first
    for (const BoundaryLoop &hole : run.repair->open_holes)
    {
        json.beginObject();
        jsonVector(json, "centre", hole.centre);
        jsonVector(json, "lower", hole.lower);
        jsonVector(json, "upper", hole.upper);
        json.member("edges", std::uint64_t(hole.vertices.size()));
        json.member("perimeter", hole.perimeter);
        json.endObject();
    }
    json.endArray();
    json.key("warnings").beginArray();
    for (const auto &warning : run.mesh.warnings)
        json.value(warning);
    json.endArray();
    json.endObject();

    jsonOptions(json, o);

    json.key("domain").beginObject();
    jsonVector(json, "lower", run.domain.lower);
    jsonVector(json, "upper", run.domain.upper);
    json.endObject();
    json.member("particles", std::uint64_t(run.particles));
    json.member("expected_particles", run.estimate.expected_particles);
    json.member("steps_run", run.steps_run);
    json.member("converged", run.converged);
    json.member("particles_outside_mesh", std::uint64_t(run.outside_mesh));
    json.member("degraded", !run.degraded.empty());
    json.key("degraded_because").beginArray();
    for (const auto &reason : run.degraded)
        json.value(reason);
    json.endArray();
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
    jsonFileChecksums(json, run.checksums);
    json.endObject();
    file.commit();
}

void printSummary(std::ostream &out, const RunRecord &run, const std::string &folder)
{
    out << "bodyfit generate: done\n";
    printMeshFacts(out, run.mesh);
    summaryLine(out, "domain lower", vectorText(run.domain.lower));
    summaryLine(out, "domain upper", vectorText(run.domain.upper));
    summaryLine(out, "dx", formatG(run.options->dx));
    if (run.options->tolerance > 0.0)
        summaryLine(out, "tolerance", formatG(run.options->tolerance) +
                                          (run.converged ? "  (reached)" : "  (not reached in the step limit)"));
    summaryLine(out, "threads", std::to_string(run.threads));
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
    for (const auto &reason : run.degraded)
        summaryLine(out, "RESULT DEGRADED", reason);
    out << "\n  files in " << folder << ":";
    for (const auto &[what, name] : run.files)
        out << " " << name;
    out << "\n";
}

} // namespace

// ---------------------------------------------------------------------------------------------
WritingFiles::WritingFiles() { g_writing_files.store(true); }
WritingFiles::~WritingFiles() { g_writing_files.store(false); }
void WritingFiles::throwIfInterrupted() const
{
    if (const int signal_number = g_pending_signal.load())
        throw Interrupted(signal_number);
}

void installInterruptHandlers()
{
    struct sigaction action = {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

int runGenerate(const GenerateOptions &options, std::ostream &out, std::ostream &err)
{
    if (options.severalBodies())
        return runGenerateBodies(options, out, err);
    Timer total_timer;
    const ThreadLimit thread_limit(options.threads); // for the files too
    Progress progress(err, Progress::chooseMode(options.quiet), options.stepLimit(), options.tolerance > 0.0);
    if (options.dry_run)
    {
        const GenerationPlan plan = planGeneration(options);
        printDryRun(out, plan.options, plan.mesh_facts, plan.estimate, plan.read_seconds);
        out.flush();
        requirePlannedMemory(plan);
        requireMemoryForParticles(plan.mesh->partBoxes(), plan.options.dx, plan.body_name);
        summaryLine(out, "fits in memory", "yes");
        return exit_success;
    }
    // The folder is made and locked before the mesh is read: a bad or busy --out fails at once.
    OutputFolder folder(options.output);
    ProgressObserver observer(progress);
    const GeneratedBody generated = generateBody(options, observer);
    Timer timer;
    RunRecord run;
    run.options = &generated.plan.options;
    run.mesh = generated.plan.mesh_facts;
    run.estimate = generated.plan.estimate;
    run.domain = generated.plan.domain;
    run.particles = generated.lattice_particles;
    run.steps_run = generated.steps_run;
    run.converged = generated.converged;
    run.outside_mesh = generated.outside_mesh;
    run.repair = &generated.plan.mesh->repairReport();
    // An open surface has no exact inside: near its holes the particles follow the generalized
    // winding number's guess, and the user must know (summary, printed summary, exit status).
    if (!run.repair->isClosed())
        run.degraded.push_back("the mesh is not closed (" +
                               (run.repair->open_edges > 0 ? run.repair->openSurfaceDescription()
                                                           : std::to_string(run.repair->non_manifold_edges) +
                                                                 " edges shared by more than two triangles") +
                               "): particles near there may lie outside the intended body (" +
                               std::to_string(run.outside_mesh) + " outside the mesh)");
    run.threads = generated.threads;
    run.read_seconds = generated.plan.read_seconds;
    run.level_set_seconds = generated.level_set_seconds;
    run.generation_seconds = generated.generation_seconds;
    run.relaxation_seconds = generated.relaxation_seconds;
    run.level_set_bytes = generated.level_set_bytes;
    const DiagnosticsHistory &history = generated.history;

    // Output: every file whole in the staging folder, then the set moved into place, summary.json
    // last (output_folder.h).
    {
        WritingFiles writing;
        const auto writeFile = [&](const std::string &what, const std::string &file_name, const auto &writer) {
            const std::string path = folder.stagingPath(file_name);
            writer(path);
            run.files.emplace_back(what, file_name);
            run.checksums.emplace_back(file_name, checksumOfFile(path));
            writing.throwIfInterrupted();
        };
        const BaseParticles &particles = generated.body->particles();
        for (const std::string &format : options.formats)
        {
            if (format == "vtp")
                writeFile("vtp", "particles.vtp", [&](const std::string &p) { writeParticlesVtp(p, particles); });
            else if (format == "csv")
                writeFile("csv", "particles.csv", [&](const std::string &p) { writeParticlesCsv(p, particles); });
            else if (format == "reload")
                writeFile("reload", "particles.reload",
                          [&](const std::string &p) { writeReloadFile(p, particles, reloadIdentityOf(*generated.body)); });
            else if (format == "ply")
                writeFile("ply", "particles.ply", [&](const std::string &p) { writeParticlesPly(p, particles); });
            else if (format == "h5part")
                writeFile("h5part", "particles.h5part", [&](const std::string &p) { writeParticlesH5Part(p, particles); });
            else if (format == "pysph")
                writeFile("pysph", "particles.hdf5", [&](const std::string &p) {
                    writePysphHdf5(p, {{generated.body->name(), &particles, true,
                                        generated.body->kernel().smoothingLength()}});
                });
            else if (format == "sphinxsys")
                writeFile("sphinxsys", "particles_rld.xml",
                          [&](const std::string &p) { writeSphinxsysReload(p, particles, true); });
            else
                throw std::logic_error("format '" + format + "' passed the option check but has no writer");
        }
        writeFile("history", "history.csv", [&](const std::string &p) { history.writeCsv(p); });
        run.output_seconds = timer.lap();
        run.total_seconds = total_timer.lap();
        run.history = &history;
        run.files.emplace_back("summary", "summary.json");
        writeSummaryJson(folder.stagingPath("summary.json"), run);
        writing.throwIfInterrupted();
        std::vector<std::string> names;
        for (const auto &file : run.files)
            names.push_back(file.second);
        folder.publish(names);
    }
    printSummary(out, run, options.output);
    return run.degraded.empty() ? exit_success : exit_degraded;
}
} // namespace bodyfit_cli
