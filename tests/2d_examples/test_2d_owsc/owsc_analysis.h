// Figures of regular periodic signals over whole periods at the end of a run: wave height (crest
// to trough, averaged over the periods), period (mean time between up-crossings of the mean),
// amplitude, the phase of one signal against another (from their Fourier components at the wave
// frequency) and peaks.
#pragma once

#include "piston_wave_maker.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace owsc
{
using bodyfit::Real;

struct PeriodicFigures
{
    Real height = NAN;  // mean over the periods of (max - min)
    Real period = NAN;  // mean spacing of up-crossings of the mean
    Real peak = NAN;    // largest value
    int periods = 0;    // whole periods in the window
    Real start = NAN, end = NAN;
};

/** Over the last whole periods of nominal length T between t0 and t1. */
inline PeriodicFigures periodicFigures(const std::vector<Real> &t, const std::vector<Real> &v, Real t0, Real t1, Real T)
{
    PeriodicFigures f;
    f.periods = std::max(0, static_cast<int>(std::floor((t1 - t0) / T + 1e-9)));
    if (f.periods < 1)
        return f;
    f.end = t1, f.start = t1 - f.periods * T;
    Real height_sum = 0.0, mean = 0.0;
    int count = 0;
    for (int k = 0; k < f.periods; ++k)
    {
        Real low = INFINITY, high = -INFINITY;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] >= f.start + k * T - 1e-9 && t[i] <= f.start + (k + 1) * T + 1e-9 && std::isfinite(v[i]))
                low = std::min(low, v[i]), high = std::max(high, v[i]), mean += v[i], ++count;
        if (!(high >= low))
            return PeriodicFigures{}; // a period without data: no figures
        height_sum += high - low;
        f.peak = std::isfinite(f.peak) ? std::max(f.peak, high) : high;
    }
    f.height = height_sum / f.periods;
    mean /= std::max(count, 1);
    std::vector<Real> crossings;
    for (std::size_t i = 1; i < t.size(); ++i)
        if (t[i - 1] >= f.start && t[i] <= f.end && v[i - 1] < mean && v[i] >= mean)
            crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (mean - v[i - 1]) / (v[i] - v[i - 1]));
    if (crossings.size() >= 2)
        f.period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
    return f;
}

/** The phase by which b lags a at angular frequency omega over [t0, t1], in degrees (-180, 180]. */
inline Real phaseLagDegrees(const std::vector<Real> &t, const std::vector<Real> &a, const std::vector<Real> &b, Real omega,
                            Real t0, Real t1)
{
    std::complex<Real> ca = 0.0, cb = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= t0 && t[i] <= t1 && std::isfinite(a[i]) && std::isfinite(b[i]))
        {
            const std::complex<Real> e = std::polar(1.0, -omega * t[i]);
            ca += a[i] * e, cb += b[i] * e;
        }
    Real lag = std::arg(ca) - std::arg(cb);
    lag = std::remainder(lag, 2.0 * M_PI);
    return lag * 180.0 / M_PI;
}

/** Linear group velocity at depth h: (omega / k) (1 + 2kh / sinh 2kh) / 2. */
inline Real groupVelocity(Real omega, Real depth, Real g)
{
    const Real k = bodyfit::waveNumber(omega, depth, g), kh2 = 2.0 * k * depth;
    return 0.5 * omega / k * (1.0 + kh2 / std::sinh(kh2));
}
} // namespace owsc
