// Command-line options for case programs, on boost::program_options. Every case understands
// --resolution, --steps, --tolerance, --threads, --seed, --output and --help; a case adds its own.
#pragma once

#include "bodyfit_error.h"

#include <boost/program_options.hpp>
#include <cstdint>
#include <string>

namespace bodyfit
{
struct RunOptions
{
    int resolution = 20;       // cells across a characteristic length (case-defined)
    int steps = 100;           // relaxation steps at most
    double tolerance = 0.0;    // stop early once the interior residual is below this (0: never)
    int threads = 0;           // 0: all cores
    std::uint64_t seed = 1;    // random perturbation seed
    std::string output = "output";
    int print_every = 10;
};

class CommandLine
{
  public:
    CommandLine(const std::string &program_description, const RunOptions &defaults);

    /** For case-specific options. */
    boost::program_options::options_description_easy_init addOptions() { return options_.add_options(); }

    /** Parses and validates; returns false when --help was printed. Throws InputError on an
     *  unknown option or an impossible value. */
    bool parse(int argc, char *argv[]);
    const RunOptions &options() const { return run_; }
    const boost::program_options::variables_map &values() const { return values_; }

  private:
    boost::program_options::options_description options_;
    boost::program_options::variables_map values_;
    RunOptions run_;
    std::string seed_text_;
};

/** The exit statuses of the programs: one meaning each (a signal's is 128 plus its number). */
namespace exit_status
{
constexpr int success = 0, check_failed = 1, bad_input = 2, internal_error = 3, breakdown = 5;
}
/** For a case's catch (...): prints the message and returns the exit status: "error: <what>" and
 *  2 for an InputError (bad input) or a failed allocation, "breakdown: <what>" and 5 for a
 *  NumericalBreakdown, "interrupted: <what>" and 128 + the signal for a RunInterrupted, and
 *  "<other_prefix>: <what>" and 3 (a bug) for any other exception. */
int exitStatusOfCurrentException(const std::string &other_prefix = "internal error");
} // namespace bodyfit
