// The cells within `reach` cells of a cell, visited as rows: along the last axis neighbouring
// cells are consecutive in the linear order, so a row is one contiguous range of a cell-sorted
// array.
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
    const int k0 = std::max(cell[2] - reach, 0), k1 = std::min(cell[2] + reach, number_of_cells[2] - 1);
    for (int i = std::max(cell[0] - reach, 0); i <= std::min(cell[0] + reach, number_of_cells[0] - 1); ++i)
        for (int j = std::max(cell[1] - reach, 0); j <= std::min(cell[1] + reach, number_of_cells[1] - 1); ++j)
            f(linearCellIndex(Arrayi(i, j, k0), number_of_cells), linearCellIndex(Arrayi(i, j, k1), number_of_cells));
}
} // namespace bodyfit
