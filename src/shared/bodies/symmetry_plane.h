// A plane of symmetry of a set-up (a tank, its bodies and the flow they make): the case keeps the
// half on one side and sees the other half as the mirror image of the kept one. Solids, which do
// not move relative to the plane's two sides (walls) or move in it (a flap turning about an axis
// normal to it), are made symmetric once: their particles beyond the plane become the images of
// those in front of it. The fluid's image changes every step: FluidMirror keeps it.
#pragma once

#include "sph_body.h"

namespace bodyfit
{
struct SymmetryPlane
{
    int axis = 0;   // the plane is x_axis = at
    Real at = 0.0;
    Real side = 1.0; // +1: the half kept is x_axis >= at; -1: x_axis <= at

    /** Throws InputError for an axis out of range, a non-finite position or a side other than +-1. */
    void check() const;
    /** How far in front of the plane a point lies (negative beyond it). */
    Real distance(const Vecd &point) const { return side * (point[axis] - at); }
    Vecd mirrorPoint(Vecd point) const
    {
        point[axis] = 2.0 * at - point[axis];
        return point;
    }
    Vecd mirrorVector(Vecd vector) const
    {
        vector[axis] = -vector[axis];
        return vector;
    }
    /** M A M for the reflection M: a tensor's image. */
    Matd mirrorTensor(Matd tensor) const
    {
        tensor.row(axis) *= -1.0;
        tensor.col(axis) *= -1.0;
        return tensor;
    }
    /** "z = 2.29" */
    std::string text() const;
};

/** Replaces the body's particles beyond the plane by the mirror images of its particles within
 *  `reach` in front of it (every variable copied, every vector and tensor variable mirrored, positions
 *  about the plane), so that the body is symmetric about it out to `reach`. Throws InputError
 *  when the body has no particle within reach in front of the plane. */
void mirrorSolidAcross(SPHBody &solid, const SymmetryPlane &plane, Real reach);
} // namespace bodyfit
