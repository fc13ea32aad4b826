// The Python module `bodyfit`: generate() runs the pipeline of `bodyfit generate` (generateBody)
// and hands the particles back as numpy arrays, generate_bodies() that of several bodies fitted
// together (fitBodySet); read() loads the particle files the library writes. The arguments of generate() are checked by the command's own option parser, so a bad
// value raises with the message the command prints after "error: ".
#include "body_generation.h"
#include "body_set_generation.h"
#include "cli_options.h"
#include "particle_csv_reader.h"

#include "bodyfit_error.h"
#include "particle_h5part.h"
#include "particle_output.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace bodyfit_cli;

namespace
{
// ---------------------------------------------------------------------------------------------
// Python values as the command-line text the option parser checks.
std::string typeName(const py::handle &value) { return py::str(py::type::handle_of(value).attr("__name__")); }

/** An int as its digits, a float as Python's shortest round-trip text (so the parser reads back
 *  the same double and a message quotes what the caller wrote, e.g. 'nan', '-8.0'). */
std::string numberText(const py::handle &value, const char *argument)
{
    if (py::isinstance<py::int_>(value)) // bool included: 'True' is no number the parser takes
        return py::str(value);
    if (py::isinstance<py::float_>(value))
        return py::repr(py::float_(value.cast<double>()));
    if (py::hasattr(value, "__index__")) // numpy integers
        return py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
    if (py::hasattr(value, "__float__")) // numpy floats and other real numbers
        return py::repr(py::float_(value.cast<double>()));
    throw py::type_error(std::string(argument) + " must be a number, got " + typeName(value));
}

/** translate=(x, y, z) as "x,y,z" for --translate. */
std::string tripleText(const py::handle &value)
{
    if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value))
        throw py::type_error("translate must be a sequence of three numbers (x, y, z), got " + typeName(value));
    std::string text;
    for (const py::handle item : py::reinterpret_borrow<py::sequence>(value))
        text += (text.empty() ? "" : ",") + numberText(item, "translate");
    return text;
}

std::string pathText(const py::handle &path)
{
    const py::object text = py::module_::import("os").attr("fspath")(path);
    if (!py::isinstance<py::str>(text))
        throw py::type_error("the path must be a str or os.PathLike giving a str, got " + typeName(text));
    const std::string value = text.cast<std::string>();
    if (value.find('\0') != std::string::npos) // the file system would read it only up to there
        throw py::value_error("the path holds a NUL character: '" + value.substr(0, value.find('\0')) + "\\0...'");
    return value;
}

GenerateOptions parseGenerateArguments(const std::string &mesh, const py::handle &dx, const py::handle &steps,
                                       const py::handle &tolerance, const py::handle &seed,
                                       const py::handle &perturbation, const py::handle &refinement,
                                       const py::handle &scale, const py::handle &translate,
                                       const py::handle &threads)
{
    std::vector<std::string> args{"bodyfit", "generate", "--dx", numberText(dx, "dx")};
    const auto add = [&args](const char *option, const std::string &text) {
        args.emplace_back(option);
        args.push_back(text);
    };
    if (!steps.is_none())
        add("--steps", numberText(steps, "steps"));
    if (!tolerance.is_none())
        add("--tolerance", numberText(tolerance, "tolerance"));
    add("--seed", numberText(seed, "seed"));
    add("--perturbation", numberText(perturbation, "perturbation"));
    if (!refinement.is_none() && !refinement.equal(py::int_(0))) // 0: decided by the mesh
        add("--refinement", numberText(refinement, "refinement"));
    add("--scale", numberText(scale, "scale"));
    add("--translate", tripleText(translate));
    add("--threads", numberText(threads, "threads"));
    args.emplace_back("--"); // the mesh is a path even if it starts with '-'
    args.push_back(mesh);

    std::vector<const char *> argv;
    for (const auto &arg : args)
        argv.push_back(arg.c_str());
    GenerateOptions options = parseCommandLine(int(argv.size()), argv.data()).generate_options;
    options.output.clear(); // nothing is written
    return options;
}

// ---------------------------------------------------------------------------------------------
/** Quiet; calls progress(step, step_limit, D_avg, residual) at the measured steps, and ends the
 *  run when Python has a signal to handle (Ctrl-C) or progress raises. The computation runs
 *  without the GIL: it is taken back here, at most every 0.1 s between measured steps. */
