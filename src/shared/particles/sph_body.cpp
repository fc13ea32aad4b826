#include "sph_body.h"

#include <sstream>

namespace bodyfit
{
SPHBody::SPHBody(const SPHSystem &system, const std::string &name, std::shared_ptr<const LevelSetShape> shape,
                 Real h_ratio)
    : system_(system), name_(name), shape_(std::move(shape)), kernel_(h_ratio * system.referenceSpacing())
{
    const BoundingBox box = shape_->boundingBox();
    if (!system.domain().contains(box))
    {
        std::ostringstream message;
        message << "body '" << name << "' (bounding box " << box.lower.transpose() << " to "
                << box.upper.transpose() << ") does not fit in the domain " << system.domain().lower.transpose()
                << " to " << system.domain().upper.transpose();
        throw InputError(message.str());
    }
}
} // namespace bodyfit
