#include "sph_body.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <sstream>

namespace bodyfit
{
SPHBody::SPHBody(SPHSystem &system, const std::string &name, std::shared_ptr<const LevelSetShape> shape,
                 Real h_ratio)
    : system_(system), name_(name), shape_(std::move(shape)), h_ratio_(h_ratio), kernel_(h_ratio * system.referenceSpacing()),
      cell_list_(system.domain(), kernel_.cutoffRadius())
{
    if (!(h_ratio > 0.0) || !std::isfinite(h_ratio))
        throw InputError("body '" + name + "': the smoothing length ratio h/dx must be positive");
    if (shape_)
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
    particles_.setOwnerName("body '" + name + "'");
    system_.addBody(*this);
}

SPHBody::~SPHBody() { system_.removeBody(*this); }

const LevelSetShape &SPHBody::shape() const
{
    if (!shape_)
        throw InputError("body '" + name_ + "' has no shape");
    return *shape_;
}

void SPHBody::setNeighbourSkin(Real skin)
{
    cell_list_ = CellLinkedList(system_.domain(), kernel_.cutoffRadius(), skin);
    if (pair_list_)
        keepPairList();
}

void SPHBody::keepPairList()
{
    pair_list_.emplace(kernel_.cutoffRadius(), cell_list_.skin());
    if (cell_list_.builds() > 0)
        updateNeighbourLists();
}

bool SPHBody::neighboursNeedRebuild() const
{
    return pair_list_ ? pair_list_->needsRebuild(particles_.positions()) : cell_list_.needsRebuild();
}

Real SPHBody::neighbourMoveAllowance() const
{
    if (pair_list_)
        return 0.5 * pair_list_->skin() - pair_list_->maxDisplacementSinceBuild(particles_.positions());
    return cell_list_.skin() - cell_list_.maxDisplacementSinceBuild();
}

void SPHBody::updateCellLinkedList()
{
    const auto &positions = particles_.positions();
    const BoundingBox &domain = system_.domain();
    // Finite positions outside the domain are particles that left it; non-finite ones are left
    // for the list to report, with the particle's index.
    const std::size_t outside = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, positions.size(), 4096), std::size_t(0),
        [&](const tbb::blocked_range<std::size_t> &range, std::size_t count) {
            for (std::size_t i = range.begin(); i != range.end(); ++i)
                count += positions[i].allFinite() && !domain.contains(positions[i]);
            return count;
        },
        [](std::size_t a, std::size_t b) { return a + b; });
    if (outside > 0)
    {
        std::vector<std::size_t> kept;
        kept.reserve(positions.size() - outside);
        for (std::size_t i = 0; i < positions.size(); ++i)
            if (!positions[i].allFinite() || domain.contains(positions[i]))
                kept.push_back(i);
        particles_.reorder(kept);
        particles_lost_ += outside;
    }
    cell_list_.build(particles_.positions());
    if (pair_list_ && outside > 0)
        pair_list_->build(cell_list_, particles_.positions());
}

void SPHBody::updateNeighbourLists()
{
    updateCellLinkedList();
    if (pair_list_)
        pair_list_->build(cell_list_, particles_.positions());
}

void SPHBody::sortParticlesByCell()
{
    updateCellLinkedList();
    const auto &order = cell_list_.particlesInCellOrder();
    particles_.reorder(std::vector<std::size_t>(order.begin(), order.end()));
    cell_list_.build(particles_.positions());
    if (pair_list_)
        pair_list_->build(cell_list_, particles_.positions());
}
} // namespace bodyfit
