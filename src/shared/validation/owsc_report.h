// What the OWSC case reports of its runs: the figures of each (wave height and period at WP00 and
// WP04, the flap's amplitude and phase behind WP04, the pressure peaks, particles lost), the SVG
// figure of each signal with every run on it, and the bounds of --check; and the waves the maker
// is refused before any run.
#pragma once

#include "owsc_run.h"
#include "periodic_signal.h"
#include "piston_wave_maker.h"

#include <map>
#include <string>

namespace bodyfit::owsc
{
/** A wave the maker cannot make: a stroke that would pull the piston off the floor behind it,
 *  or a wave that breaks before the flap (breakingWaveHeight at the flap's depth), for the height
 *  linear theory gives the stroke. InputError naming which. */
void requireMakeableWave(const OwscGeometry &g, const PistonWaveMaker &maker);

struct RunFigures
{
    PeriodicFigures wp00, wp04, angle;
    Real phase = NAN; // of the angle behind WP04, degrees
    std::map<std::string, Real> pressure_peak;
    std::size_t lost = 0;
    Real largest_angle = 0.0; // |angle| over the run, degrees
    int resolution = 0;       // particles across the flap
};

/** Whole periods after the first wave has passed each probe (at the group velocity of the
 *  shallowest depth on the way, plus one period); WP00's before the flap's reflection is back. */
RunFigures figuresOf(const OwscRecord &record, const RunSettings &settings, std::size_t lost, int resolution);

/** One run's figures and cost, on a few lines after its kind ("lattice", "fitted"). */
void printFigures(const std::string &kind, const RunFigures &figures, const OwscRecord &record, std::size_t particles);

/** <folder>/owsc_<column>.svg for each signal some run recorded, every run a line. */
void plotRuns(const std::string &folder, const std::map<std::string, OwscRecord> &runs);

/** The bounds of --check for each run, failures printed; true when all hold. */
bool checkFigures(const std::map<std::string, RunFigures> &figures, const RunSettings &settings, bool with_flap);
} // namespace bodyfit::owsc
