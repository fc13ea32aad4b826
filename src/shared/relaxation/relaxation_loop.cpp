#include "relaxation_loop.h"
#include "bodyfit_error.h"
#include "particle_sorting.h"
#include "timer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <sstream>

namespace bodyfit
{
namespace
{
bool noneOutside(const ParticleVariable<Real> &phi)
{
    const std::size_t outside = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, phi.size(), 4096), std::size_t(0),
        [&](const tbb::blocked_range<std::size_t> &range, std::size_t count) {
            for (std::size_t i = range.begin(); i != range.end(); ++i)
                count += phi[i] > 0.0;
            return count;
        },
        [](std::size_t a, std::size_t b) { return a + b; });
    return outside == 0;
}

void requireInteriorForTolerance(const SPHBody &body, const RelaxationDiagnostics &start, Real tolerance)
{
    if (tolerance <= 0.0 || start.interior_particles > 0)
        return;
    const Real dx = body.dx();
    std::ostringstream message;
    message << "--tolerance needs interior particles (deeper than 2h = " << 2.0 * body.kernel().smoothingLength() / dx
            << " dx) to measure the interior residual, and body '" << body.name() << "' has none at dx = " << dx
            << " (its parts are thinner than about 4 dx): give --steps N instead, or a smaller dx";
    throw InputError(message.str());
}

bool measuredConverged(const RelaxationDiagnostics &row, Real tolerance)
{
    return tolerance > 0.0 && row.residual_interior < tolerance && row.particles_outside == 0;
}
} // namespace

void RelaxationTablePrinter::started(const DiagnosticsHistory &history)
{
    out_ << RelaxationDiagnostics::tableHeader() << "\n" << history.rows().back().tableRow() << std::endl;
}

void RelaxationTablePrinter::stepDone(int, Real, const DiagnosticsHistory &history, bool measured)
{
    if (measured)
        out_ << history.rows().back().tableRow() << std::endl;
}

void RelaxationTablePrinter::finished(bool converged, int steps_run)
{
    if (converged)
        out_ << "converged: interior residual below " << tolerance_ << " after " << steps_run << " steps\n";
}

RelaxationResult relaxToEquilibrium(RelaxationStep &relaxation, InnerRelation &inner,
                                    const RelaxationSchedule &schedule, RelaxationObserver &observer)
{
    if (schedule.steps < 0 || schedule.measure_every < 1 || schedule.sort_every < 0 || !(schedule.tolerance >= 0.0))
        throw InputError("relaxation schedule: steps must be >= 0, measure_every >= 1, sort_every >= 0 and the "
                         "tolerance >= 0");
    RelaxationResult result;
    DiagnosticsHistory &history = result.history;
    SPHBody &body = inner.body();
    bool swept = false; // the step's neighbours, kernel sums and phi are those of the current positions
    const auto measure = [&](int step, Real last_time_step) {
        const LastStepMotion motion = measureLastStepMotion(body.particles(), last_time_step);
        relaxation.updateConfiguration();
        relaxation.probeNearSurfaceOnly(false); // the diagnostics read every particle's phi
        relaxation.computeAcceleration();
        relaxation.probeNearSurfaceOnly(true);
        swept = true;
        Timer timer;
        history.add(measureSweptConfiguration(inner, relaxation.neighbourList(), step, motion));
        result.measure_seconds += timer.lap();
    };
    measure(0, 0.0);
    requireInteriorForTolerance(body, history.rows().back(), schedule.tolerance);
    observer.started(history);
    result.converged = measuredConverged(history.rows().back(), schedule.tolerance);
    const ParticleVariable<Real> &phi = body.particles().getVariable<Real>("Phi");
    for (int step = 1; step <= schedule.steps && !result.converged; ++step)
    {
        if (schedule.sort_every > 0 && (step - 1) % schedule.sort_every == 0)
        {
            Timer timer;
            sortParticlesAlongMortonCurve(body);
            relaxation.particlesReordered();
            swept = false;
            result.sort_seconds += timer.lap();
        }
        if (!swept)
        {
            relaxation.updateConfiguration();
            relaxation.computeAcceleration();
        }
        relaxation.moveAndBound();
        swept = false;
        result.steps_run = step;
        const Real residual = relaxation.interiorResidual();
        // A candidate by the step's own sweep (cheap); a measurement confirms it.
        const bool candidate = schedule.tolerance > 0.0 && residual < schedule.tolerance && noneOutside(phi);
        const bool measured = step % schedule.measure_every == 0 || step == schedule.steps || candidate;
        if (measured)
            measure(step, relaxation.lastTimeStep());
        result.converged = candidate && measuredConverged(history.rows().back(), schedule.tolerance);
        observer.stepDone(step, residual, history, measured);
    }
    return result;
}

DiagnosticsHistory relaxToEquilibrium(RelaxationStep &relaxation, InnerRelation &inner, const RunOptions &options,
                                      std::ostream &out)
{
    RelaxationSchedule schedule;
    schedule.steps = options.steps;
    schedule.tolerance = options.tolerance;
    schedule.measure_every = options.print_every;
    RelaxationTablePrinter printer(out, options.tolerance);
    RelaxationResult result = relaxToEquilibrium(relaxation, inner, schedule, printer);
    printer.finished(result.converged, result.steps_run);
    return std::move(result.history);
}
} // namespace bodyfit
