// Cell-linked list: particles binned into cells of the cut-off size by a counting sort, with a
// cell-ordered copy of their positions so that the neighbour loop streams through memory.
// Nothing per pair is stored: neighbours are found again whenever they are needed.
#pragma once

#include "base_data_type.h"
#include "bounding_box.h"
#include "cell_neighbourhood.h"

#include <cstdint>
#include <vector>

namespace bodyfit
{
class CellLinkedList
{
  public:
    /** Cells of size cutoff over the box; particles outside it go to the nearest boundary cell,
     *  which keeps every pair closer than the cut-off in neighbouring cells. */
    CellLinkedList(const BoundingBox &box, Real cutoff);

    /** Throws std::runtime_error naming the particle if a position is not finite. */
    void build(const std::vector<Vecd> &positions);

    /** Calls f(j, displacement r_i - r_j, distance) for every particle j != i within the cut-off of
     *  point (the position of particle i; pass i = -1 for a point that is not a particle). */
    template <typename Function>
    void forEachNeighbor(const Vecd &point, std::size_t i, const Function &f) const
    {
        forEachNeighbourCellRow(cellOf(point), number_of_cells_, [&](std::size_t first, std::size_t last) {
            const std::uint32_t end = cell_start_[last + 1];
            for (std::uint32_t k = cell_start_[first]; k < end; ++k)
            {
                const Vecd displacement = point - sorted_positions_[k];
                const Real distance_squared = displacement.squaredNorm();
                if (distance_squared < cutoff_squared_ && sorted_particles_[k] != i)
                    f(static_cast<std::size_t>(sorted_particles_[k]), displacement, std::sqrt(distance_squared));
            }
        });
    }

    /** Particle indices in cell order, as of the last build. */
    const std::vector<std::uint32_t> &particlesInCellOrder() const { return sorted_particles_; }
    Real cutoff() const { return cutoff_; }

  private:
    Arrayi cellOf(const Vecd &point) const
    {
        Arrayi cell;
        for (int d = 0; d < Dimensions; ++d)
        {
            const Real x = (point[d] - origin_[d]) * inverse_cell_size_;
            cell[d] = x <= 0.0 ? 0 : std::min(static_cast<int>(x), number_of_cells_[d] - 1);
        }
        return cell;
    }

    Vecd origin_;
    Real cutoff_, cutoff_squared_, inverse_cell_size_;
    Arrayi number_of_cells_;
    std::vector<std::uint32_t> cell_start_; // particles of cell c: [cell_start_[c], cell_start_[c+1])
    std::vector<std::uint32_t> particle_cells_;
    std::vector<std::uint32_t> sorted_particles_;
    std::vector<Vecd> sorted_positions_;
};
} // namespace bodyfit
