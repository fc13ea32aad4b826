// The exceptions the library throws for what a program reports and exits on, each with its own
// exit status (exitStatusOfCurrentException): bad input (InputError), a run that broke down
// numerically (NumericalBreakdown), and a run stopped by a signal (RunInterrupted). Their
// messages name the problem so that a program can print it as it is.
#pragma once

#include <stdexcept>
#include <string>

namespace bodyfit
{
/** Bad input: options, files, set-ups or environments that cannot give a run. */
class InputError : public std::runtime_error
{
  public:
    explicit InputError(const std::string &message) : std::runtime_error(message) {}
};

/** A run whose state turned non-finite or exploded (the fluid's density or speed, a hinged body's
 *  motion): the set-up ran, but its numbers did not hold. */
class NumericalBreakdown : public std::runtime_error
{
  public:
    explicit NumericalBreakdown(const std::string &message) : std::runtime_error(message) {}
};

/** A run stopped on SIGINT or SIGTERM between two steps, its files whole. */
class RunInterrupted : public std::runtime_error
{
  public:
    RunInterrupted(int signal_number, const std::string &message)
        : std::runtime_error(message), signal_number_(signal_number)
    {
    }
    int signalNumber() const { return signal_number_; }

  private:
    int signal_number_;
};
} // namespace bodyfit
