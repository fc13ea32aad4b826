#pragma once

#include "base_data_type.h"
#include <limits>

namespace bodyfit
{
/** Axis-aligned box; starts empty and grows to contain what it is given. */
struct BoundingBox
{
    Vecd lower = Vecd::Constant(std::numeric_limits<Real>::max());
    Vecd upper = Vecd::Constant(-std::numeric_limits<Real>::max());

    BoundingBox() = default;
    BoundingBox(const Vecd &lo, const Vecd &up) : lower(lo), upper(up) {}

    bool isEmpty() const { return (upper.array() < lower.array()).any(); }
    void add(const Vecd &p)
    {
        lower = lower.cwiseMin(p);
        upper = upper.cwiseMax(p);
    }
    void add(const BoundingBox &b)
    {
        lower = lower.cwiseMin(b.lower);
        upper = upper.cwiseMax(b.upper);
    }
    Vecd size() const { return upper - lower; }
    BoundingBox expanded(Real margin) const
    {
        return BoundingBox(lower.array() - margin, upper.array() + margin);
    }
    bool contains(const Vecd &p) const
    {
        return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
    }
    bool contains(const BoundingBox &b) const { return contains(b.lower) && contains(b.upper); }
};
} // namespace bodyfit
