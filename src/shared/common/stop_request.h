// Ending a run on SIGINT or SIGTERM between two steps, so that it leaves whole files and says so:
// the first signal is only noted, and the run's loop asks for it (throwIfStopRequested) and ends
// by an exception, which unwinds through every file writer; a second signal ends the process at
// once, as a signal would without a handler.
#pragma once

#include <string>

namespace bodyfit
{
/** Installs the handlers for SIGINT and SIGTERM (again: no effect). */
void stopOnSignal();

/** The signal received since stopOnSignal, or 0. */
int stopRequested();

/** Throws RunInterrupted naming the signal and `where` ("at t = 1.2 s") once one was received. */
void throwIfStopRequested(const std::string &where);
} // namespace bodyfit
