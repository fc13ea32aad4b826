// Figures of a regular periodic signal over its last whole periods in a window: its height (crest
// to trough, averaged over the periods), its period (mean time between up-crossings of its mean)
// and its peak; the same height read from a fit of its mean and first three harmonics, which
// noise on the samples (a probe's particles) does not raise as it raises each raw crest and
// deepens each trough; and the phase of one signal against another, from their Fourier
// components at the signal's frequency.
#pragma once

#include "base_data_type.h"

#include <cmath>
#include <vector>

namespace bodyfit
{
struct PeriodicFigures
{
    Real height = NAN; // mean over the periods of (max - min)
    Real period = NAN; // mean spacing of up-crossings of the mean
    Real peak = NAN;   // largest value
    Real fitted_height = NAN; // max - min of the least-squares mean + 3 harmonics of 2 pi / T, at the samples
    Real noise = NAN;         // rms of the samples about that fit
    int periods = 0;   // whole periods in the window
    Real start = NAN, end = NAN;
};

/** Over the last whole periods of nominal length T between t0 and t1 of the samples (t, v); no
 *  figures (NaN, 0 periods) when the window holds no whole period or a period without data. */
PeriodicFigures periodicFigures(const std::vector<Real> &t, const std::vector<Real> &v, Real t0, Real t1, Real T);

/** The phase by which b lags a at angular frequency omega over [t0, t1], in degrees (-180, 180]. */
Real phaseLagDegrees(const std::vector<Real> &t, const std::vector<Real> &a, const std::vector<Real> &b, Real omega,
                     Real t0, Real t1);
} // namespace bodyfit
