#include "run_restart.h"
#include "bodyfit_error.h"
#include "restart_file.h"

#include <charconv>

namespace bodyfit
{
RunIdentity &RunIdentity::add(const std::string &name, const std::string &value)
{
    entries_.emplace_back(name, value);
    return *this;
}

RunIdentity &RunIdentity::add(const std::string &name, double value)
{
    char text[32];
    const auto result = std::to_chars(text, text + sizeof(text), value);
    return add(name, std::string(text, result.ptr));
}

RunIdentity &RunIdentity::add(const std::string &name, long long value) { return add(name, std::to_string(value)); }

RunRestart::RunRestart(const std::string &path, SPHSystem &system, FluidTimeStepper &stepper, const RunIdentity &identity)
    : path_(path), system_(system), stepper_(stepper), identity_(identity)
{
}

void RunRestart::addHingedBody(HingedBodyCoupling &hinge, const std::string &prefix) { hinges_.emplace_back(&hinge, prefix); }

void RunRestart::save(const RecordedSeries &series) const
{
    RestartState state;
    state.time = stepper_.time();
    const FluidStepStatistics &counts = stepper_.statistics();
    state.counters = {{"advection_steps", std::int64_t(counts.advection_steps)},
                      {"acoustic_steps", std::int64_t(counts.acoustic_steps)},
                      {"list_builds", std::int64_t(counts.list_builds)}};
    state.values = {{"particle_acoustic_steps", counts.particle_acoustic_steps}, {"seconds", counts.seconds}};
    for (const auto &[hinge, prefix] : hinges_)
        hinge->save(state, prefix);
    state.identity = identity_.entries();
    for (std::size_t c = 0; c < series.columns.size(); ++c)
        state.series.emplace_back(series.columns[c], series.values[c]);
    writeRestartFile(path_, system_, state);
}

namespace
{
void requireSameRun(const std::string &path, const RestartState &state, const RunIdentity &identity)
{
    const auto &kept = state.identity;
    for (const auto &[name, value] : identity.entries())
    {
        auto found = kept.begin();
        while (found != kept.end() && found->first != name)
            ++found;
        if (found == kept.end())
            throw InputError("restart file '" + path + "' does not say its " + name + ": it belongs to another case; start the run again without --resume");
        if (found->second != value)
            throw InputError("restart file '" + path + "' belongs to another run: its " + name + " is " + found->second +
                             ", this run's " + value + "; resume with the same settings, or start again without --resume");
    }
    for (const auto &[name, value] : kept)
    {
        bool known = false;
        for (const auto &entry : identity.entries())
            known = known || entry.first == name;
        if (!known)
            throw InputError("restart file '" + path + "' belongs to another case (it has " + name + " = " + value +
                             "); start the run again without --resume");
    }
}
} // namespace

RecordedSeries RunRestart::resume(const std::vector<std::string> &columns)
{
    // A refusal here ends the run, so the particles readRestartFile has restored do no harm.
    const RestartState state =
        readRestartFile(path_, system_, [this](const RestartState &kept) { requireSameRun(path_, kept, identity_); });
    RecordedSeries series;
    series.columns = columns;
    for (const std::string &column : columns)
        series.values.push_back(state.seriesNamed(column));
    for (const std::vector<Real> &values : series.values)
        if (values.size() != series.values.front().size())
            throw InputError("restart file '" + path_ + "' is corrupt: its series have different lengths");
    FluidStepStatistics counts;
    counts.advection_steps = state.counter("advection_steps"), counts.acoustic_steps = state.counter("acoustic_steps");
    counts.list_builds = state.counter("list_builds");
    counts.particle_acoustic_steps = state.value("particle_acoustic_steps"), counts.seconds = state.value("seconds");
    stepper_.resume(state.time, counts);
    for (const auto &[hinge, prefix] : hinges_)
        hinge->restore(state, prefix);
    return series;
}
} // namespace bodyfit
