#include "close_pair_removal.h"

#include <tbb/parallel_for.h>

namespace bodyfit
{
namespace
{
template <class Neighbours>
std::size_t removeCloseParticlesOf(InnerRelation &inner, const Neighbours &neighbours, Real fraction)
{
    BaseParticles &particles = inner.body().particles();
    const Real too_close = fraction * inner.body().dx();
    std::vector<char> remove(particles.size(), 0);
    tbb::parallel_for(std::size_t(0), particles.size(), [&](std::size_t j) {
        neighbours.forEachNeighbor(j, [&](std::size_t i, const Vecd &, Real distance) {
            if (i < j && distance < too_close)
                remove[j] = 1;
        });
    });
    std::vector<std::size_t> kept;
    kept.reserve(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (!remove[i])
            kept.push_back(i);
    const std::size_t removed = particles.size() - kept.size();
    if (removed > 0)
    {
        particles.reorder(kept);
        inner.update();
    }
    return removed;
}
} // namespace

std::size_t removeCloseParticles(InnerRelation &inner, Real fraction)
{
    inner.update();
    return removeCloseParticlesOf(inner, inner, fraction);
}

std::size_t removeCloseParticles(InnerRelation &inner, const VerletList &pairs, Real fraction)
{
    return removeCloseParticlesOf(inner, pairs, fraction);
}
} // namespace bodyfit
