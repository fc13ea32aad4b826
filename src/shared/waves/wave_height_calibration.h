// Calibrating a wave maker's stroke against the wave it makes, as a wave flume is calibrated
// before the model goes in: run the empty tank, measure the height at the probe, scale the
// stroke, repeat. Linear theory (Biesel) is exact only for small waves and an inviscid fluid that
// keeps its height; the run's own height is what a case compares with the target.
#pragma once

#include "base_data_type.h"

#include <functional>
#include <vector>

namespace bodyfit
{
struct WaveCalibrationRun
{
    Real gain = 0.0;   // stroke / linear theory's stroke
    Real height = 0.0; // the height the run made at the probe, m
};

struct WaveHeightCalibration
{
    Real gain = 1.0;                      // the last run's gain
    std::vector<WaveCalibrationRun> runs; // in the order run
    bool converged = false;               // the last run's height within the tolerance of the target
};

/** Finds the stroke gain whose run makes target_height at the probe, within `tolerance` (a
 *  fraction of the target), starting from gain 1 (linear theory's stroke). Each later gain is the
 *  target over a height-per-gain ratio fitted through all runs so far, the runs nearest the target
 *  weighted most: a measured height carries the probe's noise, which a secant through the last two
 *  runs amplifies when their gains lie close. At most max_runs calls of height_for_gain. Throws
 *  InputError for a non-positive target or tolerance, and std::runtime_error when a run makes no
 *  finite positive height, or when the gain needed leaves (0, max_gain]: the wave maker cannot make
 *  that wave. */
WaveHeightCalibration calibrateWaveHeight(Real target_height, const std::function<Real(Real gain)> &height_for_gain,
                                          Real tolerance = 0.02, int max_runs = 4, Real max_gain = 3.0);
} // namespace bodyfit
