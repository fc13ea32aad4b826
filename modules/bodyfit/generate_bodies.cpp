// `bodyfit generate` for several bodies: the set-up's pipeline (body_set_generation.h), then one
// file per body and format, a ParaView collection of them all and summary.json.
#include "body_set_generation.h"
#include "file_checksum.h"
#include "generate.h"
#include "json_writer.h"
#include "output_folder.h"
#include "summary_json.h"

#include "atomic_file.h"
#include "memory_estimate.h"
#include "particle_h5part.h"
#include "particle_ply.h"

#include <cmath>
#include <cstdio>

namespace bodyfit_cli
{
using namespace bodyfit;

namespace
{
std::string shapeText(const BodySpec &spec) { return spec.shape_is_path ? spec.shape : "\"" + spec.shape + "\""; }

void printPlan(std::ostream &out, const BodySetPlan &plan)
{
    for (const MeshFacts &mesh : plan.meshes)
    {
        summaryLine(out, "mesh", mesh.path + ": " + std::to_string(mesh.triangles) + " triangles, enclosed volume " +
                                     formatG(mesh.enclosed_volume));
        for (const auto &warning : mesh.warnings)
            summaryLine(out, "mesh warning", warning);
    }
    for (const PlannedBody &body : plan.bodies)
    {
        summaryLine(out, "body " + body.spec.name, nameOf(body.spec.role) + ", " + shapeText(body.spec));
        summaryLine(out, "  box", vectorText(body.box.lower) + " to " + vectorText(body.box.upper));
        summaryLine(out, "  expected particles", formatG(std::round(body.expected_particles), 15));
        summaryLine(out, "  level set", formatBytes(body.level_set_bytes) + " at dx / " + std::to_string(body.refinement));
    }
    summaryLine(out, "domain", vectorText(plan.domain.lower) + " to " + vectorText(plan.domain.upper));
    summaryLine(out, "dx", formatG(plan.options.dx));
    summaryLine(out, "h / dx", formatG(smoothingRatioOf(plan.options)));
}

void printDryRun(std::ostream &out, const BodySetPlan &plan, int threads)
{
    out << "bodyfit generate --dry-run: the meshes were read; nothing is generated or written\n";
    printPlan(out, plan);
    double particles = 0.0;
    for (const PlannedBody &body : plan.bodies)
        particles += body.expected_particles;
    summaryLine(out, "expected particles", formatG(std::round(particles), 15));
    summaryLine(out, "estimated peak memory", formatBytes(plan.peakBytes()) + "  (the meshes as read " +
                                                  formatBytes(plan.mesh_bytes) + ", particles " +
                                                  formatBytes(plan.particleBytes()) + ", level sets " +
                                                  formatBytes(plan.levelSetBytes()) + ")");
    summaryLine(out, "memory available", formatBytes(availableMemoryBytes()));
    summaryLine(out, "relaxation steps", std::to_string(plan.options.steps));
    summaryLine(out, "estimated relaxation time", formatDuration(plan.relaxationSeconds(threads)) + "  (at about " +
                                                      formatG(plan.relaxationRate(threads), 2) + " particle-steps/s on " +
                                                      std::to_string(threads) + " threads)");
    summaryLine(out, "reading the meshes took", formatG(plan.read_seconds, 3) + " s");
}


struct WrittenSet
{
    std::vector<std::pair<std::string, std::string>> files;      // body (or "" for the set), file name
    std::vector<std::pair<std::string, FileChecksum>> checksums; // file name, its size and checksum
    double output_seconds = 0, total_seconds = 0;
};

void writeSummaryJson(const std::string &path, const FittedBodySet &run, const WrittenSet &written)
{
    const GenerateOptions &o = run.plan.options;
    AtomicFileWriter file(path);
    JsonWriter json(file.stream());
    json.beginObject();
    json.member("bodyfit_version", versionNumber());
    json.key("meshes").beginArray();
    for (const MeshFacts &mesh : run.plan.meshes)
    {
        json.beginObject();
        json.member("path", mesh.path);
        json.member("triangles", std::uint64_t(mesh.triangles));
        json.member("enclosed_volume", mesh.enclosed_volume);
        json.key("warnings").beginArray();
        for (const auto &warning : mesh.warnings)
            json.value(warning);
        json.endArray();
        json.endObject();
    }
    json.endArray();
    jsonOptions(json, o);
    json.key("domain").beginObject();
    jsonVector(json, "lower", run.plan.domain.lower);
    jsonVector(json, "upper", run.plan.domain.upper);
    json.endObject();

    json.key("bodies").beginArray();
    std::size_t total = 0;
    for (std::size_t k = 0; k < run.bodies.size(); ++k)
    {
        const PlannedBody &planned = run.plan.bodies[k];
        total += run.bodies[k]->particles().size();
        json.beginObject();
        json.member("name", planned.spec.name);
        json.member("role", nameOf(planned.spec.role));
        json.member("shape", planned.spec.shape);
        json.key("meshes").beginArray();
        for (const auto &mesh : planned.meshes)
            json.value(mesh);
        json.endArray();
        json.member("refinement", planned.refinement);
        json.member("particles", std::uint64_t(run.bodies[k]->particles().size()));
        json.member("expected_particles", planned.expected_particles);
        json.key("diagnostics").beginObject();
        forEachDiagnostic(run.diagnostics[k], [&json](const char *figure, auto value) { json.member(figure, value); });
        json.endObject();
        json.key("files").beginArray();
        for (const auto &[body, name] : written.files)
            if (body == planned.spec.name)
                json.value(name);
        json.endArray();
        json.endObject();
    }
    json.endArray();
    json.key("interfaces").beginArray();
    for (const InterfaceFigures &f : run.interfaces)
    {
        json.beginObject();
        json.member("body", f.body);
        json.member("other", f.other);
        json.member("particles", std::uint64_t(f.particles));
        json.member("inside_other", std::uint64_t(f.inside_other));
        json.member("mean_offset", f.mean_offset);
        json.member("mean_abs_offset", f.mean_abs_offset);
        json.member("min_distance", f.min_distance);
        json.endObject();
    }
    json.endArray();
    json.key("open_surfaces").beginArray();
    for (const OpenSurface &open : run.open_surfaces)
    {
        json.beginObject();
        json.member("body", open.body);
        json.member("area", open.area);
        jsonVector(json, "mean_normal", open.mean_normal);
        json.member("area_off_mean", open.area_off_mean);
        json.endObject();
    }
    json.endArray();
    json.key("warnings").beginArray();
    for (const auto &warning : run.warnings)
        json.value(warning);
    json.endArray();
    json.member("particles", std::uint64_t(total));
    json.member("steps_run", o.steps);
    json.member("threads_used", run.threads);
    json.key("timings_s").beginObject();
    json.member("read_meshes", run.plan.read_seconds);
    json.member("level_sets", run.level_set_seconds);
    json.member("generation", run.generation_seconds);
    json.member("relaxation", run.relaxation_seconds);
    json.member("diagnostics", run.measure_seconds);
    json.member("output", written.output_seconds);
    json.member("total", written.total_seconds);
    json.endObject();
    json.member("particle_steps_per_second",
                run.relaxation_seconds > 0 ? double(total) * o.steps / run.relaxation_seconds : 0.0);
    json.key("memory_bytes").beginObject();
    json.member("estimated_peak", run.plan.peakBytes());
    json.member("level_sets", run.level_set_bytes);
    json.member("peak_resident", peakResidentMemoryBytes());
    json.endObject();
    // Every file of the set by what it is: "<body> <format>", "collection", "summary".
    json.key("files").beginObject();
    for (const auto &[body, name] : written.files)
    {
        const std::string format = name.size() > 8 && name.compare(name.size() - 8, 8, "_rld.xml") == 0
                                       ? std::string("sphinxsys")
                                       : name.substr(name.rfind('.') + 1);
        const std::string what = format == "pvd" ? "collection" : format == "hdf5" ? "pysph" : "summary";
        json.member(body.empty() ? what : body + " " + format, name);
    }
    json.endObject();
    jsonFileChecksums(json, written.checksums);
    json.endObject();
    file.commit();
}

/** ParaView's collection of every body's VTP file, one block per body. */
void writeCollection(const std::string &path, const std::vector<std::pair<std::string, std::string>> &vtp_files)
{
    AtomicFileWriter file(path);
    std::ostream &out = file.stream();
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n";
    for (std::size_t k = 0; k < vtp_files.size(); ++k)
        out << "    <DataSet timestep=\"0\" part=\"" << k << "\" name=\"" << vtp_files[k].first << "\" file=\""
            << vtp_files[k].second << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
    file.commit();
}

void printSummary(std::ostream &out, const FittedBodySet &run, const WrittenSet &written, const std::string &folder)
{
    out << "bodyfit generate: done\n";
    printPlan(out, run.plan);
    summaryLine(out, "relaxation steps", std::to_string(run.plan.options.steps));
    summaryLine(out, "threads", std::to_string(run.threads));
    out << "\n  body             particles   D_avg_exact/dx  spacing_min/dx  outside own shape\n";
    std::size_t total = 0;
    for (std::size_t k = 0; k < run.bodies.size(); ++k)
    {
        const RelaxationDiagnostics &d = run.diagnostics[k];
        total += d.particles;
        char text[160];
        std::snprintf(text, sizeof(text), "  %-15s %10zu   %14.4f  %14.3f  %17zu\n", run.bodies[k]->name().c_str(),
                      d.particles, d.surface_distance_exact, d.spacing_min, d.particles_outside_exact);
        out << text;
    }
    if (!run.interfaces.empty())
        out << "\n  interface (body at other)        particles  inside other  mean gap/dx  mean |gap|/dx  min distance/dx\n";
    for (const InterfaceFigures &f : run.interfaces)
    {
        char text[200];
        std::snprintf(text, sizeof(text), "  %-32s %9zu  %12zu  %11.4f  %13.4f  %15.3f\n",
                      (f.body + " at " + f.other).c_str(), f.particles, f.inside_other, f.mean_offset, f.mean_abs_offset,
                      f.min_distance);
        out << text;
    }
    for (const OpenSurface &open : run.open_surfaces)
    {
        std::string facing;
        for (int d = 0; d < Dimensions; ++d)
            facing += (d ? ", " : "") + formatG(open.mean_normal[d], 3);
        summaryLine(out, open.body + " open surface", formatG(open.area, 4) + " facing (" + facing + ")");
    }
    for (const std::string &warning : run.warnings)
        summaryLine(out, "warning", warning);
    out << "\n";
    summaryLine(out, "particles", std::to_string(total));
    summaryLine(out, "level sets [s]", formatG(run.level_set_seconds, 3));
    summaryLine(out, "relaxation [s]", formatG(run.relaxation_seconds, 3));
    summaryLine(out, "particle-steps per second",
                formatG(run.relaxation_seconds > 0 ? double(total) * run.plan.options.steps / run.relaxation_seconds : 0.0, 3));
    summaryLine(out, "total [s]", formatG(written.total_seconds, 3));
    summaryLine(out, "estimated peak memory", formatBytes(run.plan.peakBytes()));
    summaryLine(out, "peak resident memory", formatBytes(double(peakResidentMemoryBytes())));
    out << "\n  files in " << folder << ":";
    for (const auto &file : written.files)
        out << " " << file.second;
    out << "\n";
}
} // namespace

int runGenerateBodies(const GenerateOptions &options, std::ostream &out, std::ostream &err)
{
    Timer total_timer;
    const ThreadLimit thread_limit(options.threads);
    Progress progress(err, Progress::chooseMode(options.quiet), options.steps, false);
    if (options.dry_run)
    {
        const BodySetPlan plan = planBodySet(options);
        printDryRun(out, plan, thread_limit.threads());
        out.flush();
        requireBodySetMemory(plan);
        summaryLine(out, "fits in memory", "yes");
        return exit_success;
    }
    OutputFolder folder(options.output); // made and locked before the meshes are read
    ProgressObserver observer(progress);
    const FittedBodySet run = fitBodySet(options, observer);
    Timer timer;
    WrittenSet written;
    {
        WritingFiles writing;
        const auto writeFile = [&](const std::string &body, const std::string &file_name, const auto &writer) {
            const std::string path = folder.stagingPath(file_name);
            writer(path);
            written.files.emplace_back(body, file_name);
            written.checksums.emplace_back(file_name, checksumOfFile(path));
            writing.throwIfInterrupted();
        };
        std::vector<std::pair<std::string, std::string>> vtp_files;
        std::vector<BaseParticles> starting; // every body's, for the one PySPH file of them all
        starting.reserve(run.bodies.size());
        for (std::size_t k = 0; k < run.bodies.size(); ++k)
        {
            const SPHBody &body = *run.bodies[k];
            const std::string &name = body.name();
            starting.push_back(startingParticles(body, run.plan.bodies[k].spec.role));
            const BaseParticles &particles = starting.back();
            for (const std::string &format : options.formats)
            {
                if (format == "pysph")
                    continue;
                const std::string file_name = name + (format == "sphinxsys" ? "_rld.xml" : "." + format);
                if (format == "vtp")
                {
                    writeFile(name, file_name, [&](const std::string &p) { writeParticlesVtp(p, particles); });
                    vtp_files.emplace_back(name, file_name);
                }
                else if (format == "csv")
                    writeFile(name, file_name, [&](const std::string &p) { writeParticlesCsv(p, particles); });
                else if (format == "reload")
                    writeFile(name, file_name,
                              [&](const std::string &p) { writeReloadFile(p, particles, reloadIdentityOf(body)); });
                else if (format == "ply")
                    writeFile(name, file_name, [&](const std::string &p) { writeParticlesPly(p, particles); });
                else if (format == "h5part")
                    writeFile(name, file_name, [&](const std::string &p) { writeParticlesH5Part(p, particles); });
                else if (format == "sphinxsys")
                    writeFile(name, file_name, [&](const std::string &p) {
                        writeSphinxsysReload(p, particles, run.plan.bodies[k].spec.role != Role::fluid);
                    });
                else
                    throw std::logic_error("format '" + format + "' passed the option check but has no writer");
            }
        }
        if (!vtp_files.empty())
            writeFile("", "bodies.pvd", [&](const std::string &p) { writeCollection(p, vtp_files); });
        if (options.wantsFormat("pysph"))
        {
            std::vector<PysphArray> arrays;
            for (std::size_t k = 0; k < run.bodies.size(); ++k)
                arrays.push_back({run.bodies[k]->name(), &starting[k], run.plan.bodies[k].spec.role != Role::fluid,
                                  run.bodies[k]->kernel().smoothingLength()});
            writeFile("", "bodies.hdf5", [&](const std::string &p) { writePysphHdf5(p, arrays); });
        }
        written.output_seconds = timer.lap();
        written.total_seconds = total_timer.lap();
        written.files.emplace_back("", "summary.json");
        writeSummaryJson(folder.stagingPath("summary.json"), run, written);
        writing.throwIfInterrupted();
        std::vector<std::string> names;
        for (const auto &file : written.files)
            names.push_back(file.second);
        folder.publish(names);
    }
    printSummary(out, run, written, options.output);
    return exit_success;
}
} // namespace bodyfit_cli
