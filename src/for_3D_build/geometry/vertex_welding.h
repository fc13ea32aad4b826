// Welding vertices that are the same point to within rounding: exporters that write each
// triangle's corners on their own (STL) or round shared vertices differently per face leave copies
// a few units of the last digit apart, and a mesh read with them apart is all open edges.
#pragma once

#include "stl_file.h"

namespace bodyfit
{
/** Welding distance relative to the mesh's bounding-box diagonal. Copies of one vertex written by
 *  a double-precision exporter differ by ~1e-16..1e-12 of the size, and by up to ~5e-9 of it when
 *  it rounds them to 9 significant digits; no edge a particle generator can resolve is shorter
 *  than ~1e-6 of it (a million particles across), so 1e-8 separates the two by two orders of
 *  magnitude either way. Single-precision STL cannot hold a distance that small unless its copies
 *  are bit-identical (welded before this anyway). */
constexpr Real relative_welding_distance = 1.0e-8;
/** And at most this fraction of the median edge length: parts far apart make the diagonal large
 *  against their own edges. */
constexpr Real relative_welding_distance_to_edge = 1.0e-6;

/** Merges vertices closer than relative_distance times the bounding-box diagonal (and at most
 *  relative_welding_distance_to_edge times the median edge) into the first of them read, renumbers the triangles, and drops (and counts in
 *  dropped_degenerate_triangles) those left with a repeated corner. Vertices no triangle uses are
 *  kept. Returns the number of vertices merged into others. */
std::size_t weldNearbyVertices(SurfaceMesh &mesh, Real relative_distance = relative_welding_distance);
} // namespace bodyfit
