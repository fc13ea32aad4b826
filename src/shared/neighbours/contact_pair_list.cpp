#include "contact_pair_list.h"
#include "bodyfit_error.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace bodyfit
{
namespace
{
constexpr std::size_t particles_per_block = 512;
}

ContactPairList::ContactPairList(Real cutoff, Real skin)
    : cutoff_squared_(cutoff * cutoff), radius_(cutoff + skin)
{
    if (!(cutoff > 0.0) || !std::isfinite(cutoff) || !(skin >= 0.0) || !std::isfinite(skin))
        throw InputError("contact pair list needs a positive cut-off and a non-negative skin");
}

void ContactPairList::build(const std::vector<Vecd> &positions, const CellLinkedList &own, const CellLinkedList &contact)
{
    const std::size_t n = positions.size();
    if (n >= std::numeric_limits<std::uint32_t>::max())
        throw InputError("too many particles for one contact pair list");
    static const std::vector<Vecd> none;
    const std::vector<Vecd> &contact_positions = contact.positions() ? *contact.positions() : none;
    const Real radius_squared = radius_ * radius_;
    const std::size_t blocks = (n + particles_per_block - 1) / particles_per_block;
    counts_.resize(n);
    block_candidates_.resize(std::max(blocks, block_candidates_.size()));
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        std::vector<std::uint32_t> &buffer = block_candidates_[b];
        buffer.clear();
        const std::size_t last = std::min(n, (b + 1) * particles_per_block);
        for (std::size_t i = b * particles_per_block; i < last; ++i)
        {
            const Vecd point = positions[i];
            const std::size_t before = buffer.size();
            contact.forEachParticleNear(point, radius_, [&](std::size_t j) {
                if ((point - contact_positions[j]).squaredNorm() < radius_squared)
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
    own_builds_ = own.builds();
    contact_builds_ = contact.builds();
}
} // namespace bodyfit