class PythonObserver : public GenerationObserver
{
  public:
    PythonObserver(py::object progress, int step_limit) : progress_(std::move(progress)), step_limit_(step_limit) {}

    void step(int step, double d_avg, double residual, bool milestone) override
    {
        const auto now = std::chrono::steady_clock::now();
        if (!milestone && now - last_check_ < std::chrono::milliseconds(100))
            return;
        last_check_ = now;
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0)
            throw py::error_already_set();
        if (milestone && !progress_.is_none())
            progress_(step, step_limit_, d_avg, residual);
    }

  private:
    py::object progress_;
    int step_limit_;
    std::chrono::steady_clock::time_point last_check_ = std::chrono::steady_clock::now();
};

// ---------------------------------------------------------------------------------------------
// C++ results as Python objects.
py::array_t<double> vectorArray(const std::vector<bodyfit::Vecd> &vectors)
{
    py::array_t<double> array({py::ssize_t(vectors.size()), py::ssize_t(3)});
    auto out = array.mutable_unchecked<2>();
    for (std::size_t i = 0; i < vectors.size(); ++i)
        for (int d = 0; d < 3; ++d)
            out(py::ssize_t(i), d) = d < bodyfit::Dimensions ? double(vectors[i][d]) : 0.0;
    return array;
}

py::array_t<double> realArray(const std::vector<double> &values)
{
    py::array_t<double> array(py::ssize_t(values.size()));
    std::copy(values.begin(), values.end(), array.mutable_data());
    return array;
}

py::list vectorList(const bodyfit::Vecd &v)
{
    py::list list;
    for (int d = 0; d < bodyfit::Dimensions; ++d)
        list.append(double(v[d]));
    return list;
}

py::dict diagnosticsDict(const bodyfit::RelaxationDiagnostics &d)
{
    py::dict dict;
    forEachDiagnostic(d, [&dict](const char *name, auto value) { dict[name] = value; });
    return dict;
}

py::dict resultDict(const GeneratedBody &run)
{
    const bodyfit::BaseParticles &particles = run.body->particles();
    const MeshFacts &mesh = run.plan.mesh_facts;
    py::dict result;
    result["positions"] = vectorArray(particles.positions());
    result["volumes"] = realArray(particles.volumes());
    result["normals"] = vectorArray(particles.getVariable<bodyfit::Vecd>("Normal"));
    result["signed_distance"] = realArray(particles.getVariable<bodyfit::Real>("Phi"));
    result["dx"] = run.plan.options.dx;
    result["refinement"] = run.plan.options.refinement;
    result["expected_particles"] = run.plan.estimate.expected_particles;
    result["steps_run"] = run.steps_run;
    result["converged"] = run.converged;
    result["particles_outside_mesh"] = run.outside_mesh;
    result["threads_used"] = run.threads;

    py::dict diagnostics;
    diagnostics["start"] = diagnosticsDict(run.history.rows().front());
    diagnostics["end"] = diagnosticsDict(run.history.rows().back());
    result["diagnostics"] = diagnostics;
    py::list history;
    for (const auto &row : run.history.rows())
        history.append(diagnosticsDict(row));
    result["history"] = history;

    py::dict box;
    box["lower"] = vectorList(mesh.box.lower);
    box["upper"] = vectorList(mesh.box.upper);
    py::dict mesh_dict;
    mesh_dict["path"] = mesh.path;
    mesh_dict["triangles"] = mesh.triangles;
    mesh_dict["bounding_box"] = box;
    mesh_dict["enclosed_volume"] = mesh.enclosed_volume;
    mesh_dict["warnings"] = mesh.warnings;
    result["mesh"] = mesh_dict;

    py::dict timings;
    timings["read_mesh"] = run.plan.read_seconds;
    timings["level_set"] = run.level_set_seconds;
    timings["generation"] = run.generation_seconds;
    timings["relaxation"] = run.relaxation_seconds;
    result["timings_s"] = timings;
    return result;
}

