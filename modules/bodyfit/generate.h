// `bodyfit generate`: the pipeline (body_generation.h), then the files and the summary.
#pragma once

#include "body_generation.h"
#include "cli_options.h"

#include <ostream>
#include <stdexcept>
#include <string>

namespace bodyfit_cli
{
/** Thrown when SIGINT or SIGTERM arrived while files were being written; after it no temporary
 *  file is left and every file written is whole. */
class Interrupted : public std::runtime_error
{
  public:
    explicit Interrupted(int signal_number)
        : std::runtime_error("interrupted by signal " + std::to_string(signal_number)), signal_(signal_number)
    {
    }
    int signalNumber() const { return signal_; }

  private:
    int signal_;
};

/** SIGINT/SIGTERM end the program at once (status 128 + signal) except while output files are
 *  written, when the signal is held until the current file is whole. */
void installInterruptHandlers();

/** Runs the command; summary on out, progress on err. Throws bodyfit::InputError for bad input. */
int runGenerate(const GenerateOptions &options, std::ostream &out, std::ostream &err);
} // namespace bodyfit_cli
