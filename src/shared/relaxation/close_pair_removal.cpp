#include "close_pair_removal.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace bodyfit
{
namespace
{
/** Removes the particles flagged, keeping the others' order, and rebuilds the cell list. */
std::size_t removeFlagged(InnerRelation &inner, const std::vector<char> &remove)
{
    BaseParticles &particles = inner.body().particles();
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

constexpr std::size_t particles_per_task = 1024;
} // namespace

std::size_t removeCloseParticles(InnerRelation &inner, Real fraction)
{
    inner.update();
    const Real too_close = fraction * inner.body().dx();
    std::vector<char> remove(inner.body().particles().size(), 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, remove.size(), particles_per_task),
                      [&](const tbb::blocked_range<std::size_t> &range) {
                          for (std::size_t j = range.begin(); j != range.end(); ++j)
                              inner.forEachNeighbor(j, [&](std::size_t i, const Vecd &, Real distance) {
                                  if (i < j && distance < too_close)
                                      remove[j] = 1;
                              });
                      });
    return removeFlagged(inner, remove);
}

std::size_t removeCloseParticles(InnerRelation &inner, const VerletList &pairs, Real fraction)
{
    const Real too_close = std::min(fraction * inner.body().dx(), pairs.cutoff()),
               too_close_squared = too_close * too_close;
    const auto &positions = inner.body().particles().positions();
    std::vector<char> remove(positions.size(), 0);
    // Straight over the candidates, by squared distance: the pairs this close are far within
    // the cut-off, and the loop needs no square root.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, remove.size(), particles_per_task),
                      [&](const tbb::blocked_range<std::size_t> &range) {
                          for (std::size_t j = range.begin(); j != range.end(); ++j)
                              for (const std::uint32_t *k = pairs.firstCandidate(j); k != pairs.lastCandidate(j); ++k)
                                  if (*k < j && (positions[j] - positions[*k]).squaredNorm() < too_close_squared)
                                  {
                                      remove[j] = 1;
                                      break;
                                  }
                      });
    return removeFlagged(inner, remove);
}
} // namespace bodyfit