py::dict generateParticles(const py::object &mesh_path, const py::object &dx, const py::object &steps,
                  const py::object &tolerance, const py::object &seed, const py::object &perturbation,
                  const py::object &refinement, const py::object &scale, const py::object &translate,
                  const py::object &threads, const py::object &progress)
{
    if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
        throw py::type_error("progress must be None or a callable (step, step_limit, D_avg, residual), got " +
                             typeName(progress));
    const GenerateOptions options = parseGenerateArguments(pathText(mesh_path), dx, steps, tolerance, seed,
                                                           perturbation, refinement, scale, translate, threads);
    PythonObserver observer(progress, options.stepLimit());
    std::unique_ptr<GeneratedBody> run;
    {
        py::gil_scoped_release release;
        run = std::make_unique<GeneratedBody>(generateBody(options, observer));
    }
    return resultDict(*run);
}

// ---------------------------------------------------------------------------------------------
// Several bodies: bodies={name: shape, ...}, roles={name: role, ...} as --body and --role.
py::dict generateBodies(const py::object &bodies, const py::object &dx, const py::object &roles,
                        const py::object &steps, const py::object &seed, const py::object &perturbation,
                        const py::object &refinement, const py::object &smoothing_ratio, const py::object &scale,
                        const py::object &translate, const py::object &domain, const py::object &up,
                        const py::object &threads, const py::object &progress)
{
    if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
        throw py::type_error("progress must be None or a callable (step, step_limit, D_avg, residual), got " +
                             typeName(progress));
    if (!py::isinstance<py::dict>(bodies))
        throw py::type_error("bodies must be a dict {name: shape} (a mesh path or a shape expression), got " +
                             typeName(bodies));
    if (!roles.is_none() && !py::isinstance<py::dict>(roles))
        throw py::type_error("roles must be a dict {name: 'fluid' | 'wall' | 'solid'}, got " + typeName(roles));
    std::vector<std::string> args{"bodyfit", "generate", "--dx", numberText(dx, "dx")};
    const auto add = [&args](const char *option, const std::string &text) {
        args.emplace_back(option);
        args.push_back(text);
    };
    for (const auto &[name, shape] : py::reinterpret_borrow<py::dict>(bodies))
    {
        if (!py::isinstance<py::str>(name))
            throw py::type_error("the names of bodies must be str, got " + typeName(name));
        add("--body", name.cast<std::string>() + "=" + pathText(shape));
    }
    if (!roles.is_none())
        for (const auto &[name, role] : py::reinterpret_borrow<py::dict>(roles))
        {
            if (!py::isinstance<py::str>(name) || !py::isinstance<py::str>(role))
                throw py::type_error("roles must map body names (str) to 'fluid', 'wall' or 'solid'");
            add("--role", name.cast<std::string>() + "=" + role.cast<std::string>());
        }
    if (!steps.is_none())
        add("--steps", numberText(steps, "steps"));
    add("--seed", numberText(seed, "seed"));
    add("--perturbation", numberText(perturbation, "perturbation"));
    if (!refinement.is_none() && !refinement.equal(py::int_(0)))
        add("--refinement", numberText(refinement, "refinement"));
    if (!smoothing_ratio.is_none())
        add("--smoothing-ratio", numberText(smoothing_ratio, "smoothing_ratio"));
    add("--scale", numberText(scale, "scale"));
    add("--translate", tripleText(translate));
    if (!domain.is_none())
    {
        if (!py::isinstance<py::sequence>(domain) || py::isinstance<py::str>(domain))
            throw py::type_error("domain must be a sequence of six numbers (x0, y0, z0, x1, y1, z1), got " + typeName(domain));
        std::string text;
        for (const py::handle item : py::reinterpret_borrow<py::sequence>(domain))
            text += (text.empty() ? "" : ",") + numberText(item, "domain");
        add("--domain", text);
    }
    if (!up.is_none())
    {
        if (!py::isinstance<py::str>(up))
            throw py::type_error("up must be None or an axis, '+x', '-x', '+y', '-y', '+z' or '-z', got " + typeName(up));
        add("--up", up.cast<std::string>());
    }
    add("--threads", numberText(threads, "threads"));
    std::vector<const char *> argv;
    for (const auto &arg : args)
        argv.push_back(arg.c_str());
    GenerateOptions options = parseCommandLine(int(argv.size()), argv.data()).generate_options;
    if (!options.severalBodies())
        throw bodyfit::InputError("bodies must hold two or more bodies (one mesh alone: bodyfit.generate)");
    options.output.clear();

    PythonObserver observer(progress, options.steps);
    std::unique_ptr<FittedBodySet> run;
    {
        py::gil_scoped_release release;
        run = std::make_unique<FittedBodySet>(fitBodySet(options, observer));
    }
    py::dict result;
    for (std::size_t k = 0; k < run->bodies.size(); ++k)
    {
        const bodyfit::SPHBody &body = *run->bodies[k];
        const Role role = run->plan.bodies[k].spec.role;
        const bodyfit::BaseParticles particles = startingParticles(body, role);
        py::dict entry;
        entry["role"] = nameOf(role);
        entry["positions"] = vectorArray(particles.positions());
        entry["volumes"] = realArray(particles.volumes());
        if (role != Role::fluid)
            entry["normals"] = vectorArray(particles.getVariable<bodyfit::Vecd>("Normal"));
        entry["diagnostics"] = diagnosticsDict(run->diagnostics[k]);
        py::dict interfaces;
        for (const InterfaceFigures &f : run->interfaces)
            if (f.body == body.name())
            {
                py::dict figures;
                figures["particles"] = f.particles;
                figures["inside_other"] = f.inside_other;
                figures["mean_offset"] = f.mean_offset;
                figures["mean_abs_offset"] = f.mean_abs_offset;
                figures["min_distance"] = f.min_distance;
                interfaces[py::str(f.other)] = figures;
            }
        entry["interfaces"] = interfaces;
        for (const OpenSurface &open : run->open_surfaces)
            if (open.body == body.name())
            {
                py::dict figures;
                figures["area"] = open.area;
                figures["mean_normal"] = py::make_tuple(open.mean_normal[0], open.mean_normal[1], open.mean_normal[2]);
                figures["area_off_mean"] = open.area_off_mean;
                entry["open_surface"] = figures;
            }
        result[py::str(body.name())] = entry;
    }
    return result;
}

