// A sliced view of a body, like the paper's figures: the particles in a thin slab, coloured by
// their distance to the surface, with the contour where the plane cuts the surface mesh. SVG, so
// it opens in any browser and scales without loss.
#pragma once

#include "sph_body.h"
#include "stl_file.h"

#include <string>

namespace bodyfit
{
struct SlicePlane
{
    int axis = 2;               // the plane's normal: 0 = x, 1 = y, 2 = z
    Real position = 0.0;        // where the plane cuts that axis
    Real half_thickness = 0.5;  // of the slab of particles shown, in units of dx
};

/** Writes the slice as SVG (atomically). Colour: distance -phi to the surface, 0 to 3 dx. */
void writeSliceSvg(const std::string &path, const SPHBody &body, const SurfaceMesh &surface, const SlicePlane &plane);
} // namespace bodyfit
