// Regular waves from a piston wave maker, by linear theory: the wave number from the dispersion
// relation omega^2 = g k tanh(k h), and the piston stroke S that makes waves of height H in
// depth h (Biesel's transfer function H / S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh)). The piston
// moves as X(t) = (S/2) sin(omega (t - start)) from `start`, optionally ramped in smoothly over
// the first period. A stroke gain scales Biesel's stroke, for a stroke calibrated against the
// height a run actually makes (wave_height_calibration.h).
#pragma once

#include "prescribed_motion.h"

namespace bodyfit
{
/** k from omega^2 = g k tanh(k h) by Newton's method. Throws InputError unless omega, depth and
 *  g are positive and finite. */
Real waveNumber(Real omega, Real depth, Real g);

struct PistonWaveMakerSettings
{
    Real wave_height = 0.0; // m, crest to trough
    Real period = 0.0;      // s
    Real depth = 0.0;       // m, still water at the piston
    Real g = 9.81;
    Real start = 0.0;       // s, the piston is at rest before
    bool ramp = false;      // ramp the stroke in over the first period
    Real stroke_gain = 1.0; // the stroke is Biesel's times this
};

class PistonWaveMaker
{
  public:
    /** Throws InputError for a non-positive period or depth, a negative height or a
     *  non-positive stroke gain. */
    explicit PistonWaveMaker(const PistonWaveMakerSettings &settings);

    Real waveNumber() const { return k_; }
    Real wavelength() const;
    Real angularFrequency() const { return omega_; }
    /** Full stroke S (twice the amplitude of X): Biesel's times the stroke gain. */
    Real stroke() const { return stroke_; }
    /** Biesel's H / S at this wave number and depth. */
    Real heightToStroke() const;
    /** The piston's displacement along x, velocity and acceleration at a time. */
    RigidMotionState motion(Real time) const;
    /** motion() as the function PrescribedMotion takes. */
    MotionFunction motionFunction() const;

  private:
    PistonWaveMakerSettings settings_;
    Real omega_, k_, stroke_;
};
} // namespace bodyfit
