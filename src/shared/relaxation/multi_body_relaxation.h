// Several bodies relaxed together, each against its own surface and against the particles of the
// bodies it touches, so that an interface between two bodies (water and the tank it fills) is
// body-fitted from both sides. Each step rebuilds every body's neighbours, then computes every
// acceleration from the same configuration, then moves and bounds every body.
#pragma once

#include "relaxation_step.h"

#include <memory>
#include <vector>

namespace bodyfit
{
class MultiBodyRelaxation
{
  public:
    /** Bodies whose boxes come within a cut-off of each other see each other's particles. Every
     *  body's step takes `options`, but for surface_layer_depth, 0.5 here (bounding from above
     *  only). Throws InputError for fewer than two bodies or a body without a shape. */
    MultiBodyRelaxation(const std::vector<SPHBody *> &bodies, const RelaxationOptions &options = RelaxationOptions());

    /** One step for every body. */
    void exec();
    std::size_t numberOfBodies() const { return bodies_.size(); }
    SPHBody &body(std::size_t k) const { return *bodies_[k]; }
    InnerRelation &inner(std::size_t k) const { return *inner_[k]; }
    RelaxationStep &step(std::size_t k) const { return *steps_[k]; }

  private:
    std::vector<SPHBody *> bodies_;
    std::vector<std::unique_ptr<InnerRelation>> inner_;
    std::vector<std::unique_ptr<ContactRelation>> contacts_;
    std::vector<std::unique_ptr<RelaxationStep>> steps_;
};
} // namespace bodyfit
