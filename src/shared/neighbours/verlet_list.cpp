#include "verlet_list.h"
#include "bodyfit_error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace bodyfit
{
namespace
{
constexpr std::size_t particles_per_block = 512;
}

VerletList::VerletList(Real cutoff, Real skin) : cutoff_(cutoff), cutoff_squared_(cutoff * cutoff), skin_(skin)
{
    if (!(cutoff > 0.0) || !std::isfinite(cutoff) || !(skin >= 0.0) || !std::isfinite(skin))
        throw InputError("Verlet list needs a positive cut-off and a non-negative skin");
}

void VerletList::build(const CellLinkedList &cells, const std::vector<Vecd> &positions)
{
    const std::size_t n = positions.size();
    if (n >= std::numeric_limits<std::uint32_t>::max())
        throw InputError("too many particles for one Verlet list");
    const Real radius = cutoff_ + skin_, radius_squared = radius * radius;
    if (cells.cutoff() + cells.skin() < radius)
        throw std::logic_error("Verlet list: the cell list's cells are too small for the cut-off plus skin");
    positions_ = &positions;
    ++builds_;
    const std::size_t blocks = (n + particles_per_block - 1) / particles_per_block;
    counts_.resize(n);
    block_candidates_.resize(std::max(blocks, block_candidates_.size()));
    // One pass: each block of particles gathers its candidates into its own buffer, kept from
    // build to build, and the buffers are joined in particle order.
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        std::vector<std::uint32_t> &buffer = block_candidates_[b];
        buffer.clear();
        const std::size_t last = std::min(n, (b + 1) * particles_per_block);
        for (std::size_t i = b * particles_per_block; i < last; ++i)
        {
            const Vecd point = positions[i];
            const std::size_t before = buffer.size();
            cells.forEachParticleWithinReach(point, [&](std::size_t j) {
                if (j != i && (point - positions[j]).squaredNorm() < radius_squared)
                    buffer.push_back(static_cast<std::uint32_t>(j));
            });
            counts_[i] = static_cast<std::uint32_t>(buffer.size() - before);
        }
    });
    start_.resize(n + 1);
    start_[0] = 0;
    for (std::size_t i = 0; i < n; ++i)
        start_[i + 1] = start_[i] + counts_[i];
    candidates_.resize(start_[n]);
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        const std::vector<std::uint32_t> &buffer = block_candidates_[b];
        if (!buffer.empty())
            std::memcpy(candidates_.data() + start_[b * particles_per_block], buffer.data(),
                        buffer.size() * sizeof(std::uint32_t));
    });
    positions_at_build_ = positions;
}

void VerletList::build(const BoundingBox &domain, const std::vector<Vecd> &positions)
{
    if (!cells_ || !(cells_domain_.lower == domain.lower && cells_domain_.upper == domain.upper))
    {
        cells_.emplace(domain, cutoff_ + skin_);
        cells_domain_ = domain;
    }
    cells_->build(positions);
    build(*cells_, positions);
}

bool VerletList::needsRebuild(const std::vector<Vecd> &positions) const
{
    if (positions_ != &positions || positions.size() != positions_at_build_.size())
        return true;
    const Real limit_squared = 0.25 * skin_ * skin_;
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, positions.size(), 4096), false,
        [&](const tbb::blocked_range<std::size_t> &range, bool moved) {
            for (std::size_t i = range.begin(); i != range.end() && !moved; ++i)
                moved = !((positions[i] - positions_at_build_[i]).squaredNorm() <= limit_squared);
            return moved;
        },
        [](bool a, bool b) { return a || b; });
}

Real VerletList::maxDisplacementSinceBuild(const std::vector<Vecd> &positions) const
{
    return positions_ == &positions ? largestDisplacement(positions, positions_at_build_)
                                    : std::numeric_limits<Real>::infinity();
}
} // namespace bodyfit
