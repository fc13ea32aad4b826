// One run of the OWSC case on bodies already generated: `settle` seconds of settling (the whole
// water damped, the flap held), then the piston makes regular waves while the flap, a Simbody pin,
// turns under the fluid's pressure and viscous load. Coupling per acoustic step, before the
// fluid's step: piston to its prescribed position; the fluid's load on the flap (torque about the
// hinge) to Simbody, which integrates over the same step; the flap's particles to the body's new
// state. Recorded every `sample`: the paper's three wave probes and one 1 m from the piston (WP00:
// the wave the maker makes, past its evanescent near field), the flap's angle and angular
// velocity, the four face sensors (moving with the flap), and the force and torque on it.
#pragma once

#include "fluid_time_stepper.h"
#include "hinged_rigid_body.h"
#include "owsc_bodies.h"
#include "piston_wave_maker.h"
#include "run_restart.h"

#include <string>
#include <vector>

namespace bodyfit::owsc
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
    Real stroke_gain = 1.0;                                      // the piston's stroke is Biesel's times this
    Real smoothing_ratio = OwscBodies::default_smoothing_ratio; // h / dx of every body
    bool kernel_correction = false;                              // the pressure term kernel-gradient corrected
    bool calibrated_stroke = false;                              // stroke_gain from the empty tank
    Real beach_rate = 5.0, settle_rate = 10.0;                   // 1/s, damping of the beach and of the settling water
    Real snapshot_interval = 0.0;                                // s between VTP snapshots (0: none)
    Real restart_interval = 0.0;                                 // s between restart files (0: none)
    bool resume = false;                                         // continue from the restart file
    Real picture_time = 10.0;                                    // s: the picture of the water coloured by speed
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
    const std::vector<Real> &operator[](const std::string &name) const;
    FluidStepStatistics statistics;
    Real simbody_seconds = 0.0;
};

/** Where a run writes: its CSV, and optionally its snapshots' folder, restart file and picture
 *  (empty: none); the identity a restart file carries. */
struct RunFiles
{
    std::string csv, snapshots, restart, picture;
    RunIdentity identity;
};

/** The hinge's properties for the flap's model; InputError for an inertia about the hinge below
 *  m d^2. */
HingedBodyProperties hingedFlap(const FlapModel &model);

/** The piston's wave for these settings in the OWSC tank: from `settle`, ramped with `ramp`. */
PistonWaveMakerSettings pistonWave(const RunSettings &settings);

/** The start of WP04's whole periods: after the first wave has passed it at the group velocity,
 *  plus one period. */
Real wp04From(const RunSettings &s);

/** Runs to settings.end_time (from the restart file with settings.resume) and returns the record. */
OwscRecord simulate(OwscBodies &bodies, const RunSettings &settings, const RunFiles &files);
} // namespace bodyfit::owsc
