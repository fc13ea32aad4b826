// One run of the OWSC case on bodies already generated: 1 s of settling (the whole water damped,
// the flap held), then the piston makes regular waves while the flap, a Simbody pin, turns under
// the fluid's pressure and viscous load. Coupling per acoustic step, before the fluid's step:
// piston to its prescribed position; the fluid's load on the flap (torque about the hinge) to
// Simbody, which integrates over the same step; the flap's particles to the body's new state.
// Recorded every `sample`: the paper's three wave probes and one 1 m from the piston (WP00: the
// wave the maker makes, past its evanescent near field), the flap's angle and angular velocity, the four
// face sensors (moving with the flap), and the force and torque on it.
#pragma once

#include "damping_zone.h"
#include "fluid_probe.h"
#include "fluid_time_stepper.h"
#include "free_surface_elevation.h"
#include "hinged_body_coupling.h"
#include "owsc_bodies.h"
#include "piston_wave_maker.h"
#include "prescribed_motion.h"
#include "particle_picture.h"
#include "restart_file.h"
#include "snapshot_series.h"
#include "time_series_csv.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <memory>

namespace owsc
{
/** The flap's mass properties: Wei et al. give 33.04 kg and 1.84 kg m^2 without saying about which
 *  axis; the default takes it about the centre of mass, put at the flap's centroid. */
struct FlapModel
{
    Real mass = 33.04;
    Real inertia = 1.84;
    bool inertia_about_hinge = false;
    Vecd centre_of_mass = OwscGeometry::flapCentroid();
    Real damping = 0.0; // N m s, a power take-off on the hinge
};

struct RunSettings
{
    Real settle = 1.0, end_time = 13.0, sample = 0.02; // s
    Real wave_height = 0.2, period = 2.0;
    bool ramp = false;
    Real stroke_gain = 1.0;          // the piston's stroke is Biesel's times this
    Real smoothing_ratio = OwscBodies::default_smoothing_ratio; // h / dx of every body
    bool calibrated_stroke = false;  // stroke_gain from the empty tank (owsc_wave_calibration.h)
    Real beach_rate = 5.0, settle_rate = 10.0; // 1/s, damping of the beach and of the settling water
    Real snapshot_interval = 0.0;              // s between VTP snapshots (0: none)
    Real restart_interval = 0.0;               // s between restart files (0: none)
    bool resume = false;                       // continue from the restart file
    Real picture_time = 10.0;                  // s: the picture of the water coloured by speed
    FlapModel flap;
};

/** WP00, the probe of the wave the piston makes: about 1.5 depths from it. */
constexpr Real maker_probe_x = 1.0;

/** The time series of one run, column by column as in the CSV. */
struct OwscRecord
{
    static inline const std::vector<std::string> columns = {"time", "WP00", "WP04", "WP05", "WP12", "angle", "angular_velocity",
                                                            "PS01", "PS03", "PS05", "PS13", "force_x", "force_y", "torque"};
    std::vector<std::vector<Real>> values = std::vector<std::vector<Real>>(columns.size());
    const std::vector<Real> &operator[](const std::string &name) const
    {
        return values[std::find(columns.begin(), columns.end(), name) - columns.begin()];
    }
    FluidStepStatistics statistics;
    Real simbody_seconds = 0.0;
};

inline HingedBodyProperties hingedFlap(const FlapModel &model)
{
    HingedBodyProperties p;
    p.mass = model.mass, p.centre_of_mass = model.centre_of_mass, p.hinge = OwscGeometry::hinge();
    p.damping = model.damping, p.gravity = OwscGeometry::g;
    const Real arm2 = (p.centre_of_mass - p.hinge).squaredNorm();
    p.inertia = model.inertia_about_hinge ? model.inertia - model.mass * arm2 : model.inertia;
    if (!(p.inertia > 0.0))
        throw InputError("flap: an inertia of " + std::to_string(model.inertia) + " kg m^2 about the hinge is less than m d^2 = " +
                         std::to_string(model.mass * arm2) + " with the centre of mass given");
    return p;
}

/** The rows of an earlier run's CSV up to `time` (a resumed run's record starts with them). */
inline void readRecord(const std::string &csv_path, Real time, OwscRecord &record)
{
    std::ifstream in(csv_path);
    std::string line;
    std::getline(in, line); // the header
    while (std::getline(in, line))
    {
        std::vector<Real> row;
        std::stringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');)
            row.push_back(std::strtod(cell.c_str(), nullptr));
        if (row.size() != OwscRecord::columns.size() || row[0] > time)
            break;
        for (std::size_t c = 0; c < row.size(); ++c)
            record.values[c].push_back(row[c]);
    }
}

/** The water around the flap coloured by speed, the solids in grey (in 3-D, the centre plane). */
inline void writeSpeedPicture(OwscBodies &bodies, Real time, const std::string &path)
{
    const OwscGeometry &g = bodies.geometry;
    std::ostringstream title;
    title << "OWSC at t = " << time << " s: speed (m/s)";
    ParticlePicture picture(title.str(), g.point(4.0, 0.0), g.point(12.0, g.height), 1600.0, 0.5 * g.tank_width);
    picture.addColoured(bodies.water, "Velocity", 0.0, 1.0, "speed, m/s");
    for (SolidBody *solid : bodies.solids())
        picture.addPlain(*solid);
    picture.write(path);
}

inline OwscRecord simulate(OwscBodies &bodies, const RunSettings &settings, const std::string &csv_path,
                           const std::string &snapshot_folder, const std::string &restart_path,
                           const std::string &picture_path = "")
{
    const OwscGeometry &g = bodies.geometry;
    FluidBody &water = bodies.water;
    bodies.initialize();
    InnerRelation water_inner(water);
    std::vector<SPHBody *> walls;
    for (SolidBody *solid : bodies.solids())
        walls.push_back(solid);
    ContactRelation water_walls(water, walls);
    ComplexRelation water_complex(water_inner, water_walls);
    FluidTimeStepperOptions options;
    options.gravity = -g.g * Vecd::Unit(1);
    options.reference_speed = std::sqrt(g.g * g.depth);
    FluidTimeStepper stepper(water_complex, options);

    // Settling: the whole water damped; then a numerical beach over the last 5 m.
    const BoxShape everywhere("Everywhere", g.domain().lower, g.domain().upper);
    BodyPartByParticle all_water(water, "AllWater", everywhere);
    SimpleDynamics<DampingZone> settling(all_water, settings.settle_rate);
    Vecd beach_lower = g.domain().lower;
    beach_lower[0] = g.length - g.beach_length;
    const BoxShape beach_box("Beach", beach_lower, g.domain().upper);
    BodyPartByCell beach(water, "Beach", beach_box);
    SimpleDynamics<DampingZone> beach_damping(beach, settings.beach_rate, 0, g.length - g.beach_length, g.length);
    stepper.addAdvectionStepAction([&](Real time, Real dt) {
        if (time < settings.settle)
            settling.exec(dt);
        beach_damping.exec(dt);
    });

    PistonWaveMakerSettings wave;
    wave.wave_height = settings.wave_height, wave.period = settings.period, wave.depth = g.depth, wave.g = g.g;
    wave.start = settings.settle, wave.ramp = settings.ramp, wave.stroke_gain = settings.stroke_gain;
    const PistonWaveMaker maker(wave);
    BodyPartByParticle plate(bodies.piston, "Plate", everywhere);
    SimpleDynamics<PrescribedMotion> piston_motion(plate, maker.motionFunction());

    // The flap on its hinge, and its sensors; the empty tank has neither.
    SolidBody *flap = bodies.flap();
    std::unique_ptr<HingedBodyCoupling> hinge;
    if (flap) // a 2-D load is per metre of the flap's width
        hinge = std::make_unique<HingedBodyCoupling>(*flap, water, hingedFlap(settings.flap), Dimensions == 2 ? g.flap_width : 1.0);
    stepper.addAcousticStepAction([&](Real end, Real dt) {
        piston_motion.setTime(end);
        piston_motion.exec();
        bodies.piston.updateCellLinkedList();
        if (!hinge || end <= settings.settle)
            return;
        if (!hinge->released())
            hinge->release(end - dt);
        hinge->acousticStep(dt);
    });

    const int up = 1; // y, in 2-D and 3-D
    const FreeSurfaceElevation wp00(water, g.point(maker_probe_x, 0.0), up), wp04(water, g.point(3.99, 0.0), up),
        wp05(water, g.point(7.02, 0.0), up), wp12(water, g.point(8.82, 0.0), up);
    ContactRelation sensors_water(bodies.sensors, {&water});
    InteractionDynamics<PressureProbe> face_pressure(sensors_water, "Pressure");
    const std::vector<Vecd> sensors_at_rest = bodies.sensors.particles().positions();

    std::unique_ptr<SnapshotSeries> snapshots;
    if (settings.snapshot_interval > 0.0)
        snapshots = std::make_unique<SnapshotSeries>(bodies.particleBodies(), snapshot_folder, settings.snapshot_interval);
    OwscRecord record;
    long first_sample = 0;
    if (settings.resume)
    {
        // Everything a run carries between steps: the particles (with the piston's and the
        // flap's positions), the stepper's time and counts, the flap's Simbody state.
        const RestartState state = readRestartFile(restart_path, bodies.system);
        FluidStepStatistics counts;
        counts.advection_steps = state.counter("advection_steps"), counts.acoustic_steps = state.counter("acoustic_steps");
        counts.list_builds = state.counter("list_builds");
        counts.particle_acoustic_steps = state.value("particle_acoustic_steps"), counts.seconds = state.value("seconds");
        stepper.resume(state.time, counts);
        if (hinge)
            hinge->restore(state, "flap_");
        readRecord(csv_path, state.time, record);
        first_sample = std::lround(state.time / settings.sample) + 1;
        if (snapshots)
            snapshots->resumeAt(state.time);
        std::cout << "  resumed from " << restart_path << " at t = " << state.time << " s\n";
    }
    const auto writeRestart = [&](Real time) {
        RestartState state;
        state.time = time;
        const FluidStepStatistics &counts = stepper.statistics();
        state.counters = {{"advection_steps", std::int64_t(counts.advection_steps)},
                          {"acoustic_steps", std::int64_t(counts.acoustic_steps)},
                          {"list_builds", std::int64_t(counts.list_builds)}};
        state.values = {{"particle_acoustic_steps", counts.particle_acoustic_steps}, {"seconds", counts.seconds}};
        if (hinge)
            hinge->save(state, "flap_");
        writeRestartFile(restart_path, bodies.system, state);
    };
    TimeSeriesCsv csv = settings.resume ? TimeSeriesCsv(csv_path, OwscRecord::columns, stepper.time())
                                        : TimeSeriesCsv(csv_path, OwscRecord::columns);
    const long samples = std::lround(std::floor(settings.end_time / settings.sample + 1e-9));
    const long restart_every = settings.restart_interval > 0.0 ? std::max(1L, std::lround(settings.restart_interval / settings.sample)) : 0;
    for (long k = first_sample; k <= samples; ++k)
    {
        stepper.advanceTo(std::min<Real>(k * settings.sample, settings.end_time));
        water.updateCellLinkedList(); // the probes read the particles where they are now
        std::vector<Real> row = {stepper.time(), wp00.measure() - g.depth, wp04.measure() - g.depth,
                                 wp05.measure() - g.depth, wp12.measure() - g.depth};
        if (hinge)
        {
            for (std::size_t s = 0; s < sensors_at_rest.size(); ++s)
                bodies.sensors.particles().positions()[s] = hinge->transform(sensors_at_rest[s]);
            face_pressure.exec();
            const FluidLoad load = hinge->load();
            row.insert(row.end(), {hinge->state().angle * 180.0 / M_PI, hinge->state().angular_velocity});
            for (std::size_t s = 0; s < sensors_at_rest.size(); ++s)
                row.push_back(face_pressure.value(s));
            row.insert(row.end(), {load.force()[0], load.force()[1], load.torque[2]});
        }
        row.resize(OwscRecord::columns.size(), NAN); // no flap: its columns are NaN
        csv.writeRow(row);
        if (snapshots)
            snapshots->writeIfDue(stepper.time());
        const Real picture_at = std::min<Real>(settings.picture_time, settings.end_time);
        if (!picture_path.empty() && stepper.time() >= picture_at - 1e-9 && stepper.time() < picture_at + settings.sample - 1e-9)
            writeSpeedPicture(bodies, stepper.time(), picture_path);
        for (std::size_t c = 0; c < row.size(); ++c)
            record.values[c].push_back(row[c]);
        if (restart_every > 0 && (k % restart_every == 0 || k == samples))
            writeRestart(stepper.time());
    }
    record.statistics = stepper.statistics();
    record.simbody_seconds = hinge ? hinge->simbodySeconds() : 0.0;
    return record;
}
} // namespace owsc
