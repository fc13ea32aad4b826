// The relaxation loop every caller runs: case programs, the bodyfit command, the Python module.
// Repeats relaxation steps until the step limit or the convergence tolerance, measuring the
// diagnostics at the start, every measure_every steps and at the end; what a caller shows while
// it runs goes through a RelaxationObserver.
#pragma once

#include "command_line.h"
#include "relaxation_diagnostics.h"
#include "relaxation_step.h"

#include <ostream>

namespace bodyfit
{
/** How long to relax, and how often to measure. */
struct RelaxationSchedule
{
    int steps = 100;        // at most
    Real tolerance = 0.0;   // stop once the interior residual is below this and no particle is outside (0: never)
    int measure_every = 10; // diagnostics every this many steps (and at the last step)
    int sort_every = 0;     // sort the particles along a Morton curve every this many steps (0: never)
};

/** Told about every step; calls come from the thread that runs the loop. */
class RelaxationObserver
{
  public:
    virtual ~RelaxationObserver() = default;
    /** The start was measured (the history's only row). */
    virtual void started(const DiagnosticsHistory & /*history*/) {}
    /** After every step; measured: the diagnostics were measured at this step (the history's last
     *  row). interior_residual is the step's own, measured or not. */
    virtual void stepDone(int /*step*/, Real /*interior_residual*/, const DiagnosticsHistory & /*history*/,
                          bool /*measured*/)
    {
    }
};

/** Prints the diagnostics table (a header, then a row per measurement) and the convergence line. */
class RelaxationTablePrinter : public RelaxationObserver
{
  public:
    RelaxationTablePrinter(std::ostream &out, Real tolerance) : out_(out), tolerance_(tolerance) {}
    void started(const DiagnosticsHistory &history) override;
    void stepDone(int step, Real interior_residual, const DiagnosticsHistory &history, bool measured) override;
    void finished(bool converged, int steps_run);

  private:
    std::ostream &out_;
    Real tolerance_;
};

struct RelaxationResult
{
    DiagnosticsHistory history; // the start, every measure_every steps, the end
    int steps_run = 0;
    bool converged = false; // the interior residual below the tolerance and no particle outside
    double measure_seconds = 0; // in the diagnostics, less the sweeps the steps after them used
    double sort_seconds = 0;
};

/** Relaxes inner's body with the given step. Each measurement sweeps the current configuration
 *  (RelaxationStep::computeAcceleration) and the next step moves by that sweep, so measuring
 *  costs no second kernel sum. A positive tolerance on a body without interior
 *  particles (parts all thinner than about 4 dx) throws InputError: its residual measures nothing.
 *  Convergence is judged by the level set at the step's own positions, then confirmed by a
 *  measurement; a caller that knows an exact shape checks it against that too. */
RelaxationResult relaxToEquilibrium(RelaxationStep &relaxation, InnerRelation &inner,
                                    const RelaxationSchedule &schedule, RelaxationObserver &observer);

/** The case programs' form: options.steps, options.tolerance, a table row every
 *  options.print_every steps printed to out. */
DiagnosticsHistory relaxToEquilibrium(RelaxationStep &relaxation, InnerRelation &inner, const RunOptions &options,
                                      std::ostream &out);
} // namespace bodyfit
