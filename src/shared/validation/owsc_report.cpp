#include "owsc_report.h"
#include "svg_plot.h"
#include "wave_limits.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace bodyfit::owsc
{
void requireMakeableWave(const OwscGeometry &g, const PistonWaveMaker &maker)
{
    const Real wave_height = maker.stroke() * maker.heightToStroke();
    const Real reach = g.piston_x - g.origin_x;
    if (0.5 * maker.stroke() > reach)
        throw InputError("wave maker: a stroke of " + std::to_string(maker.stroke()) + " m moves the piston " +
                         std::to_string(0.5 * maker.stroke()) + " m back, beyond the " + std::to_string(reach) +
                         " m of floor behind it");
    const Real h = g.depth - g.bed(g.flap_front);
    const Real highest = breakingWaveHeight(maker.angularFrequency(), h, g.g);
    if (wave_height > highest)
        throw InputError("wave maker: waves " + std::to_string(wave_height) + " m high break before the flap (at its depth " +
                         std::to_string(h) + " m they break above " + std::to_string(highest) + " m)");
}

RunFigures figuresOf(const OwscRecord &r, const RunSettings &s, std::size_t lost, int resolution)
{
    const Real omega = 2.0 * M_PI / s.period, g = OwscGeometry::g;
    const Real wp04_from = wp04From(s);
    const Real flap_depth = OwscGeometry::depth - OwscGeometry::bed(OwscGeometry::flap_front);
    const Real flap_from = s.settle + OwscGeometry::flap_front / groupVelocity(omega, flap_depth, g) + s.period;
    const Real wp00_from = s.settle + maker_probe_x / groupVelocity(omega, OwscGeometry::depth, g) + s.period;
    RunFigures f;
    // Before the flap's reflection is back at WP00 (at the group velocity, there and back).
    const Real reflection_back = flap_from - s.period + (OwscGeometry::flap_front - maker_probe_x) / groupVelocity(omega, flap_depth, g);
    f.wp00 = periodicFigures(r["time"], r["WP00"], wp00_from, std::min<Real>(s.end_time, reflection_back), s.period);
    f.wp04 = periodicFigures(r["time"], r["WP04"], wp04_from, s.end_time, s.period);
    f.angle = periodicFigures(r["time"], r["angle"], flap_from, s.end_time, s.period);
    f.phase = phaseLagDegrees(r["time"], r["WP04"], r["angle"], omega, f.angle.start, f.angle.end);
    for (const FlapSensor &sensor : flap_sensors)
        f.pressure_peak[sensor.name] = periodicFigures(r["time"], r[sensor.name], flap_from, s.end_time, s.period).peak;
    f.lost = lost;
    for (const Real a : r["angle"])
        f.largest_angle = std::max(f.largest_angle, std::abs(a));
    f.resolution = resolution;
    return f;
}

void printFigures(const std::string &kind, const RunFigures &f, const OwscRecord &r, std::size_t particles)
{
    const FluidStepStatistics &st = r.statistics;
    std::cout << std::setprecision(4) << "  " << kind << ": WP00 height " << f.wp00.height << " m (" << f.wp00.periods
              << " periods before the flap's reflection), WP04 height " << f.wp04.height << " m (by its harmonics "
              << f.wp04.fitted_height << " m, noise " << 1000.0 * f.wp04.noise << " mm rms), period " << f.wp04.period
              << " s (" << f.wp04.periods << " periods from " << f.wp04.start << " s)";
    if (std::isfinite(f.angle.height))
    {
        std::cout << "; flap amplitude " << 0.5 * f.angle.height << " deg, phase behind WP04 " << f.phase << " deg ("
                  << f.angle.periods << " periods)\n    pressure peaks";
        for (const auto &[name, peak] : f.pressure_peak)
            std::cout << " " << name << " " << peak << " Pa";
    }
    std::cout << "\n    " << st.advection_steps << " advection and " << st.acoustic_steps << " acoustic steps, " << st.seconds
              << " s wall (Simbody " << r.simbody_seconds << " s), " << double(particles) * st.acoustic_steps / st.seconds
              << " particle-steps/s (all particles), " << f.lost << " particles lost\n";
}

void plotRuns(const std::string &folder, const std::map<std::string, OwscRecord> &runs)
{
    const std::map<std::string, std::string> labels = {
        {"WP00", "elevation 1 m from the piston (m)"}, {"WP04", "elevation at WP04 (m)"}, {"WP05", "elevation at WP05 (m)"}, {"WP12", "elevation at WP12 (m)"},
        {"angle", "flap angle (deg, anticlockwise)"}, {"PS01", "pressure PS01 (Pa)"}, {"PS03", "pressure PS03 (Pa)"},
        {"PS05", "pressure PS05 (Pa)"}, {"PS13", "pressure PS13 (Pa)"}, {"torque", "torque about the hinge (N m)"}};
    for (const auto &entry : labels)
    {
        const std::string &column = entry.first, &label = entry.second; // named: a lambda captures it
        const auto finite = [&](const auto &run) {
            const std::vector<Real> &v = run.second[column];
            return std::any_of(v.begin(), v.end(), [](Real x) { return std::isfinite(x); });
        };
        if (!std::any_of(runs.begin(), runs.end(), finite))
            continue; // the flap's signals in the empty tank
        SvgPlot plot("OWSC: " + column, "time (s)", label);
        for (const auto &[kind, record] : runs)
            plot.addLine(kind, record["time"], record[column]);
        plot.write(folder + "/owsc_" + column + ".svg");
    }
}

bool checkFigures(const std::map<std::string, RunFigures> &figures, const RunSettings &s, bool with_flap)
{
    bool ok = true;
    const auto expect = [&](bool good, const std::string &what) {
        if (!good)
            std::cout << "  CHECK FAILED: " << what << "\n";
        ok = ok && good;
    };
    for (const auto &[kind, f] : figures)
    {
        expect(f.lost == 0, kind + ": no particle lost");
        // With the kernel gradient correction the waves keep their height on the way: in the
        // empty tank Biesel's stroke alone gives H at WP04 (uncorrected, they arrive well short
        // of it). Read through the probe's noise, by the harmonic fit, within 5 %, the room
        // linear theory leaves for the second-order terms; raw, noise adds its crests and troughs.
        if (!with_flap && s.kernel_correction && !s.calibrated_stroke && std::abs(s.stroke_gain - 1.0) < 1e-12 && s.wave_height > 0.0)
        {
            expect(std::abs(f.wp04.fitted_height / s.wave_height - 1.0) <= 0.05,
                   kind + ": WP04 height by its harmonics within 5 % of " + std::to_string(s.wave_height) + " m with Biesel's stroke");
            expect(std::abs(f.wp04.height / s.wave_height - 1.0) <= 0.10,
                   kind + ": WP04 height within 10 % of " + std::to_string(s.wave_height) + " m with Biesel's stroke");
        }
        if (!with_flap)
            continue;
        if (f.angle.periods == 0 && s.wave_height > 0.0)
        {
            // A run shorter than a period of the flap's (CI's 3-D smoke): it moves, and stays finite.
            expect(f.largest_angle > 0.0 && std::isfinite(f.largest_angle), kind + ": the flap moves");
            continue;
        }
        if (s.wave_height == 0.0)
        {
            // Still water: the flap, held upright by its buoyancy, stays at rest; at rest means its
            // top (0.48 m above the hinge) moves less than half a spacing, below what the particles
            // resolve (undamped, its slow buoyancy mode keeps what the settled water's residual
            // motion gives it).
            const Real at_rest = 0.5 * OwscGeometry::flap_thickness / f.resolution / OwscGeometry::flap_height * 180.0 / M_PI;
            expect(f.largest_angle <= at_rest, kind + ": flap at rest in still water (largest angle " +
                                                   std::to_string(f.largest_angle) + " deg, bound " + std::to_string(at_rest) + ")");
            continue;
        }
        // WP04 within 10 % of H, with the stroke calibrated there in the empty tank (the flap's
        // reflection is what the 10 % leaves room for). With Biesel's stroke, the piston makes
        // the wave linear theory asks for: exact to first order in H / L, 10 % for the
        // second-order terms and the near field.
        if (s.calibrated_stroke)
            expect(std::abs(f.wp04.height / s.wave_height - 1.0) <= 0.10, kind + ": WP04 height within 10 % of " + std::to_string(s.wave_height) + " m");
        else if (std::abs(s.stroke_gain - 1.0) < 1e-12)
            expect(std::abs(f.wp00.height / s.wave_height - 1.0) <= 0.10, kind + ": WP00 height within 10 % of " + std::to_string(s.wave_height) + " m");
        expect(std::abs(f.wp04.period / s.period - 1.0) <= 0.02, kind + ": WP04 period within 2 % of " + std::to_string(s.period) + " s");
        // A forced flap swings at the forcing period, and visibly; 5 %, as CI's window holds
        // only the first periods after the waves reach the flap, while its free response (at
        // its own natural period) still decays.
        expect(f.angle.periods >= 1 && std::abs(f.angle.period / s.period - 1.0) <= 0.05, kind + ": flap period within 5 % of the wave's");
        expect(0.5 * f.angle.height >= 5.0, kind + ": flap amplitude at least 5 deg");
    }
    return ok;
}
} // namespace bodyfit::owsc
