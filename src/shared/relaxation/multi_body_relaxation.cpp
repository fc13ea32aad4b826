#include "multi_body_relaxation.h"

namespace bodyfit
{
MultiBodyRelaxation::MultiBodyRelaxation(const std::vector<SPHBody *> &bodies, const RelaxationOptions &options)
    : bodies_(bodies)
{
    if (bodies_.size() < 2)
        throw InputError("multi-body relaxation needs at least two bodies");
    // Bounded from above only: across an interface the other body's particles, not the surface
    // layer held at -dx/2 of its own shape, fit the two bodies to each other.
    RelaxationOptions step_options = options;
    step_options.surface_layer_depth = 0.5;
    for (SPHBody *body : bodies_)
    {
        body->shape(); // throws for a body without a shape
        inner_.push_back(std::make_unique<InnerRelation>(*body));
        steps_.push_back(std::make_unique<RelaxationStep>(*inner_.back(), step_options));
        steps_.back()->keepCellListCurrent(); // the other bodies' contact neighbours are found in it
    }
    for (std::size_t a = 0; a < bodies_.size(); ++a)
    {
        const BoundingBox reach = bodies_[a]->shape().boundingBox().expanded(bodies_[a]->kernel().cutoffRadius());
        std::vector<SPHBody *> touching;
        for (std::size_t b = 0; b < bodies_.size(); ++b)
        {
            const BoundingBox other = bodies_[b]->shape().boundingBox();
            if (b != a && !BoundingBox(reach.lower.cwiseMax(other.lower), reach.upper.cwiseMin(other.upper)).isEmpty())
                touching.push_back(bodies_[b]);
        }
        if (touching.empty())
            continue;
        contacts_.push_back(std::make_unique<ContactRelation>(*bodies_[a], touching));
        steps_[a]->setContact(*contacts_.back());
    }
}

void MultiBodyRelaxation::exec()
{
    for (auto &step : steps_)
        step->updateConfiguration();
    for (auto &step : steps_)
        step->computeAcceleration();
    for (auto &step : steps_)
        step->moveAndBound();
}
} // namespace bodyfit
