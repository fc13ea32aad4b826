#include "owsc_run.h"
#include "body_part.h"
#include "box_shape.h"
#include "damping_zone.h"
#include "fluid_probe.h"
#include "free_surface_elevation.h"
#include "hinged_body_coupling.h"
#include "particle_picture.h"
#include "piston_wave_maker.h"
#include "prescribed_motion.h"
#include "snapshot_series.h"
#include "time_series_csv.h"
#include "wave_limits.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

namespace bodyfit::owsc
{
const std::vector<Real> &OwscRecord::operator[](const std::string &name) const
{
    return values[std::find(columns.begin(), columns.end(), name) - columns.begin()];
}

HingedBodyProperties hingedFlap(const FlapModel &model)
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

PistonWaveMakerSettings pistonWave(const RunSettings &s)
{
    PistonWaveMakerSettings wave;
    wave.wave_height = s.wave_height, wave.period = s.period, wave.depth = OwscGeometry::depth, wave.g = OwscGeometry::g;
    wave.start = s.settle, wave.ramp = s.ramp, wave.stroke_gain = s.stroke_gain;
    return wave;
}

Real wp04From(const RunSettings &s)
{
    return s.settle + 3.99 / groupVelocity(2.0 * M_PI / s.period, OwscGeometry::depth, OwscGeometry::g) + s.period;
}

namespace
{
/** The water around the flap coloured by speed, the solids in grey (in 3-D, the centre plane). */
void writeSpeedPicture(OwscBodies &bodies, Real time, const std::string &path)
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
} // namespace

OwscRecord simulate(OwscBodies &bodies, const RunSettings &settings, const RunFiles &files)
{
    const OwscGeometry &g = bodies.geometry;
    FluidBody &water = bodies.water;
    bodies.initialize();
    InnerRelation water_inner(water);
    std::vector<SPHBody *> contacts; // the solids, and in the half tank the water's mirror image
    for (SolidBody *solid : bodies.solids())
        contacts.push_back(solid);
    std::vector<SPHBody *> images;
    std::unique_ptr<FluidMirror> mirror;
    if (FluidBody *water_images = bodies.waterImages())
    {
        mirror = std::make_unique<FluidMirror>(water, *water_images, g.centrePlane());
        images.push_back(water_images);
        contacts.push_back(water_images);
    }
    ContactRelation water_contacts(water, contacts);
    ComplexRelation water_complex(water_inner, water_contacts);
    FluidTimeStepperOptions options;
    options.gravity = -g.g * Vecd::Unit(1);
    options.reference_speed = std::sqrt(g.g * g.depth);
    options.kernel_gradient_correction = settings.kernel_correction;
    FluidTimeStepper stepper(water_complex, options);
    if (mirror)
        stepper.addMirror(*mirror);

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

    const PistonWaveMaker maker(pistonWave(settings));
    BodyPartByParticle plate(bodies.piston, "Plate", everywhere);
    SimpleDynamics<PrescribedMotion> piston_motion(plate, maker.motionFunction());

    // The flap on its hinge, and its sensors; the empty tank has neither.
    SolidBody *flap = bodies.flap();
    std::unique_ptr<HingedBodyCoupling> hinge;
    // A 2-D load is per metre of the flap's width; the half tank's is on half the flap.
    const Real load_scale = Dimensions == 2 ? g.flap_width : (g.half ? 2.0 : 1.0);
    if (flap)
        hinge = std::make_unique<HingedBodyCoupling>(*flap, water, hingedFlap(settings.flap), load_scale);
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
    const FreeSurfaceElevation wp00(water, g.point(maker_probe_x, 0.0), up, images), wp04(water, g.point(3.99, 0.0), up, images),
        wp05(water, g.point(7.02, 0.0), up, images), wp12(water, g.point(8.82, 0.0), up, images);
    std::vector<SPHBody *> sensed = {&water};
    sensed.insert(sensed.end(), images.begin(), images.end());
    ContactRelation sensors_water(bodies.sensors, sensed);
    InteractionDynamics<PressureProbe> face_pressure(sensors_water, "Pressure");
    const std::vector<Vecd> sensors_at_rest = bodies.sensors.particles().positions();

    std::unique_ptr<SnapshotSeries> snapshots;
    if (settings.snapshot_interval > 0.0)
        snapshots = std::make_unique<SnapshotSeries>(bodies.particleBodies(), files.snapshots, settings.snapshot_interval);
    RunRestart restart(files.restart, bodies.system, stepper, files.identity);
    if (hinge)
        restart.addHingedBody(*hinge, "flap_");
    OwscRecord record;
    long first_sample = 0;
    if (settings.resume)
    {
        record.values = restart.resume(OwscRecord::columns).values;
        if (!(stepper.time() < settings.end_time))
            throw InputError("restart file '" + files.restart + "' is at t = " + std::to_string(stepper.time()) +
                             " s, not before --end-time " + std::to_string(settings.end_time) + " s: nothing to continue");
        first_sample = std::lround(stepper.time() / settings.sample) + 1;
        if (snapshots)
            snapshots->resumeAt(stepper.time());
        std::cout << "  resumed from " << files.restart << " at t = " << stepper.time() << " s\n";
    }
    // The CSV is written from the record: after a resume, the restart's own rows first.
    TimeSeriesCsv csv(files.csv, OwscRecord::columns);
    for (std::size_t k = 0; k < record.values.front().size(); ++k)
    {
        std::vector<Real> row;
        for (const std::vector<Real> &column : record.values)
            row.push_back(column[k]);
        csv.writeRow(row);
    }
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
        if (!files.picture.empty() && stepper.time() >= picture_at - 1e-9 && stepper.time() < picture_at + settings.sample - 1e-9)
            writeSpeedPicture(bodies, stepper.time(), files.picture);
        for (std::size_t c = 0; c < row.size(); ++c)
            record.values[c].push_back(row[c]);
        if (restart_every > 0 && (k % restart_every == 0 || k == samples))
            restart.save({OwscRecord::columns, record.values});
    }
    record.statistics = stepper.statistics();
    record.simbody_seconds = hinge ? hinge->simbodySeconds() : 0.0;
    return record;
}
} // namespace bodyfit::owsc
