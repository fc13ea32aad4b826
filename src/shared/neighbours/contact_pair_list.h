// The candidates of each particle of one body among the particles of another (a fluid's wall
// particles), from the other body's freshly built cell-linked list: those within the cut-off plus
// the skin. Every loop takes both particles' current positions and passes on only the pairs now
// within the cut-off. The list belongs to one build of each body's cell-linked list: once either
// is rebuilt (particles moved, left the domain or were sorted, or the other body moved as a
// whole), matches() is false and the caller searches the cells instead.
#pragma once

#include "cell_linked_list.h"

#include <cstdint>
#include <vector>

namespace bodyfit
{
class ContactPairList
{
  public:
    /** Throws InputError unless the cut-off is positive and the skin non-negative. */
    ContactPairList(Real cutoff, Real skin);

    /** The candidates in `contact` of every point of `positions`, in the cell list's order, each
     *  point's own in parallel. `own` is the cell list `positions` were just binned in. */
    void build(const std::vector<Vecd> &positions, const CellLinkedList &own, const CellLinkedList &contact);

    /** True while both cell lists are the builds this list was made from. */
    bool matches(const CellLinkedList &own, const CellLinkedList &contact) const
    {
        return own_builds_ == own.builds() && contact_builds_ == contact.builds() && own_builds_ > 0;
    }

    /** f(j, point - r_j, |point - r_j|) for every candidate j of particle i now within the cut-off. */
    template <typename Function>
    void forEachNeighbor(std::size_t i, const Vecd &point, const std::vector<Vecd> &contact_positions,
                         const Function &f) const
    {
        const Vecd *positions = contact_positions.data();
        const std::uint32_t *candidate = candidates_.data();
        for (std::uint32_t k = start_[i], end = start_[i + 1]; k < end; ++k)
        {
            const std::uint32_t j = candidate[k];
            const Vecd displacement = point - positions[j];
            const Real distance_squared = displacement.squaredNorm();
            if (distance_squared < cutoff_squared_)
                f(static_cast<std::size_t>(j), displacement, std::sqrt(distance_squared));
        }
    }

    std::size_t memoryBytes() const
    {
        return (start_.capacity() + candidates_.capacity() + counts_.capacity()) * sizeof(std::uint32_t);
    }

  private:
    Real cutoff_squared_, radius_;
    std::size_t own_builds_ = 0, contact_builds_ = 0;
    std::vector<std::uint32_t> start_; // candidates of particle i: [start_[i], start_[i+1])
    std::vector<std::uint32_t> candidates_;
    std::vector<std::uint32_t> counts_; // per particle, while building
    std::vector<std::vector<std::uint32_t>> block_candidates_; // per block of particles, while building
};
} // namespace bodyfit
