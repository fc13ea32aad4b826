#include "owsc_wave_calibration.h"
#include "atomic_file.h"
#include "lattice_generator.h"
#include "periodic_signal.h"
#include "wave_height_calibration.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace bodyfit::owsc
{
namespace
{
/** What a calibration belongs to; a kept gain is reused only for the same. */
std::map<std::string, Real> calibrationKey(const RunSettings &s, Real dx, Real c0)
{
    return {{"wave_height", s.wave_height}, {"period", s.period}, {"settle", s.settle}, {"dx", dx}, {"c0", c0},
            {"smoothing_ratio", s.smoothing_ratio}, {"kernel_correction", s.kernel_correction ? 1.0 : 0.0}};
}

/** The gains a calibration can give: up to calibrateWaveHeight's largest, and down to a third of
 *  linear theory's stroke (waves three times higher than Biesel's, which no dissipative run makes). */
constexpr Real min_kept_gain = 1.0 / 3.0, max_kept_gain = 3.0;

/** A kept gain for the same key; a gain outside what a calibration gives (an edited or corrupt
 *  file) is refused. */
bool readKeptGain(const std::string &path, const std::map<std::string, Real> &key, Real &gain)
{
    std::ifstream in(path);
    if (!in)
        return false;
    std::map<std::string, Real> kept;
    std::string name;
    for (Real value; in >> name >> value;)
        kept[name] = value;
    for (const auto &[k, v] : key)
        if (!kept.count(k) || std::abs(kept[k] - v) > 1e-9 * std::abs(v))
            return false;
    if (!kept.count("stroke_gain") || !(kept["stroke_gain"] >= min_kept_gain && kept["stroke_gain"] <= max_kept_gain))
        throw InputError("the wave calibration '" + path + "' holds no stroke gain in [" + std::to_string(min_kept_gain) +
                         ", " + std::to_string(max_kept_gain) + "] (edited or corrupt): delete it, or run with --regenerate");
    gain = kept["stroke_gain"];
    return true;
}
} // namespace

Real calibratedStrokeGain(const RunSettings &settings, Real dx, Real c0, int threads, const std::string &output,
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
        RunFiles files;
        files.csv = csv.str();
        const OwscRecord record = simulate(bodies, empty, files);
        const Real height = periodicFigures(record["time"], record["WP04"], wp04From(empty), empty.end_time, empty.period).height;
        std::cout << std::setprecision(4) << "  wave calibration (empty tank, lattice, to " << empty.end_time
                  << " s): stroke gain " << g << " makes " << height << " m at WP04 (" << record.statistics.seconds << " s wall)\n";
        return height;
    };
    const WaveHeightCalibration calibration = calibrateWaveHeight(settings.wave_height, height_at_wp04, 0.03, 5, max_kept_gain);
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
} // namespace bodyfit::owsc
