// The cells within `reach` cells of a cell, visited as rows: along the last axis neighbouring
// cells are consecutive in the linear order, so a row is one contiguous range of a cell-sorted
// array. In 2-D that is 2 reach + 1 rows of up to 2 reach + 1 cells.
#pragma once

#include "base_data_type.h"
#include "mesh_iterators.h"

#include <algorithm>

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
} // namespace bodyfit
