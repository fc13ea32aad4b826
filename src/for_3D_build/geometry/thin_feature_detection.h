// Parts of a body thinner than the particle spacing cannot hold a particle across their
// thickness: they are found from the surface, by how far a ray from each triangle travels inward
// before it leaves the body again, and reported so the user knows where resolution is lost.
#pragma once

#include "triangle_mesh_shape.h"

#include <string>
#include <vector>

namespace bodyfit
{
struct ThinRegion
{
    BoundingBox box;                // around the thin triangles of this region
    Vec3d thinnest_point;           // where the wall is thinnest
    Real min_thickness = 0;
    std::size_t triangles = 0;
};

/** For each triangle of the shape's surface, the wall behind it: how far a ray from its centroid
 *  along its inward normal goes before it leaves the body, or max_thickness where farther (and
 *  for a degenerate triangle). The rays are cast in parallel. */
std::vector<Real> wallThicknesses(const TriangleMeshShape &shape, Real max_thickness);

/** Regions where the wall is thinner than `thickness`, grouped by cells of `group_size`,
 *  thinnest first; `walls` from wallThicknesses with a max_thickness of at least `thickness`
 *  (one set of walls serves every thickness up to it). */
std::vector<ThinRegion> findThinRegions(const TriangleMeshShape &shape, const std::vector<Real> &walls, Real thickness,
                                        Real group_size);
/** The same, casting the rays for this thickness. */
std::vector<ThinRegion> findThinRegions(const TriangleMeshShape &shape, Real thickness, Real group_size);

/** A warning naming where the thin parts are (at most max_regions of them), or "" if none. */
std::string thinRegionWarning(const std::vector<ThinRegion> &regions, Real dx, std::size_t max_regions = 5);
} // namespace bodyfit
