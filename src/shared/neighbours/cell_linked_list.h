// Cell-linked list: particles binned into cells by a counting sort. The neighbour loop reads the
// particles' current positions, so a pair's displacement is never a current r_i with a stale r_j.
// Cells are half the cut-off plus skin wide and a point's neighbours are searched in the cells
// within two of its own: a third fewer candidates than cells of the whole cut-off. Every row of
// that cube is visited: cutting rows to the cells a ball reaches costs the pair loops more in
// bookkeeping per row than the candidates it saves.
// The binning stays right for pairs within the cut-off until some particle has moved more than
// the skin since the last build (Verlet's criterion, see needsRebuild). With no skin the list
// must be rebuilt whenever particles move.
#pragma once

#include "base_data_type.h"
#include "bounding_box.h"
#include "cell_neighbourhood.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace bodyfit
{
/** The largest |now_i - before_i| (in parallel); infinite when the two differ in length. */
Real largestDisplacement(const std::vector<Vecd> &now, const std::vector<Vecd> &before);

class CellLinkedList
{
  public:
    /** Cells per cut-off plus skin; the search reaches this many cells each way. */
    static constexpr int cells_per_cutoff = 2;

    /** Cells of size (cutoff + skin) / cells_per_cutoff over the box. Throws InputError for a non-positive cut-off, a
     *  negative skin, an empty box or one that would need more than 10^9 cells. */
    CellLinkedList(const BoundingBox &box, Real cutoff, Real skin = 0.0);

    /** Bins the particles, which must lie in the box (SPHBody removes those that leave it); throws
     *  std::runtime_error naming the particle if a position is not finite. The list keeps a
     *  reference to `positions`, which must outlive it, and reads them in every neighbour loop. */
    void build(const std::vector<Vecd> &positions);

    /** Calls f(j, displacement r_i - r_j, distance) for every particle j != i within the cut-off of
     *  point (the position of particle i; pass i = -1 for a point that is not a particle). */
    template <typename Function>
    void forEachNeighbor(const Vecd &point, std::size_t i, const Function &f) const
    {
        const Vecd *positions = positions_->data();
        forEachNeighbourCellRow(cellOf(point), number_of_cells_, cells_per_cutoff, [&](std::size_t first, std::size_t last) {
            const std::uint32_t end = cell_start_[last + 1];
            for (std::uint32_t k = cell_start_[first]; k < end; ++k)
            {
                const std::uint32_t j = sorted_particles_[k];
                const Vecd displacement = point - positions[j];
                const Real distance_squared = displacement.squaredNorm();
                if (distance_squared < cutoff_squared_ && j != i)
                    f(static_cast<std::size_t>(j), displacement, std::sqrt(distance_squared));
            }
        });
    }

    /** sum + f(j, point - r_j, |point - r_j|) over the particles forEachNeighbor visits. */
    template <typename Sum, typename Function>
    Sum sumOverNeighbors(const Vecd &point, std::size_t i, Sum sum, const Function &f) const
    {
        forEachNeighbor(point, i, [&](std::size_t j, const Vecd &displacement, Real distance) {
            sum += f(j, displacement, distance);
        });
        return sum;
    }

    /** Calls f(j) for every particle j binned in the cells within reach of a ball of `radius`
     *  around point (with the skin added: a superset of the particles within radius until the
     *  list needs a rebuild), in the order forEachNeighbor visits them. */
    template <typename Function>
    void forEachParticleNear(const Vecd &point, Real radius, const Function &f) const
    {
        const int reach = static_cast<int>(std::ceil((radius + skin_) * inverse_cell_size_));
        forEachNeighbourCellRow(cellOf(point), number_of_cells_, reach, [&](std::size_t first, std::size_t last) {
            const std::uint32_t end = cell_start_[last + 1];
            for (std::uint32_t k = cell_start_[first]; k < end; ++k)
                f(static_cast<std::size_t>(sorted_particles_[k]));
        });
    }

    /** Calls f(j) for every particle binned within cells_per_cutoff cells of the point's cell: right
     *  after a build, a superset of the particles within the cut-off plus the skin of the point. */
    template <typename Function>
    void forEachParticleWithinReach(const Vecd &point, const Function &f) const
    {
        forEachNeighbourCellRow(cellOf(point), number_of_cells_, cells_per_cutoff, [&](std::size_t first, std::size_t last) {
            const std::uint32_t end = cell_start_[last + 1];
            for (std::uint32_t k = cell_start_[first]; k < end; ++k)
                f(static_cast<std::size_t>(sorted_particles_[k]));
        });
    }

    /** Calls f(j) for every particle binned in a cell whose index lies in [lower, upper). */
    template <typename Function>
    void forEachParticleInCells(const Arrayi &lower, const Arrayi &upper, const Function &f) const
    {
        forEachIndexInBox(lower.max(0), upper.min(number_of_cells_), [&](const Arrayi &cell) {
            const std::size_t c = linearCellIndex(cell, number_of_cells_);
            for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
                f(static_cast<std::size_t>(sorted_particles_[k]));
        });
    }

    /** Largest distance any particle moved since the last build. */
    Real maxDisplacementSinceBuild() const;
    /** True once some particle has moved farther than the skin: a pair within the cut-off may then
     *  lie in cells that are not neighbours. Always true without a skin. */
    bool needsRebuild() const { return skin_ <= 0.0 || maxDisplacementSinceBuild() > skin_; }

    /** Particle indices in cell order, as of the last build. */
    const std::vector<std::uint32_t> &particlesInCellOrder() const { return sorted_particles_; }
    Real cutoff() const { return cutoff_; }
    Real skin() const { return skin_; }
    Real cellSize() const { return cell_size_; }
    const Vecd &origin() const { return origin_; }
    const Arrayi &numberOfCellsPerAxis() const { return number_of_cells_; }
    std::size_t memoryBytes() const
    {
        return (cell_start_.capacity() + particle_cells_.capacity() + sorted_particles_.capacity()) *
                   sizeof(std::uint32_t) +
               positions_at_build_.capacity() * sizeof(Vecd);
    }
    /** Increases at every build, so that cached lists of particles in cells know when to refresh. */
    std::size_t builds() const { return builds_; }

    /** The cell of a point; points outside the box go to the nearest boundary cell. No overflow
     *  for any finite or infinite coordinate. */
    Arrayi cellOf(const Vecd &point) const
    {
        Arrayi cell;
        for (int d = 0; d < Dimensions; ++d)
        {
            const Real x = (point[d] - origin_[d]) * inverse_cell_size_;
            cell[d] = x >= 0.0 ? (x < Real(number_of_cells_[d] - 1) ? static_cast<int>(x) : number_of_cells_[d] - 1) : 0;
        }
        return cell;
    }

  private:
    Vecd origin_;
    Real cutoff_, cutoff_squared_, skin_, cell_size_, inverse_cell_size_;
    Arrayi number_of_cells_;
    std::size_t builds_ = 0;
    const std::vector<Vecd> *positions_ = nullptr;
    std::vector<std::uint32_t> cell_start_; // particles of cell c: [cell_start_[c], cell_start_[c+1])
    std::vector<std::uint32_t> particle_cells_;
    std::vector<std::uint32_t> sorted_particles_;
    std::vector<Vecd> positions_at_build_; // in particle order, for the skin criterion
};
} // namespace bodyfit
