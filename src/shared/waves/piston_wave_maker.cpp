#include "piston_wave_maker.h"
#include "bodyfit_error.h"

#include <cmath>

namespace bodyfit
{
Real waveNumber(Real omega, Real depth, Real g)
{
    if (!(omega > 0.0) || !(depth > 0.0) || !(g > 0.0) || !std::isfinite(omega * depth * g))
        throw InputError("wave number: frequency, depth and gravity must be positive and finite");
    // Start from the deep-water value, or the shallow-water one where that is larger; the
    // residual is convex in k, so Newton's method converges monotonically from there.
    Real k = std::max(omega * omega / g, omega / std::sqrt(g * depth));
    for (int iteration = 0; iteration < 100; ++iteration)
    {
        const Real t = std::tanh(k * depth);
        const Real residual = g * k * t - omega * omega;
        const Real slope = g * (t + k * depth * (1.0 - t * t));
        const Real next = k - residual / slope;
        if (std::abs(next - k) <= 1e-14 * k)
            return next;
        k = next;
    }
    return k;
}

PistonWaveMaker::PistonWaveMaker(const PistonWaveMakerSettings &settings) : settings_(settings)
{
    if (!(settings.period > 0.0) || !std::isfinite(settings.period))
        throw InputError("wave maker: the wave period must be positive and finite");
    if (!(settings.wave_height >= 0.0) || !std::isfinite(settings.wave_height))
        throw InputError("wave maker: the wave height must be non-negative and finite");
    if (!(settings.stroke_gain > 0.0) || !std::isfinite(settings.stroke_gain))
        throw InputError("wave maker: the stroke gain must be positive and finite");
    omega_ = 2.0 * M_PI / settings.period;
    k_ = bodyfit::waveNumber(omega_, settings.depth, settings.g);
    stroke_ = settings.stroke_gain * settings.wave_height / heightToStroke();
}

Real PistonWaveMaker::wavelength() const { return 2.0 * M_PI / k_; }

Real PistonWaveMaker::heightToStroke() const
{
    const Real kh2 = 2.0 * k_ * settings_.depth;
    return 2.0 * (std::cosh(kh2) - 1.0) / (std::sinh(kh2) + kh2);
}

RigidMotionState PistonWaveMaker::motion(Real time) const
{
    RigidMotionState state;
    const Real tau = time - settings_.start;
    if (tau <= 0.0)
        return state;
    const Real a = 0.5 * stroke_, w = omega_, s = std::sin(w * tau), c = std::cos(w * tau);
    // Ramp r(tau) = (1 - cos(pi tau / T)) / 2 over the first period: r, r', r'' continuous at 0.
    Real r = 1.0, dr = 0.0, ddr = 0.0;
    if (settings_.ramp && tau < settings_.period)
    {
        const Real q = M_PI / settings_.period;
        r = 0.5 * (1.0 - std::cos(q * tau)), dr = 0.5 * q * std::sin(q * tau), ddr = 0.5 * q * q * std::cos(q * tau);
    }
    state.displacement[0] = r * a * s;
    state.velocity[0] = dr * a * s + r * a * w * c;
    state.acceleration[0] = ddr * a * s + 2.0 * dr * a * w * c - r * a * w * w * s;
    return state;
}

MotionFunction PistonWaveMaker::motionFunction() const
{
    return [maker = *this](Real time) { return maker.motion(time); };
}
} // namespace bodyfit
