// A restart file of a whole system: the time, named step counters and every registered particle
// variable of every body, by name and type, as raw doubles and integers. Reading it back and
// running on gives the same results bit for bit as the uninterrupted run, provided the run
// rebuilds its neighbour lists at the step it was written (lists are rebuilt from positions).
#pragma once

#include "sph_system.h"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace bodyfit
{
struct RestartState
{
    Real time = 0.0;
    /** Named counts a run needs to continue (advection steps, acoustic steps, snapshots...). */
    std::vector<std::pair<std::string, std::int64_t>> counters;
    /** Named reals a run carries from step to step (a time step, an output time...). */
    std::vector<std::pair<std::string, Real>> values;
    /** What the run belongs to: the case, its resolution and every option that changes its physics
     *  or its output, each as text; a run that resumes from the file must be the same run. */
    std::vector<std::pair<std::string, std::string>> identity;
    /** Named series of reals (the time series the run has recorded so far), so that a resumed run
     *  continues its own record rather than whatever is on disk. */
    std::vector<std::pair<std::string, std::vector<Real>>> series;

    /** The counter/value of that name; InputError naming it when the file has none. */
    std::int64_t counter(const std::string &name) const;
    Real value(const std::string &name) const;
    const std::vector<Real> &seriesNamed(const std::string &name) const;
};

/** Binary, little-endian:
 *    16 bytes  magic "BODYFIT-RESTART" and a zero byte
 *    uint32    format version (2), uint32 dimension
 *    float64   dx, domain lower and upper corners
 *    float64   time; uint32 n + n (string, int64) counters; uint32 n + n (string, float64) values
 *    uint32    n + n (string, string) identity entries; uint32 n + n series, each a string name,
 *              uint64 length and its float64 values
 *    uint32    bodies, then per body: string name, int32 role, uint64 particles N, and for each of
 *              int, Real, Vecd, Matd: uint32 variables, each a string name and N values
 *    uint64    FNV-1a hash of every byte before it
 *  Strings are a uint32 length and the bytes. Written through AtomicFileWriter. */
void writeRestartFile(const std::string &path, const SPHSystem &system, const RestartState &state);

/** The hash a restart file ends with, of the bytes before it (FNV-1a, 64 bits). */
std::uint64_t restartFileHash(const char *data, std::size_t size);

/** Restores every body's particles and returns the state. Refuses (InputError, bodies left
 *  unchanged) a file that is not a restart file, is truncated or changed after it was written (its
 *  hash), or belongs to another system: other
 *  dimension, dx or domain, other bodies (names, roles, order), or a body whose variables differ
 *  from the ones registered now (each missing or extra variable named). Rebuilds each body's
 *  cell-linked list. check_identity, if given, sees the state's identity as soon as it is read,
 *  before the domain and the bodies are compared, so that it can refuse another run's file by
 *  the setting that differs. */
RestartState readRestartFile(const std::string &path, SPHSystem &system,
                             const std::function<void(const RestartState &)> &check_identity = {});
} // namespace bodyfit