// ---------------------------------------------------------------------------------------------
std::string lowerCaseExtension(const std::string &path)
{
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return extension;
}

py::dict readParticleFile(const py::object &path_object)
{
    const std::string path = pathText(path_object);
    const std::string extension = lowerCaseExtension(path);
    py::dict result;
    if (extension == ".reload")
    {
        bodyfit::BaseParticles particles;
        {
            py::gil_scoped_release release;
            bodyfit::readReloadFile(path, particles);
        }
        result["positions"] = vectorArray(particles.positions());
        result["volumes"] = realArray(particles.volumes());
        return result;
    }
    if (extension == ".csv")
    {
        bodyfit_python::CsvColumns csv;
        {
            py::gil_scoped_release release;
            csv = bodyfit_python::readCsvColumns(path);
        }
        for (std::size_t c = 0; c < csv.names.size(); ++c)
            result[py::str(csv.names[c])] = realArray(csv.values[c]);
        return result;
    }
    if (extension == ".h5part")
    {
        bodyfit::H5PartStep step;
        {
            py::gil_scoped_release release;
            step = bodyfit::readH5PartStep(path);
        }
        for (const auto &column : step.columns)
        {
            if (column.is_integer)
            {
                py::array_t<std::int64_t> values(py::ssize_t(column.integers.size()));
                std::copy(column.integers.begin(), column.integers.end(), values.mutable_data());
                result[py::str(column.name)] = values;
            }
            else
                result[py::str(column.name)] = realArray(column.reals);
        }
        return result;
    }
    if (extension == ".vtp" || extension == ".ply")
        throw bodyfit::InputError("bodyfit.read cannot read '" + path + "': the library writes " + extension +
                                  " particle files for ParaView and point-cloud tools but has no reader for them; "
                                  "read the run's .reload or .csv file");
    throw bodyfit::InputError("bodyfit.read cannot read '" + path + "': unknown particle file extension '" +
                              extension + "' (it reads .reload, .csv and .h5part files)");
}
} // namespace

