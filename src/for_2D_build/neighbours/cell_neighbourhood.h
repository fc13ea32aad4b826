// The cells within `reach` cells of a cell, visited as rows: along the last axis neighbouring
// cells are consecutive in the linear order, so a row is one contiguous range of a cell-sorted
// array. In 2-D that is 2 reach + 1 rows of up to 2 reach + 1 cells.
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
    const int j0 = std::max(cell[1] - reach, 0), j1 = std::min(cell[1] + reach, number_of_cells[1] - 1);
    for (int i = std::max(cell[0] - reach, 0); i <= std::min(cell[0] + reach, number_of_cells[0] - 1); ++i)
        f(linearCellIndex(Arrayi(i, j0), number_of_cells), linearCellIndex(Arrayi(i, j1), number_of_cells));
}

/** The rows of forEachNeighbourCellRow cut to the cells that a ball of `radius` cells around
 *  the point at u (cell units) reaches: the same cells in the same order, less those that hold
 *  nothing within the radius. */
template <typename Function>
inline void forEachCellRowWithin(const Vecd &u, const Arrayi &cell, const Arrayi &number_of_cells, int reach,
                                 Real radius, const Function &f)
{
    const Real r2 = radius * radius;
    const int n1 = number_of_cells[1];
    for (int i = std::max(cell[0] - reach, 0); i <= std::min(cell[0] + reach, number_of_cells[0] - 1); ++i)
    {
        const Real gx = gapToCell(u[0], i, number_of_cells[0]), rest = r2 - gx * gx;
        if (rest < 0.0)
            continue;
        const Real ry = std::sqrt(rest);
        const int j0 = std::max(cell[1] - reach, clampedCell(u[1] - ry, n1));
        const int j1 = std::min(cell[1] + reach, clampedCell(u[1] + ry, n1));
        if (j0 <= j1)
            f(linearCellIndex(Arrayi(i, j0), number_of_cells), linearCellIndex(Arrayi(i, j1), number_of_cells));
    }
}
} // namespace bodyfit
