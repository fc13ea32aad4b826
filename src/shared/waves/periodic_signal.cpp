#include "periodic_signal.h"

#include <algorithm>
#include <complex>

namespace bodyfit
{
PeriodicFigures periodicFigures(const std::vector<Real> &t, const std::vector<Real> &v, Real t0, Real t1, Real T)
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
            return PeriodicFigures{};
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

Real phaseLagDegrees(const std::vector<Real> &t, const std::vector<Real> &a, const std::vector<Real> &b, Real omega,
                     Real t0, Real t1)
{
    std::complex<Real> ca = 0.0, cb = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= t0 && t[i] <= t1 && std::isfinite(a[i]) && std::isfinite(b[i]))
        {
            const std::complex<Real> e = std::polar(1.0, -omega * t[i]);
            ca += a[i] * e, cb += b[i] * e;
        }
    const Real lag = std::remainder(std::arg(ca) - std::arg(cb), 2.0 * M_PI);
    return lag * 180.0 / M_PI;
}
} // namespace bodyfit
