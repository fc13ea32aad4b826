#include "relaxation_step.h"
#include "close_pair_removal.h"

namespace bodyfit
{
RelaxationStep::RelaxationStep(InnerRelation &inner, const RelaxationOptions &options)
    : inner_(inner), options_(options), acceleration_(inner, options.level_set_correction), time_step_(inner.body()),
      position_update_(inner.body()), surface_bounding_(inner.body()), interior_residual_(inner.body())
{
}

Real RelaxationStep::exec()
{
    inner_.update();
    acceleration_.exec();
    last_dt_ = time_step_.exec();
    position_update_.exec(last_dt_);
    surface_bounding_.exec();
    ++steps_;
    if (options_.close_pair_interval > 0 && steps_ % options_.close_pair_interval == 0)
        removed_particles_ += removeCloseParticles(inner_, options_.close_pair_fraction);
    return last_dt_;
}
} // namespace bodyfit
