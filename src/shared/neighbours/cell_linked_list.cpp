#include "cell_linked_list.h"
#include "bodyfit_error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace bodyfit
{
CellLinkedList::CellLinkedList(const BoundingBox &box, Real cutoff, Real skin)
    : origin_(box.lower), cutoff_(cutoff), cutoff_squared_(cutoff * cutoff), skin_(skin),
      cell_size_((cutoff + skin) / cells_per_cutoff), inverse_cell_size_(cells_per_cutoff / (cutoff + skin))
{
    if (!(cutoff > 0.0) || !std::isfinite(cutoff) || !(skin >= 0.0) || !std::isfinite(skin) || box.isEmpty())
        throw InputError("cell-linked list needs a positive cut-off, a non-negative skin and a non-empty box");
    const Vecd cells = box.size() * inverse_cell_size_;
    double total = 1.0;
    for (int d = 0; d < Dimensions; ++d)
    {
        if (!(cells[d] < 1.0e9))
            throw InputError("cell-linked list: the domain is too large for its cut-off");
        total *= std::ceil(cells[d]) + 1.0;
        number_of_cells_[d] = static_cast<int>(std::ceil(cells[d])) + 1;
    }
    if (total > 1.0e9)
    {
        char gigabytes[32];
        std::snprintf(gigabytes, sizeof gigabytes, "%.3g", total * sizeof(std::uint32_t) / 1e9);
        throw InputError("the cell-linked list over the domain would need " + std::string(gigabytes) +
                         " GB of memory for its cells: the particle spacing is too small for the domain");
    }
    cell_start_.assign(numberOfCells(number_of_cells_) + 1, 0);
}

void CellLinkedList::build(const std::vector<Vecd> &positions)
{
    const std::size_t n = positions.size();
    if (n >= std::numeric_limits<std::uint32_t>::max())
        throw InputError("too many particles for one cell-linked list");
    positions_ = &positions;
    ++builds_;
    particle_cells_.resize(n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
        if (!positions[i].allFinite())
            throw std::runtime_error("particle " + std::to_string(i) + " has a non-finite position");
        particle_cells_[i] = static_cast<std::uint32_t>(linearCellIndex(cellOf(positions[i]), number_of_cells_));
    });
    // Counting sort, sequential so the order within a cell is the particle order.
    std::fill(cell_start_.begin(), cell_start_.end(), 0);
    for (std::size_t i = 0; i < n; ++i)
        ++cell_start_[particle_cells_[i] + 1];
    for (std::size_t c = 1; c < cell_start_.size(); ++c)
        cell_start_[c] += cell_start_[c - 1];
    sorted_particles_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        sorted_particles_[cell_start_[particle_cells_[i]]++] = static_cast<std::uint32_t>(i);
    // cell_start_ now holds each cell's end; shift back to starts.
    for (std::size_t c = cell_start_.size() - 1; c > 0; --c)
        cell_start_[c] = cell_start_[c - 1];
    cell_start_[0] = 0;
    if (skin_ > 0.0)
        positions_at_build_ = positions;
}

Real largestDisplacement(const std::vector<Vecd> &now, const std::vector<Vecd> &before)
{
    if (now.size() != before.size())
        return std::numeric_limits<Real>::infinity();
    const Real squared = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, now.size(), 4096), Real(0),
        [&](const tbb::blocked_range<std::size_t> &range, Real largest) {
            for (std::size_t i = range.begin(); i != range.end(); ++i)
                largest = std::max(largest, (now[i] - before[i]).squaredNorm());
            return largest;
        },
        [](Real a, Real b) { return std::max(a, b); });
    return std::sqrt(squared);
}

Real CellLinkedList::maxDisplacementSinceBuild() const
{
    return positions_ ? largestDisplacement(*positions_, positions_at_build_) : std::numeric_limits<Real>::infinity();
}
} // namespace bodyfit
