#include "wave_height_calibration.h"
#include "bodyfit_error.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace bodyfit
{
namespace
{
/** The target over the ratio a of a weighted least-squares fit h = a g through all runs, each
 *  weighted by 1 / (its miss + tolerance)^2: the runs nearest the target hold the local ratio a
 *  saturating response has there, and averaging them keeps one noisy run from throwing the next
 *  gain off. */
Real nextGain(const std::vector<WaveCalibrationRun> &runs, Real target_height, Real tolerance)
{
    Real gh = 0.0, gg = 0.0;
    for (const WaveCalibrationRun &r : runs)
    {
        const Real miss = std::abs(r.height / target_height - 1.0) + tolerance;
        const Real weight = 1.0 / (miss * miss);
        gh += weight * r.gain * r.height, gg += weight * r.gain * r.gain;
    }
    return target_height * gg / gh;
}
} // namespace

WaveHeightCalibration calibrateWaveHeight(Real target_height, const std::function<Real(Real gain)> &height_for_gain,
                                          Real tolerance, int max_runs, Real max_gain)
{
    if (!(target_height > 0.0) || !std::isfinite(target_height))
        throw InputError("wave calibration: the target height must be positive and finite");
    if (!(tolerance > 0.0) || !(max_runs >= 1) || !(max_gain > 1.0))
        throw InputError("wave calibration: the tolerance must be positive, at least one run allowed and the largest gain above 1");
    WaveHeightCalibration calibration;
    Real gain = 1.0;
    for (int run = 0; run < max_runs; ++run)
    {
        const Real height = height_for_gain(gain);
        if (!(height > 0.0) || !std::isfinite(height))
        {
            std::ostringstream message;
            message << "wave calibration: the run with stroke gain " << gain << " made no wave at the probe (height " << height << " m)";
            throw std::runtime_error(message.str());
        }
        calibration.runs.push_back({gain, height});
        calibration.gain = gain;
        if (std::abs(height / target_height - 1.0) <= tolerance)
        {
            calibration.converged = true;
            break;
        }
        const Real next = nextGain(calibration.runs, target_height, tolerance);
        if (!(next > 0.0 && next <= max_gain))
        {
            std::ostringstream message;
            message << "wave calibration: a wave " << target_height << " m high needs a stroke gain of " << next
                    << " (the run with gain " << gain << " made " << height << " m), beyond the " << max_gain << " allowed";
            throw std::runtime_error(message.str());
        }
        gain = next;
    }
    return calibration;
}
} // namespace bodyfit
