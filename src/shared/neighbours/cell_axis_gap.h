// Along one axis of a cell-linked list: how far a point lies from a cell, and which cell holds
// it, with the first and last cells holding everything beyond them. Used by each dimension's
// cell neighbourhood to cut its rows to the cells a ball of the cut-off reaches.
#pragma once

#include "base_data_type.h"

#include <algorithm>

namespace bodyfit
{
/** Gap along one axis, in cells, between coordinate u (in cell units from the mesh's origin) and
 *  cell c of n; the first and last cells reach to infinity, as they hold the points beyond. */
inline Real gapToCell(Real u, int c, int n)
{
    const Real below = c > 0 ? Real(c) - u : Real(0), above = c < n - 1 ? u - Real(c + 1) : Real(0);
    return std::max(std::max(below, above), Real(0));
}

/** The cell of coordinate u along an axis of n cells, points beyond going to the end cells. */
inline int clampedCell(Real u, int n) { return u >= 0.0 ? (u < Real(n - 1) ? static_cast<int>(u) : n - 1) : 0; }
} // namespace bodyfit