PYBIND11_MODULE(bodyfit, m)
{
    m.doc() = "Body-fitted SPH particles from a CAD surface (the CAD-BPG method of the bodyfit library).";
    m.attr("__version__") = versionNumber();

    // Bad input: a ValueError that can also be caught as bodyfit.InputError.
    py::register_exception<bodyfit::InputError>(m, "InputError", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr error) {
        try
        {
            if (error)
                std::rethrow_exception(error);
        }
        catch (const std::bad_alloc &)
        {
            PyErr_SetString(PyExc_MemoryError, "not enough memory (an allocation failed although the estimate "
                                               "fitted): choose a larger dx or free memory");
        }
    });

    m.def("generate", &generateParticles, py::arg("mesh_path"), py::arg("dx"), py::kw_only(), py::arg("steps") = py::none(),
          py::arg("tolerance") = py::none(), py::arg("seed") = 1, py::arg("perturbation") = 0.25,
          py::arg("refinement") = 0, py::arg("scale") = 1.0, py::arg("translate") = py::make_tuple(0.0, 0.0, 0.0),
          py::arg("threads") = 0, py::arg("progress") = py::none(),
          R"doc(Fill the closed surface mesh_path (.stl, .obj, .vtp) with relaxed particles at spacing dx.

The same pipeline and options as `bodyfit generate MESH --dx DX`: steps (None: 200) or
tolerance (stop once the mean interior residual is below it, at most 2000 steps), seed and
perturbation (fraction of dx) of the initial perturbation, refinement of the level set (0: 2
where parts are thinner than 3 dx, else 1), scale and then translate of the mesh, threads (0:
all cores). progress, if given, is called as progress(step, step_limit, D_avg, residual) at
the measured steps (about every 10 %). Nothing is written to disk.

Returns a dict: positions (N x 3), volumes (N), normals (N x 3: the level set's unit outward
normal at each particle, zero deeper than its band of 4 dx where the signed distance is flat),
signed_distance (N: the level set's phi, negative inside), diagnostics ({'start', 'end'}, the
names of summary.json), history (the diagnostics at every measured step), steps_run,
converged, particles_outside_mesh, dx, refinement, expected_particles, threads_used, mesh and
timings_s. Bad input raises bodyfit.InputError (a ValueError) with the command's message.)doc");

    m.def("generate_bodies", &generateBodies, py::arg("bodies"), py::arg("dx"), py::kw_only(),
          py::arg("roles") = py::none(), py::arg("steps") = py::none(), py::arg("seed") = 1,
          py::arg("perturbation") = 0.25, py::arg("refinement") = 0, py::arg("smoothing_ratio") = py::none(),
          py::arg("scale") = 1.0, py::arg("translate") = py::make_tuple(0.0, 0.0, 0.0), py::arg("domain") = py::none(),
          py::arg("up") = py::none(), py::arg("threads") = 0, py::arg("progress") = py::none(),
          R"doc(Fill several bodies of a set-up with particles relaxed together, each against its own surface
and the particles of the bodies it touches.

The same pipeline and options as `bodyfit generate --body NAME=SHAPE ... --dx DX`: bodies is a
dict {name: shape} in the bodies' order, a shape a mesh path or an expression of meshes, other
bodies' names, box(x0,y0,z0,x1,y1,z1) and shell(t, shape) added and subtracted ("tank.stl -
Flap"); roles {name: 'fluid' | 'wall' | 'solid'} (default solid); steps (None: 200), seed and
perturbation, refinement, smoothing_ratio (h / dx; None: 1.05), scale and translate (of meshes,
boxes and shells), domain (x0, y0, z0, x1, y1, z1; None: the bodies' box grown by 4 dx), up
(an axis against gravity, '+z', '-y', ...: a fluid's surface beside no wall must then face up),
threads. progress, if given, is called as progress(step, steps, nan, nan) about every 10 % of
the steps (the bodies are measured at the end only). Nothing is written to disk.

Returns {name: body} in the bodies' order, each a dict: role, positions (N x 3), volumes (N),
normals (N x 3, walls and solids only: the unit outward normal of the nearest surface point),
diagnostics (the names of summary.json, against the body's own exact shape) and interfaces
({other body: {particles, inside_other, mean_offset, mean_abs_offset, min_distance}}, lengths in
dx); a fluid's also open_surface ({area, mean_normal, area_off_mean}: its surface with no wall or
solid within dx, when the set-up has any). Bad input raises bodyfit.InputError with the command's message.)doc");

    m.def("read", &readParticleFile, py::arg("path"),
          R"doc(Read a particle file of the library into a dict of numpy arrays.

.reload: positions (N x 3) and volumes (N), bit for bit as written. .csv: one array per
header column (x, y, z, volume, ...). .h5part: one array per dataset of Step#0 (x, y, z,
Volume, ...; float64, integers as int64). Other formats raise bodyfit.InputError.)doc");
}
