#include "periodic_signal.h"

#include <Eigen/Dense>

#include <algorithm>
#include <complex>

namespace bodyfit
{
namespace
{
constexpr int harmonics = 3;

/** f.fitted_height and f.noise from the samples in [f.start, f.end]; left NaN with fewer samples
 *  than the fit has unknowns. */
void fitHarmonics(const std::vector<Real> &t, const std::vector<Real> &v, Real T, PeriodicFigures &f)
{
    const Real omega = 2.0 * M_PI / T;
    std::vector<std::size_t> window;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= f.start - 1e-9 && t[i] <= f.end + 1e-9 && std::isfinite(v[i]))
            window.push_back(i);
    const int unknowns = 1 + 2 * harmonics;
    if (window.size() < std::size_t(2 * unknowns))
        return;
    Eigen::MatrixXd basis(window.size(), unknowns);
    Eigen::VectorXd values(window.size());
    for (std::size_t row = 0; row < window.size(); ++row)
    {
        const Real time = t[window[row]];
        basis(row, 0) = 1.0;
        for (int k = 1; k <= harmonics; ++k)
            basis(row, 2 * k - 1) = std::cos(k * omega * time), basis(row, 2 * k) = std::sin(k * omega * time);
        values[row] = v[window[row]];
    }
    const Eigen::VectorXd coefficients = basis.colPivHouseholderQr().solve(values);
    const Eigen::VectorXd fit = basis * coefficients;
    f.fitted_height = fit.maxCoeff() - fit.minCoeff();
    f.noise = std::sqrt((values - fit).squaredNorm() / Real(window.size()));
}
} // namespace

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
    fitHarmonics(t, v, T, f);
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
