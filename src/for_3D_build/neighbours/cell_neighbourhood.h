// The cells within `reach` cells of a cell, visited as rows: along the last axis neighbouring
// cells are consecutive in the linear order, so a row is one contiguous range of a cell-sorted
// array.
#pragma once

#include "base_data_type.h"
#include "cell_axis_gap.h"
#include "mesh_iterators.h"

#include <algorithm>
#include <cmath>

namespace bodyfit
{
/** Calls f(first_cell, last_cell) (linear indices, inclusive) for each row of neighbouring cells. */
template <typename Function>
inline void forEachNeighbourCellRow(const Arrayi &cell, const Arrayi &number_of_cells, int reach, const Function &f)
{
    const int k0 = std::max(cell[2] - reach, 0), k1 = std::min(cell[2] + reach, number_of_cells[2] - 1);
    for (int i = std::max(cell[0] - reach, 0); i <= std::min(cell[0] + reach, number_of_cells[0] - 1); ++i)
        for (int j = std::max(cell[1] - reach, 0); j <= std::min(cell[1] + reach, number_of_cells[1] - 1); ++j)
            f(linearCellIndex(Arrayi(i, j, k0), number_of_cells), linearCellIndex(Arrayi(i, j, k1), number_of_cells));
}

/** The rows of forEachNeighbourCellRow cut to the cells that a ball of `radius` cells around
 *  the point at u (cell units) reaches: the same cells in the same order, less those that hold
 *  nothing within the radius, which are a third of the cube of cells within two. */
template <typename Function>
inline void forEachCellRowWithin(const Vecd &u, const Arrayi &cell, const Arrayi &number_of_cells, int reach,
                                 Real radius, const Function &f)
{
    const Real r2 = radius * radius;
    const int n2 = number_of_cells[2];
    for (int i = std::max(cell[0] - reach, 0); i <= std::min(cell[0] + reach, number_of_cells[0] - 1); ++i)
    {
        const Real gx = gapToCell(u[0], i, number_of_cells[0]), rx = r2 - gx * gx;
        if (rx < 0.0)
            continue;
        for (int j = std::max(cell[1] - reach, 0); j <= std::min(cell[1] + reach, number_of_cells[1] - 1); ++j)
        {
            const Real gy = gapToCell(u[1], j, number_of_cells[1]), rest = rx - gy * gy;
            if (rest < 0.0)
                continue;
            const Real rz = std::sqrt(rest);
            const int k0 = std::max(cell[2] - reach, clampedCell(u[2] - rz, n2));
            const int k1 = std::min(cell[2] + reach, clampedCell(u[2] + rz, n2));
            if (k0 <= k1)
                f(linearCellIndex(Arrayi(i, j, k0), number_of_cells), linearCellIndex(Arrayi(i, j, k1), number_of_cells));
        }
    }
}
} // namespace bodyfit
