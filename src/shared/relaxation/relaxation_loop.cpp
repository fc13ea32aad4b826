#include "relaxation_loop.h"

namespace bodyfit
{
DiagnosticsHistory relaxToEquilibrium(RelaxationStep &relaxation, InnerRelation &inner, const RunOptions &options,
                                      std::ostream &out)
{
    DiagnosticsHistory history;
    history.add(measureRelaxation(inner, 0, 0.0));
    out << RelaxationDiagnostics::tableHeader() << "\n" << history.rows().back().tableRow() << std::endl;
    for (int step = 1; step <= options.steps; ++step)
    {
        relaxation.exec();
        const bool converged = options.tolerance > 0.0 && relaxation.interiorResidual() < options.tolerance;
        if (step % options.print_every == 0 || step == options.steps || converged)
        {
            history.add(measureRelaxation(inner, step, relaxation.lastTimeStep()));
            out << history.rows().back().tableRow() << std::endl;
        }
        if (converged)
        {
            out << "converged: interior residual below " << options.tolerance << " after " << step << " steps\n";
            break;
        }
    }
    return history;
}
} // namespace bodyfit
