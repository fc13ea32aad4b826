// Verlet neighbour list: for each particle, the particles within the cut-off plus a skin when the
// list was built. Every loop takes both particles' current positions and passes on only the pairs
// now within the cut-off. Until some particle has moved more than half the skin since the build,
// no pair can have closed from beyond the cut-off plus skin to within the cut-off, so a loop finds
// the pairs a cell-list search finds, among fewer candidates: a ball of the cut-off plus skin
// instead of the cells around it.
#pragma once

#include "cell_linked_list.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace bodyfit
{
class VerletList
{
  public:
    /** Throws InputError unless the cut-off is positive and the skin non-negative. */
    VerletList(Real cutoff, Real skin);

    /** The candidates of every particle from a cell list just built from `positions` (which must
     *  outlive the list: every loop reads them) whose cut-off plus skin covers this list's, in the
     *  cell list's order, each particle's own in parallel so the list does not depend on the
     *  threads. Throws std::logic_error for a cell list of a shorter reach. */
    void build(const CellLinkedList &cells, const std::vector<Vecd> &positions);
    /** The same from a cell list of the list's own over the domain, with cells half the cut-off
     *  plus skin wide, so that the search reaches two cells each way (a cell list made for the
     *  cut-off alone needs three for the skin). */
    void build(const BoundingBox &domain, const std::vector<Vecd> &positions);
    /** True before the first build, when the particles are not those of the build (another count)
     *  or some particle moved more than half the skin since. */
    bool needsRebuild(const std::vector<Vecd> &positions) const;

    /** Largest distance any particle moved since the build; infinite before the first build or
     *  for other particles. */
    Real maxDisplacementSinceBuild(const std::vector<Vecd> &positions) const;

    /** Makes the next needsRebuild true: the particles were reordered, so indices changed. */
    void invalidate() { positions_at_build_.clear(); }

    /** Calls f(j, r_i - r_j, |r_i - r_j|) for every particle j != i now within the cut-off. */
    template <typename Function>
    void forEachNeighbor(std::size_t i, const Function &f) const
    {
        const Vecd *positions = positions_->data();
        const Vecd point = positions[i];
        const std::uint32_t *candidate = candidates_.data();
        for (std::size_t k = start_[i], end = start_[i + 1]; k < end; ++k)
        {
            const std::uint32_t j = candidate[k];
            const Vecd displacement = point - positions[j];
            const Real distance_squared = displacement.squaredNorm();
            if (distance_squared < cutoff_squared_)
                f(static_cast<std::size_t>(j), displacement, std::sqrt(distance_squared));
        }
    }

    /** sum + f(j, r_i - r_j, |r_i - r_j|) over every particle j != i now within the cut-off. The
     *  running sum is this function's own local, which nothing outside the loop can reach, so the
     *  compiler keeps it in registers; sums captured by reference in forEachNeighbor's f may be
     *  kept in memory, stored and reloaded at every pair. */
    template <typename Sum, typename Function>
    Sum sumOverNeighbors(std::size_t i, Sum sum, const Function &f) const
    {
        const Vecd *positions = positions_->data();
        const Vecd point = positions[i];
        const std::uint32_t *candidate = candidates_.data();
        for (std::size_t k = start_[i], end = start_[i + 1]; k < end; ++k)
        {
            const std::uint32_t j = candidate[k];
            const Vecd displacement = point - positions[j];
            const Real distance_squared = displacement.squaredNorm();
            if (distance_squared < cutoff_squared_)
                sum += f(static_cast<std::size_t>(j), displacement, std::sqrt(distance_squared));
        }
        return sum;
    }

    /** The candidates of particle i, [first, last): those within the cut-off plus skin at the
     *  build, for loops that check the current distances themselves. */
    const std::uint32_t *firstCandidate(std::size_t i) const { return candidates_.data() + start_[i]; }
    const std::uint32_t *lastCandidate(std::size_t i) const { return candidates_.data() + start_[i + 1]; }

    Real cutoff() const { return cutoff_; }
    Real skin() const { return skin_; }
    /** Builds so far. */
    std::size_t builds() const { return builds_; }
    std::size_t memoryBytes() const
    {
        return start_.capacity() * sizeof(std::size_t) + candidates_.capacity() * sizeof(std::uint32_t) +
               positions_at_build_.capacity() * sizeof(Vecd) + (cells_ ? cells_->memoryBytes() : 0);
    }

  private:
    Real cutoff_, cutoff_squared_, skin_;
    std::size_t builds_ = 0;
    const std::vector<Vecd> *positions_ = nullptr;
    std::vector<std::size_t> start_;          // candidates of particle i: [start_[i], start_[i+1])
    std::vector<std::uint32_t> candidates_;
    std::vector<std::uint32_t> counts_;       // per particle, while building
    std::vector<std::vector<std::uint32_t>> block_candidates_; // per block of particles, while building
    std::vector<Vecd> positions_at_build_;
    std::optional<CellLinkedList> cells_; // of the domain build, kept from build to build
    BoundingBox cells_domain_;
};
} // namespace bodyfit
