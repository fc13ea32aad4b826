// The one exception type the library throws for bad input: its message names the problem so that
// a program can print it and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace bodyfit
{
class InputError : public std::runtime_error
{
  public:
    explicit InputError(const std::string &message) : std::runtime_error(message) {}
};
} // namespace bodyfit
