// The OWSC case's command line and its runs' report, for the case programs (2-D and 3-D): the
// options (the wave, the flap's model, the initial particles, the kernel and the sound speed),
// checked before anything runs; the stroke (Biesel's, a multiple of it, or calibrated in the empty
// tank); the estimate --dry-run prints; and, after the runs, their figures, the SVG figures, the
// lattice-against-fitted differences and --check.
#pragma once

#include "fluid_case_options.h"
#include "owsc_report.h"

#include <map>
#include <string>
#include <vector>

namespace bodyfit::owsc
{
struct OwscCaseOptions
{
    RunOptions run;
    FluidCaseOptions fluid;
    RunSettings settings; // end_time and sample: the fluid options'
    FittingSettings fitting;
    std::vector<InitialParticles> initial; // lattice, fitted or both, in that order
    Real c0_factor = 10.0;                 // c0 / sqrt(g depth)
    std::string stroke;                    // calibrated, biesel or a multiple of Biesel's
    bool with_flap = true;
    bool half_tank = false; // 3-D: the half in front of the centre plane, the other its image

    Real dx() const { return OwscGeometry::flap_thickness / run.resolution; }
    Real c0() const;
    /** Where the body-fitted particles of this spacing, tank and kernel are kept. */
    std::string fittedFolder() const;
    /** The files of one run of the case `name`, and the identity its restart carries. */
    RunFiles runFiles(const std::string &name, InitialParticles kind, const RunSettings &settings) const;
};

class OwscCommandLine : public FluidCaseCommandLine
{
  public:
    /** The case's defaults: particles across the flap, end time and --stroke. */
    OwscCommandLine(const std::string &name, int resolution, double end_time, const std::string &stroke);
    const OwscCaseOptions &options() const { return options_; }

  protected:
    /** Every OWSC option checked (InputError naming it), and the options filled in. */
    void checkCaseOptions() override;

  private:
    OwscCaseOptions options_;
    std::string name_, initial_ = "both", inertia_about_ = "centre", centre_of_mass_ = "centroid";
    bool no_flap_ = false, allow_thin_flap_ = false;
};

/** The run settings with the stroke's gain: Biesel's times the --stroke number, or calibrated in
 *  the empty tank (not for a dry run); the wave refused if the maker cannot make it. */
RunSettings strokeSettings(const OwscCaseOptions &options, const OwscGeometry &geometry);

/** The dry run's line: counts, c0, stroke, steps, memory and time per run. */
void printEstimate(const std::string &name, OwscBodies &bodies, const OwscCaseOptions &options, const RunSettings &settings);

/** The runs of one case, reported together. */
class OwscRuns
{
  public:
    OwscRuns(const OwscCaseOptions &options, const RunSettings &settings) : options_(options), settings_(settings) {}
    /** One run's record: its figures printed. */
    void add(InitialParticles kind, const OwscRecord &record, OwscBodies &bodies);
    /** The SVG figures, the lattice-fitted differences, memory and files; with --check, the
     *  bounds. Returns the exit status (1: a bound failed). */
    int report() const;

  private:
    const OwscCaseOptions &options_;
    RunSettings settings_;
    std::map<std::string, OwscRecord> records_;
    std::map<std::string, RunFigures> figures_;
};
} // namespace bodyfit::owsc
