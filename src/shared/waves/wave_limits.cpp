#include "wave_limits.h"
#include "piston_wave_maker.h"

#include <algorithm>
#include <cmath>

namespace bodyfit
{
Real groupVelocity(Real omega, Real depth, Real g)
{
    const Real k = waveNumber(omega, depth, g), kh2 = 2.0 * k * depth;
    return 0.5 * omega / k * (1.0 + kh2 / std::sinh(kh2));
}

Real breakingWaveHeight(Real omega, Real depth, Real g)
{
    const Real k = waveNumber(omega, depth, g);
    return std::min(0.142 * 2.0 * M_PI / k * std::tanh(k * depth), 0.78 * depth);
}
} // namespace bodyfit
