#pragma once

#include <chrono>

namespace bodyfit
{
/** Wall-clock seconds between laps. */
class Timer
{
  public:
    Timer() : last_(std::chrono::steady_clock::now()) {}
    double lap()
    {
        const auto now = std::chrono::steady_clock::now();
        const double seconds = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return seconds;
    }

  private:
    std::chrono::steady_clock::time_point last_;
};
} // namespace bodyfit
