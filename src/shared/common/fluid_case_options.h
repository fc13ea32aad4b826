// The options every fluid case shares, on top of CommandLine's: --check (assert the case's
// bounds), --dry-run (print the estimate, then stop), --end-time and --sample (the output
// interval), in the case's time unit; and the sample times they give.
#pragma once

#include "command_line.h"
#include "output_folder_lock.h"

#include <memory>
#include <vector>

namespace bodyfit
{
struct FluidCaseOptions
{
    bool check = false, dry_run = false;
    double end_time = 1.0, sample = 0.01;
    /** The most samples a run may write: beyond it --sample is refused as too small. */
    static constexpr double max_samples = 1e7;
};

/** A fluid case's command line: CommandLine's options and FluidCaseOptions', validated together. */
class FluidCaseCommandLine : public CommandLine
{
  public:
    /** The case's default --resolution, --output, --end-time and --sample; time_unit names the
     *  unit of --end-time and --sample in the help ("s", "t sqrt(g/H)"). */
    FluidCaseCommandLine(const std::string &program_description, int resolution, const std::string &output,
                         double end_time, const std::string &time_unit, double sample = FluidCaseOptions{}.sample);
    /** check(), then (but for a dry run) locks the output folder for the life of this object, and
     *  has SIGINT and SIGTERM stop the run between steps (stopOnSignal). */
    bool parse(int argc, char *argv[]);
    /** As CommandLine::parse, then requireValidFluidCaseOptions and the case's own checks
     *  (checkCaseOptions), touching no file; false when --help was printed. */
    bool check(int argc, char *argv[]);
    const FluidCaseOptions &fluidOptions() const { return fluid_; }
    virtual ~FluidCaseCommandLine() = default;

  protected:
    /** A case's checks of its own options, after the shared ones: InputError naming the option. */
    virtual void checkCaseOptions() {}

  private:
    FluidCaseOptions fluid_;
    std::unique_ptr<OutputFolderLock> lock_;
};

/** Throws InputError unless --end-time is positive and finite and --sample lies in (0,
 *  --end-time] and gives at most max_samples samples. */
void requireValidFluidCaseOptions(const FluidCaseOptions &options);

/** 0, sample, 2 sample, ... up to end_time, and end_time itself when it is no multiple of sample. */
std::vector<double> sampleTimes(const FluidCaseOptions &options);
} // namespace bodyfit
