// Repeats relaxation steps until the step limit or the convergence tolerance, measuring the
// diagnostics at the start, every print_every steps and at the end.
#pragma once

#include "command_line.h"
#include "relaxation_diagnostics.h"
#include "relaxation_step.h"

#include <ostream>

namespace bodyfit
{
/** Runs up to options.steps steps; stops early once the mean interior residual is below
 *  options.tolerance (if > 0). Prints a table row per measurement to out. The first row of the
 *  history is the start, the last the final configuration. */
DiagnosticsHistory relaxToEquilibrium(RelaxationStep &relaxation, InnerRelation &inner, const RunOptions &options,
                                      std::ostream &out);
} // namespace bodyfit
