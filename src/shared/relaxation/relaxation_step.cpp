#include "relaxation_step.h"
#include "bodyfit_error.h"
#include "close_pair_removal.h"
#include "timer.h"

#include <cmath>

namespace bodyfit
{
RelaxationStep::RelaxationStep(InnerRelation &inner, const RelaxationOptions &options)
    : inner_(inner), options_(options),
      acceleration_(inner, options.level_set_correction,
                    options.close_range_repulsion ? CloseRangeRepulsion::standard(inner.body().dx())
                                                  : CloseRangeRepulsion::off()),
      time_step_(RelaxationTimeStep::stableTimeStep(inner.body().kernel(), inner.body().dx())),
      position_update_(inner.body()), surface_bounding_(inner.body(), options.surface_layer_depth),
      interior_residual_(inner.body())
{
    if (!(options.neighbour_skin >= 0.0) || !std::isfinite(options.neighbour_skin))
        throw InputError("relaxation: the neighbour skin must be a non-negative number of dx");
    if (!(options.surface_layer_depth >= 0.5 && options.surface_layer_depth < 1.0))
        throw InputError("relaxation: the surface layer's depth must be at least 0.5 dx (bounding from above only) and "
                         "below 1 dx, where the next layer begins");
    if (options.neighbour_skin > 0.0)
    {
        pairs_.emplace(inner.body().kernel().cutoffRadius(), options.neighbour_skin * inner.body().dx());
        acceleration_.setNeighbourList(&*pairs_);
    }
}

Real RelaxationStep::exec()
{
    updateConfiguration();
    computeAcceleration();
    moveAndBound();
    return time_step_;
}

void RelaxationStep::updateConfiguration()
{
    Timer timer;
    if (!pairs_ || pairs_->needsRebuild(inner_.body().particles().positions()))
        rebuildNeighbours();
    else if (keep_cell_list_current_)
        inner_.update();
    times_.neighbours += timer.lap();
}

void RelaxationStep::rebuildNeighbours()
{
    inner_.update(); // also removes particles that left the domain, and checks the positions
    if (pairs_)
        pairs_->build(inner_.body().system().domain(), inner_.body().particles().positions());
}

void RelaxationStep::computeAcceleration()
{
    Timer timer;
    acceleration_.exec();
    phi_before_move_ = true;
    times_.acceleration += timer.lap();
}

void RelaxationStep::moveAndBound()
{
    Timer timer;
    position_update_.exec(time_step_);
    times_.position_update += timer.lap();
    // The acceleration's phi holds for the positions before this one update, if it ran since the
    // last move.
    surface_bounding_.skipDeepParticles(phi_before_move_ ? &inner_.body().particles().getVariable<Real>("Phi") : nullptr,
                                        position_update_.longestMove());
    phi_before_move_ = false;
    surface_bounding_.exec();
    times_.surface_bounding += timer.lap();
    ++steps_;
    if (options_.close_pair_interval > 0 && steps_ % options_.close_pair_interval == 0)
    {
        if (pairs_)
        {
            // The list must hold for the moved particles; a build here serves the next step too.
            if (pairs_->needsRebuild(inner_.body().particles().positions()))
                rebuildNeighbours();
            times_.neighbours += timer.lap();
            removed_particles_ += removeCloseParticles(inner_, *pairs_, options_.close_pair_fraction);
        }
        else
            removed_particles_ += removeCloseParticles(inner_, options_.close_pair_fraction);
        times_.close_pairs += timer.lap();
    }
}
} // namespace bodyfit
