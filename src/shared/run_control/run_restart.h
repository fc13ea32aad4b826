// A fluid run's restart, one call each way: the particles of every body, the stepper's time and
// counts, each hinged body's Simbody state, the time series recorded so far and what the run
// belongs to (its identity: the case and every setting that changes its physics or its output),
// in one restart file. Resuming refuses a file of any other run, naming the first setting that
// differs, and gives back the run's own time series, so that its CSV is rewritten from the
// restart's record and not from whatever is on disk.
#pragma once

#include "fluid_time_stepper.h"
#include "hinged_body_coupling.h"

#include <string>
#include <utility>
#include <vector>

namespace bodyfit
{
/** What a run belongs to, as (name, value) text pairs; numbers in the shortest form that reads
 *  back to the same double, so that equal settings give equal text. */
class RunIdentity
{
  public:
    RunIdentity &add(const std::string &name, const std::string &value);
    RunIdentity &add(const std::string &name, const char *value) { return add(name, std::string(value)); }
    RunIdentity &add(const std::string &name, double value);
    RunIdentity &add(const std::string &name, long long value);
    RunIdentity &add(const std::string &name, int value) { return add(name, static_cast<long long>(value)); }
    RunIdentity &add(const std::string &name, bool value) { return add(name, std::string(value ? "true" : "false")); }
    const std::vector<std::pair<std::string, std::string>> &entries() const { return entries_; }

  private:
    std::vector<std::pair<std::string, std::string>> entries_;
};

/** The time series a run records: named columns, one value per sample in each. */
struct RecordedSeries
{
    std::vector<std::string> columns;
    std::vector<std::vector<Real>> values; // values[c][sample]
};

class RunRestart
{
  public:
    RunRestart(const std::string &path, SPHSystem &system, FluidTimeStepper &stepper, const RunIdentity &identity);
    /** A hinged body whose Simbody state the restart carries (under prefix + its names). */
    void addHingedBody(HingedBodyCoupling &hinge, const std::string &prefix);

    /** Writes the restart file now (whole or not at all), with the series recorded so far. */
    void save(const RecordedSeries &series) const;
    /** Restores the run from the file and returns its series (the columns of `columns`, in that
     *  order). InputError when the file is missing, corrupt, of another system or of another run
     *  (the first differing setting named), or its series lack one of the columns. */
    RecordedSeries resume(const std::vector<std::string> &columns);
    const std::string &path() const { return path_; }

  private:
    std::string path_;
    SPHSystem &system_;
    FluidTimeStepper &stepper_;
    RunIdentity identity_;
    std::vector<std::pair<HingedBodyCoupling *, std::string>> hinges_;
};
} // namespace bodyfit
