#include "relaxation_loop.h"
#include "bodyfit_error.h"

#include <algorithm>

namespace bodyfit
{
DiagnosticsHistory relaxToEquilibrium(RelaxationStep &relaxation, InnerRelation &inner, const RunOptions &options,
                                      std::ostream &out)
{
    DiagnosticsHistory history;
    history.add(measureRelaxation(inner, 0, 0.0));
    out << RelaxationDiagnostics::tableHeader() << "\n" << history.rows().back().tableRow() << std::endl;
    SPHBody &body = inner.body();
    // A body whose parts are all thinner than about 4 dx has no interior particle: its interior
    // residual is that of nothing, and would say "converged" at once.
    if (options.tolerance > 0.0 && history.rows().back().interior_particles == 0)
        throw InputError("--tolerance needs interior particles (deeper than 2h) to measure the interior residual, and "
                         "body '" + body.name() + "' has none at this resolution: give --steps N instead");
    const ParticleVariable<Real> &phi = body.particles().getVariable<Real>("Phi");
    for (int step = 1; step <= options.steps; ++step)
    {
        relaxation.exec();
        // Converged: the interior residual below the tolerance and no particle outside, by the
        // step's own level-set values and then by the measurement.
        const bool candidate = options.tolerance > 0.0 && relaxation.interiorResidual() < options.tolerance &&
                               std::none_of(phi.begin(), phi.end(), [](Real p) { return p > 0.0; });
        if (step % options.print_every == 0 || step == options.steps || candidate)
        {
            history.add(measureRelaxation(inner, step, relaxation.lastTimeStep()));
            out << history.rows().back().tableRow() << std::endl;
        }
        const bool converged = candidate && history.rows().back().particles_outside == 0;
        if (converged)
        {
            out << "converged: interior residual below " << options.tolerance << " after " << step << " steps\n";
            break;
        }
    }
    return history;
}
} // namespace bodyfit
