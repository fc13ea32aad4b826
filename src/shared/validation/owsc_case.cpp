#include "owsc_case.h"
#include "number_text.h"
#include "fluid_run_estimate.h"
#include "memory_estimate.h"
#include "owsc_wave_calibration.h"
#include "written_files.h"

#include <cmath>
#include <filesystem>
#include <system_error>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace bodyfit::owsc
{
namespace po = boost::program_options;

namespace
{
/** The shortest damping time the hinge takes: a power take-off that stops the flap faster is
 *  beyond any real one, and too stiff for the hinge's integrator over an acoustic step. */
constexpr Real shortest_damping_time = 0.01; // s
/** Waves are carried by at least this many spacings per wavelength. */
constexpr Real fewest_spacings_per_wavelength = 20.0;

} // namespace

Real OwscCaseOptions::c0() const { return c0_factor * std::sqrt(OwscGeometry::g * OwscGeometry::depth); }

std::string OwscCaseOptions::fittedFolder() const
{
    return run.output + "/fitted_particles_dx" + std::to_string(dx()) + (with_flap ? "" : "_no_flap") + (half_tank ? "_half_tank" : "") +
           (settings.smoothing_ratio != OwscBodies::default_smoothing_ratio ? "_h" + std::to_string(settings.smoothing_ratio) : "");
}

RunFiles OwscCaseOptions::runFiles(const std::string &name, InitialParticles kind, const RunSettings &s) const
{
    const std::string base = run.output + "/" + name + "_" + nameOf(kind);
    RunFiles files;
    files.csv = base + ".csv", files.restart = base + ".restart", files.picture = base + "_speed.svg";
    files.snapshots = run.output + "/snapshots_" + nameOf(kind);
    // Everything but the end time, the restart interval and the threads changes what the run
    // computes or records.
    files.identity.add("case", name).add("dimensions", Dimensions).add("initial", nameOf(kind)).add("dx", dx());
    files.identity.add("flap", with_flap).add("c0", c0()).add("smoothing_ratio", s.smoothing_ratio);
    files.identity.add("kernel_correction", s.kernel_correction);
    if constexpr (Dimensions == 3)
        files.identity.add("half_tank", half_tank);
    files.identity.add("settle", s.settle).add("sample", s.sample).add("wave_height", s.wave_height).add("period", s.period);
    files.identity.add("ramp", s.ramp).add("stroke_gain", s.stroke_gain).add("beach_rate", s.beach_rate).add("settle_rate", s.settle_rate);
    files.identity.add("flap_mass", s.flap.mass).add("flap_inertia", s.flap.inertia).add("inertia_about_hinge", s.flap.inertia_about_hinge);
    files.identity.add("centre_of_mass_x", s.flap.centre_of_mass[0]).add("centre_of_mass_y", s.flap.centre_of_mass[1]);
    files.identity.add("pto_damping", s.flap.damping).add("snapshot_interval", s.snapshot_interval).add("picture_time", s.picture_time);
    if (kind == InitialParticles::fitted)
        files.identity.add("relax_steps", fitting.relax_steps).add("perturbation", fitting.perturbation).add("seed", (long long)fitting.seed);
    return files;
}

OwscCommandLine::OwscCommandLine(const std::string &name, int resolution, double end_time, const std::string &stroke)
    : FluidCaseCommandLine("OWSC: regular waves (H = 0.2 m, T = 2 s) on a hinged flap in Wei et al.'s wave tank "
                           "(--resolution: particles across the flap's 0.12 m; 4 is dx = 0.03 m).",
                           resolution, "output/" + name, end_time, "s", 0.02),
      name_(name)
{
    options_.stroke = stroke;
    RunSettings &s = options_.settings;
    addOptions()                                                                                                       //
        ("initial", po::value(&initial_)->default_value(initial_), "initial particles: lattice, fitted or both")      //
        ("settle", po::value(&s.settle)->default_value(s.settle), "settling before the waves, s")                     //
        ("wave-height", po::value(&s.wave_height)->default_value(s.wave_height), "target wave height, m")             //
        ("period", po::value(&s.period)->default_value(s.period), "wave period, s")                                   //
        ("snapshot-interval", po::value(&s.snapshot_interval)->default_value(0.0),
         "seconds between VTP snapshots of every body, with a .pvd for ParaView (0: none)")                           //
        ("allow-thin-flap", po::bool_switch(&allow_thin_flap_),
         "run with fewer than 3 particles across the flap (a coarse 3-D run): its wall condition is then marginal")  //
        ("no-flap", po::bool_switch(&no_flap_), "the empty tank (no flap, no base): the incident waves alone")        //
        ("picture-time", po::value(&s.picture_time)->default_value(s.picture_time),
         "time of the picture of the water coloured by speed, s (the end time if later)")                             //
        ("restart-interval", po::value(&s.restart_interval)->default_value(0.0),
         "seconds between restart files <output>/<case>_<initial>.restart (0: none)")                                 //
        ("resume", po::bool_switch(&s.resume), "continue each run from its restart file")                             //
        ("ramp", po::bool_switch(&s.ramp), "ramp the piston's stroke in over the first period")                       //
        ("stroke", po::value(&options_.stroke)->default_value(options_.stroke),
         "the piston's stroke: calibrated (empty-tank runs until WP04 sees --wave-height), biesel (linear theory's), "
         "or a number (Biesel's times it)")                                                                           //
        ("centre-of-mass", po::value(&centre_of_mass_)->default_value(centre_of_mass_),
         "where the flap's centre of mass is: centroid (of the flap's shape, a uniform flap) or hinge (SPHinXsys's "
         "model: gravity then turns the flap not at all, buoyancy alone rights it)")                                //
        ("inertia-about", po::value(&inertia_about_)->default_value(inertia_about_),
         "the axis the flap's 1.84 kg m^2 is about: centre (of mass, at the flap's centroid) or hinge")              //
        ("pto-damping", po::value(&s.flap.damping)->default_value(0.0), "linear damping on the hinge, N m s")         //
        ("c0-factor", po::value(&options_.c0_factor)->default_value(options_.c0_factor), "c0 / sqrt(g depth)")       //
        ("smoothing-ratio", po::value(&s.smoothing_ratio)->default_value(s.smoothing_ratio),
         "h / dx of every body (1.6 carries the waves to WP04 with less loss of height)")                            //
        ("kernel-correction", po::bool_switch(&s.kernel_correction),
         "correct the pressure term by each particle's kernel gradient correction matrix: the waves keep their "
         "height from the piston to the flap")                                                                       //
        ("relax-steps", po::value(&options_.fitting.relax_steps)->default_value(options_.fitting.relax_steps),
         "relaxation steps of the body-fitted particles")                                                            //
        ("regenerate", po::bool_switch(&options_.fitting.regenerate),
         "relax the body-fitted particles and calibrate the stroke again even if their files exist");
    if constexpr (Dimensions == 3)
        addOptions()("half-tank", po::bool_switch(&options_.half_tank),
                     "run the half of the tank in front of its centre plane across (z >= 2.29 m), the other half its mirror "
                     "image: half the particles for the same flow, as the tank, the flap and the waves are symmetric");
}

void OwscCommandLine::checkCaseOptions()
{
    OwscCaseOptions &o = options_;
    RunSettings &s = o.settings;
    o.run = FluidCaseCommandLine::options(), o.fluid = fluidOptions();
    s.end_time = o.fluid.end_time, s.sample = o.fluid.sample;
    o.fitting.seed = o.run.seed;
    o.with_flap = !no_flap_;
    if (initial_ != "lattice" && initial_ != "fitted" && initial_ != "both")
        throw InputError("--initial must be lattice, fitted or both, not '" + initial_ + "'");
    o.initial.clear();
    if (initial_ != "fitted")
        o.initial.push_back(InitialParticles::lattice);
    if (initial_ != "lattice")
        o.initial.push_back(InitialParticles::fitted);
    if (inertia_about_ != "centre" && inertia_about_ != "hinge")
        throw InputError("--inertia-about must be centre or hinge, not '" + inertia_about_ + "'");
    s.flap.inertia_about_hinge = inertia_about_ == "hinge";
    if (centre_of_mass_ != "centroid" && centre_of_mass_ != "hinge")
        throw InputError("--centre-of-mass must be centroid or hinge, not '" + centre_of_mass_ + "'");
    s.flap.centre_of_mass = centre_of_mass_ == "hinge" ? OwscGeometry::hinge() : OwscGeometry::flapCentroid();
    const int resolution = o.run.resolution;
    if (resolution < 3 && !(allow_thin_flap_ && resolution >= 2))
        throw InputError("--resolution " + std::to_string(resolution) +
                         " puts fewer than 3 particles across the flap's thickness; the flap's wall condition needs 3 (2 with --allow-thin-flap)");
    if (!(s.settle >= 0.0) || !(s.end_time > s.settle))
        throw InputError("--end-time must exceed --settle >= 0, got --settle " + shortNumber(s.settle) + " and --end-time " + shortNumber(s.end_time));
    if (o.fitting.relax_steps < 0)
        throw InputError("--relax-steps must be >= 0, got " + std::to_string(o.fitting.relax_steps));
    for (const auto &[name, value] : {std::pair<const char *, Real>{"--snapshot-interval", s.snapshot_interval},
                                      {"--restart-interval", s.restart_interval}, {"--picture-time", s.picture_time}})
        if (!(value >= 0.0) || !std::isfinite(value))
            throw InputError(std::string(name) + " must be finite and >= 0, got " + shortNumber(value));
    if (!(o.c0_factor > 0.0 && o.c0_factor <= 100.0))
        throw InputError("--c0-factor must lie in (0, 100] (c0 / sqrt(g depth); above 100 the acoustic steps are far smaller "
                         "than weak compressibility needs), got " + shortNumber(o.c0_factor));
    if (!(s.wave_height >= 0.0) || !std::isfinite(s.wave_height))
        throw InputError("--wave-height must be finite and >= 0, got " + shortNumber(s.wave_height));
    if (!(s.period > 0.0) || !std::isfinite(s.period))
        throw InputError("--period must be positive and finite, got " + shortNumber(s.period));
    const Real wavelength = 2.0 * M_PI / waveNumber(2.0 * M_PI / s.period, OwscGeometry::depth, OwscGeometry::g);
    if (wavelength < fewest_spacings_per_wavelength * o.dx())
        throw InputError("--period " + shortNumber(s.period) + " s makes waves " + shortNumber(wavelength) + " m long, fewer than " +
                         shortNumber(fewest_spacings_per_wavelength) + " spacings (dx = " + shortNumber(o.dx()) + " m): the particles cannot carry them");
    // The fluid in front of the flap must not see the fluid behind it: (resolution + 1) dx apart.
    const Real ratio = s.smoothing_ratio;
    if (!(ratio >= 1.0 && ratio <= 2.5))
        throw InputError("--smoothing-ratio must lie in [1, 2.5], not " + std::to_string(ratio));
    if (o.with_flap && !(resolution + 1.0 > 2.0 * ratio + 1e-9))
        throw InputError("--smoothing-ratio " + std::to_string(ratio) + ": the kernel's reach of " + std::to_string(2.0 * ratio) +
                         " dx passes through a flap " + std::to_string(resolution) +
                         " particles thick to the water behind it; take a finer --resolution or a smaller ratio");
    if (!(s.flap.damping >= 0.0) || !std::isfinite(s.flap.damping))
        throw InputError("--pto-damping must be finite and >= 0, got " + shortNumber(s.flap.damping));
    const HingedBodyProperties hinge = hingedFlap(s.flap); // refuses an impossible inertia
    const Real inertia_about_hinge = hinge.inertia + hinge.mass * (hinge.centre_of_mass - hinge.hinge).squaredNorm();
    if (s.flap.damping > 0.0 && inertia_about_hinge / s.flap.damping < shortest_damping_time)
        throw InputError("--pto-damping " + shortNumber(s.flap.damping) + " N m s would stop the flap within " +
                         shortNumber(inertia_about_hinge / s.flap.damping) + " s (its inertia about the hinge over the damping), less than " +
                         shortNumber(shortest_damping_time) + " s: beyond any power take-off, and too stiff for the hinge; at most " +
                         shortNumber(inertia_about_hinge / shortest_damping_time) + " N m s");
    s.calibrated_stroke = o.stroke == "calibrated" && s.wave_height > 0.0;
    if (o.stroke != "calibrated" && o.stroke != "biesel")
    {
        char *end = nullptr;
        s.stroke_gain = std::strtod(o.stroke.c_str(), &end);
        if (end == o.stroke.c_str() || *end != '\0' || !(s.stroke_gain > 0.0) || !std::isfinite(s.stroke_gain))
            throw InputError("--stroke must be calibrated, biesel or a positive number (Biesel's stroke times it), not '" + o.stroke + "'");
    }
    // Every run to resume has its restart file, before the first one runs.
    for (const InitialParticles kind : o.initial)
    {
        if (!s.resume || o.fluid.dry_run)
            continue;
        const std::string restart = o.runFiles(name_, kind, s).restart;
        std::error_code error; // a name too long, a folder not searchable: said, not thrown as filesystem_error
        const bool there = std::filesystem::exists(restart, error);
        if (error)
            throw InputError("--resume: cannot look for the restart file '" + restart + "' of the " + nameOf(kind) +
                             " run: " + error.message());
        if (!there)
            throw InputError("--resume: there is no restart file '" + restart + "' of the " + nameOf(kind) +
                             " run (--restart-interval writes it)");
    }
}

RunSettings strokeSettings(const OwscCaseOptions &options, const OwscGeometry &geometry)
{
    RunSettings s = options.settings;
    requireMakeableWave(geometry, PistonWaveMaker(pistonWave(s)));
    if (s.calibrated_stroke && !options.fluid.dry_run)
    {
        s.stroke_gain = calibratedStrokeGain(s, geometry.dx, options.c0(), options.run.threads, options.run.output,
                                             options.fitting.regenerate);
        requireMakeableWave(geometry, PistonWaveMaker(pistonWave(s)));
    }
    return s;
}

void printEstimate(const std::string &name, OwscBodies &bodies, const OwscCaseOptions &options, const RunSettings &s)
{
    const OwscGeometry &g = bodies.geometry;
    const PistonWaveMaker maker(pistonWave(s));
    const std::size_t particles = bodies.water.particles().size() + bodies.solidParticles();
    const FluidRunEstimate estimate(particles, s.end_time, options.c0(), std::sqrt(g.g * g.depth), s.smoothing_ratio * g.dx);
    std::cout << name << ": dx = " << g.dx << " m, " << (g.half ? "the half tank z >= " + shortNumber(g.centrePlane().at) + " m (the other half its mirror image), " : "")
              << bodies.water.particles().size() << " water and "
              << bodies.solidParticles() << " solid particles (flap " << (bodies.flap() ? bodies.flap()->particles().size() : 0)
              << "), c0 = " << options.c0() << " m/s, piston stroke " << maker.stroke() << " m (Biesel's times " << s.stroke_gain
              << (s.calibrated_stroke ? (options.fluid.dry_run ? ", to be calibrated in the empty tank" : ", calibrated") : "")
              << "; k = " << maker.waveNumber() << " 1/m, L = " << maker.wavelength() << " m), about "
              << std::llround(estimate.acoustic_steps) << " acoustic steps to " << s.end_time << " s per run, about "
              << estimate.bytes / 1e6 << " MB, about " << std::llround(estimate.seconds() / 60.0) << " min per run on 2 cores\n";
    estimate.requireMemory();
}

void OwscRuns::add(InitialParticles kind, const OwscRecord &record, OwscBodies &bodies)
{
    const std::string name = nameOf(kind);
    records_[name] = record;
    figures_[name] = figuresOf(record, settings_, bodies.water.particlesLost(), options_.run.resolution);
    printFigures(name, figures_[name], record, bodies.water.particles().size() + bodies.solidParticles());
}

int OwscRuns::report() const
{
    plotRuns(options_.run.output, records_);
    if (figures_.size() == 2)
    {
        const RunFigures &l = figures_.at("lattice"), &f = figures_.at("fitted");
        std::cout << std::setprecision(3) << "  lattice - fitted: WP04 height " << l.wp04.height - f.wp04.height
                  << " m, flap amplitude " << 0.5 * (l.angle.height - f.angle.height) << " deg, phase " << l.phase - f.phase
                  << " deg\n";
    }
    std::cout << "  peak memory " << peakResidentMemoryBytes() / 1e6 << " MB\n";
    printFilesWritten(std::cout);
    if (!options_.fluid.check)
        return 0;
    return checkFigures(figures_, settings_, options_.with_flap) ? 0 : 1;
}
} // namespace bodyfit::owsc
