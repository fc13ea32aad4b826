// The piston's stroke calibrated in the empty tank, as a flume is calibrated before the model goes
// in: lattice runs without flap or base, at the case's spacing, kernel and sound speed, until WP04 sees
// the target height (calibrateWaveHeight). Biesel's stroke makes the target at the piston, but the
// waves lose height on the way to WP04. The gain is kept in <output>/wave_calibration_dx<dx>.txt
// with the wave, spacing and kernel it belongs to, and reused while they match.
#pragma once

#include "atomic_file.h"
#include "owsc_analysis.h"
#include "owsc_bodies.h"
#include "owsc_simulation.h"
#include "wave_height_calibration.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace owsc
{
/** The start of WP04's whole periods: after the first wave has passed it at the group velocity,
 *  plus one period. */
inline Real wp04From(const RunSettings &s)
{
    return s.settle + 3.99 / groupVelocity(2.0 * M_PI / s.period, OwscGeometry::depth, OwscGeometry::g) + s.period;
}

/** What a calibration belongs to; a kept gain is reused only for the same. */
inline std::map<std::string, Real> calibrationKey(const RunSettings &s, Real dx, Real c0)
{
    return {{"wave_height", s.wave_height}, {"period", s.period}, {"settle", s.settle}, {"dx", dx}, {"c0", c0},
            {"smoothing_ratio", s.smoothing_ratio}};
}

inline bool readKeptGain(const std::string &path, const std::map<std::string, Real> &key, Real &gain)
{
    std::ifstream in(path);
    std::map<std::string, Real> kept;
    std::string name;
    for (Real value; in >> name >> value;)
        kept[name] = value;
    for (const auto &[k, v] : key)
        if (!kept.count(k) || std::abs(kept[k] - v) > 1e-9 * std::abs(v))
            return false;
    if (!kept.count("stroke_gain") || !(kept["stroke_gain"] > 0.0))
        return false;
    gain = kept["stroke_gain"];
    return true;
}

/** The stroke gain that makes settings.wave_height at WP04 in the empty tank, within 3 %. */
inline Real calibratedStrokeGain(const RunSettings &settings, Real dx, Real c0, int threads, const std::string &output,
                                 bool regenerate)
{
    const std::string path = output + "/wave_calibration_dx" + std::to_string(dx) + ".txt";
    const auto key = calibrationKey(settings, dx, c0);
    Real gain = 1.0;
    if (!regenerate && readKeptGain(path, key, gain))
    {
        std::cout << "  stroke gain " << gain << " (Biesel's stroke times it) from " << path << "\n";
        return gain;
    }
    RunSettings empty = settings;
    empty.end_time = wp04From(settings) + 2.0 * settings.period; // two whole periods at WP04
    empty.snapshot_interval = 0.0, empty.restart_interval = 0.0, empty.resume = false;
    const OwscGeometry tank(dx, false);
    createDirectories(output + "/wave_calibration");
    const auto height_at_wp04 = [&](Real g) {
        empty.stroke_gain = g;
        OwscBodies bodies(tank, c0, 1.0e-3, threads, settings.smoothing_ratio);
        bodies.system.setOutputFolder(output);
        bodies.generate(InitialParticles::lattice, "", FittingSettings{});
        std::ostringstream csv;
        csv << output << "/wave_calibration/gain_" << std::fixed << std::setprecision(4) << g << ".csv";
        const OwscRecord record = simulate(bodies, empty, csv.str(), "", "");
        const Real height = periodicFigures(record["time"], record["WP04"], wp04From(empty), empty.end_time, empty.period).height;
        std::cout << std::setprecision(4) << "  wave calibration (empty tank, lattice, to " << empty.end_time
                  << " s): stroke gain " << g << " makes " << height << " m at WP04 (" << record.statistics.seconds << " s wall)\n";
        return height;
    };
    const WaveHeightCalibration calibration = calibrateWaveHeight(settings.wave_height, height_at_wp04, 0.03);
    if (!calibration.converged)
        throw std::runtime_error("wave calibration: " + std::to_string(calibration.runs.size()) +
                                 " empty-tank runs did not bring WP04 within 3 % of " + std::to_string(settings.wave_height) +
                                 " m (last: " + std::to_string(calibration.runs.back().height) + " m)");
    AtomicFileWriter out(path);
    out.stream() << std::setprecision(17);
    for (const auto &[k, v] : key)
        out.stream() << k << ' ' << v << '\n';
    out.stream() << "stroke_gain " << calibration.gain << "\n";
    out.commit();
    return calibration.gain;
}
} // namespace owsc
