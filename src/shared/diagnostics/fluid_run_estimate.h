// What a fluid run will cost, for --dry-run and for refusing a run too large for the machine:
// its acoustic steps (sound at c0 plus the fastest flow crossing a fraction of h, and the shorter
// last one of each advection step), its memory (the process, and bytes per particle rounded up
// from the peak resident memory the benchmarks measure: bench_fluid in 2-D, the 3-D OWSC smoke run
// in 3-D) and its wall time on two cores (particle-steps per second, rounded down from bench_owsc
// and bench_owsc_3d).
#pragma once

#include "base_data_type.h"

#include <cstddef>

namespace bodyfit
{
struct FluidRunEstimate
{
    static constexpr double base_bytes = 6.0e6, bytes_per_particle = Dimensions == 2 ? 400.0 : 650.0;
    static constexpr double particle_steps_per_second = Dimensions == 2 ? 6.0e6 : 2.2e6;

    FluidRunEstimate(std::size_t particles, Real duration, Real c0, Real max_speed, Real h,
                     Real advection_cfl = 0.25, Real acoustic_cfl = 0.6);
    std::size_t particles;
    double acoustic_steps, bytes;
    /** Wall time on two cores. */
    double seconds() const { return acoustic_steps * double(particles) / particle_steps_per_second; }
    /** Throws InputError when the run would take more than 80 % of the memory available. */
    void requireMemory() const;
};
} // namespace bodyfit
