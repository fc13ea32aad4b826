// Periodic-signal figures and linear wave theory's limits against closed forms.
#include "periodic_signal.h"
#include "piston_wave_maker.h"
#include "wave_limits.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bodyfit;

namespace
{
struct Sampled
{
    std::vector<Real> t, a, b;
};

/** a = mean + A sin(omega t), b the same lagging by `lag` radians, every dt from 0 to t_end. */
Sampled sines(Real mean, Real amplitude, Real period, Real lag, Real dt, Real t_end)
{
    Sampled s;
    const Real omega = 2.0 * M_PI / period;
    for (int k = 0; k * dt <= t_end + 1e-12; ++k)
    {
        const Real t = k * dt;
        s.t.push_back(t);
        s.a.push_back(mean + amplitude * std::sin(omega * t));
        s.b.push_back(mean + amplitude * std::sin(omega * t - lag));
    }
    return s;
}
} // namespace

TEST(PeriodicFigures, ASampledSineHasItsHeightPeriodAndPeak)
{
    // 100 samples a period, the crests and troughs among them: the height is exact to round-off;
    // the period, from up-crossings interpolated linearly where the sine is straightest, too.
    const Sampled s = sines(0.3, 0.1, 2.0, 0.0, 0.02, 10.0);
    const PeriodicFigures f = periodicFigures(s.t, s.a, 3.0, 10.0, 2.0);
    EXPECT_EQ(f.periods, 3);
    EXPECT_NEAR(f.start, 4.0, 1e-12);
    EXPECT_NEAR(f.height, 0.2, 1e-12);
    EXPECT_NEAR(f.peak, 0.4, 1e-12);
    EXPECT_NEAR(f.period, 2.0, 1e-9);
}

TEST(PeriodicFigures, TheHarmonicFitReadsTheHeightThroughNoise)
{
    // A Stokes-like wave (a second harmonic a tenth of the first) plus a noise of 5 % of the
    // height: the raw crests and troughs take the noise's extremes, the fit keeps the wave's own.
    const Real period = 2.0, omega = 2.0 * M_PI / period, dt = 0.02;
    std::vector<Real> t, v, clean;
    unsigned state = 12345;
    const auto uniform = [&state] { // in [-1, 1)
        state = state * 1103515245u + 12345u;
        return Real((state >> 8) & 0xffff) / 32768.0 - 1.0;
    };
    for (int k = 0; k * dt <= 10.0 + 1e-12; ++k)
    {
        t.push_back(k * dt);
        clean.push_back(0.1 * std::sin(omega * t.back()) - 0.01 * std::cos(2.0 * omega * t.back()));
        v.push_back(clean.back() + 0.01 * std::sqrt(3.0) * uniform()); // rms 0.01
    }
    const PeriodicFigures exact = periodicFigures(t, clean, 2.0, 10.0, period);
    const PeriodicFigures noisy = periodicFigures(t, v, 2.0, 10.0, period);
    EXPECT_NEAR(exact.fitted_height, exact.height, 1e-12);
    EXPECT_NEAR(exact.noise, 0.0, 1e-12);
    // Raw, each crest and trough is a few rms off: the height is biased up by more than 2 rms.
    EXPECT_GT(noisy.height - exact.height, 0.02);
    // The fit averages 400 samples into 7 coefficients: off by about 0.01 sqrt(7 / 400), not the noise's rms.
    EXPECT_NEAR(noisy.fitted_height, exact.height, 0.004);
    EXPECT_NEAR(noisy.noise, 0.01, 0.001);
}

TEST(PeriodicFigures, AWindowWithoutAWholePeriodOrWithoutDataHasNoFigures)
{
    const Sampled s = sines(0.0, 1.0, 2.0, 0.0, 0.02, 10.0);
    const PeriodicFigures short_window = periodicFigures(s.t, s.a, 8.5, 10.0, 2.0);
    EXPECT_EQ(short_window.periods, 0);
    EXPECT_TRUE(std::isnan(short_window.height));
    std::vector<Real> missing = s.a;
    for (std::size_t i = 0; i < missing.size(); ++i)
        if (s.t[i] > 5.99 && s.t[i] < 8.01)
            missing[i] = NAN; // the period from 6 to 8 s, its ends included, with no finite value
    EXPECT_TRUE(std::isnan(periodicFigures(s.t, missing, 4.0, 10.0, 2.0).height));
}

TEST(PhaseLag, OfTwoSinesIsTheirLagInDegrees)
{
    // Over whole periods the Fourier sums are exact but for the window's two end samples, which
    // both count: one sample in the 301 moves each phasor by at most 1/300 of its size, so the
    // lag by at most 2 asin(1/300) = 0.38 degrees.
    for (const Real lag_degrees : {30.0, -100.0, 170.0})
    {
        const Sampled s = sines(0.5, 1.0, 2.0, lag_degrees * M_PI / 180.0, 0.02, 12.0);
        EXPECT_NEAR(phaseLagDegrees(s.t, s.a, s.b, M_PI, 4.0, 10.0), lag_degrees, 0.38) << lag_degrees;
    }
}

TEST(WaveLimits, GroupVelocityAndBreakingHeightReachTheirDeepAndShallowLimits)
{
    const Real g = 9.81;
    // Deep water (kh = 100): c_g = g / (2 omega), the wave 0.142 L = 0.142 * 2 pi g / omega^2 high.
    const Real omega = M_PI, deep = 100.0;
    EXPECT_NEAR(groupVelocity(omega, deep, g) / (0.5 * g / omega), 1.0, 1e-12);
    EXPECT_NEAR(breakingWaveHeight(omega, deep, g) / (0.142 * 2.0 * M_PI * g / (omega * omega)), 1.0, 1e-12);
    // Shallow water (kh = 0.014): c_g = sqrt(g h) (1 - (kh)^2 / 2 + ...), within (kh)^2; the
    // depth limit 0.78 h is lower than Miche's there.
    const Real shallow = 0.01, long_omega = 2.0 * M_PI / 20.0;
    const Real kh = waveNumber(long_omega, shallow, g) * shallow;
    EXPECT_LT(kh, 0.02);
    EXPECT_NEAR(groupVelocity(long_omega, shallow, g) / std::sqrt(g * shallow), 1.0, kh * kh);
    EXPECT_DOUBLE_EQ(breakingWaveHeight(long_omega, shallow, g), 0.78 * shallow);
}
