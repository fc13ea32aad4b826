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

/** Regions where the wall is thinner than `thickness`, grouped by cells of `group_size`,
 *  thinnest first. */
std::vector<ThinRegion> findThinRegions(const TriangleMeshShape &shape, Real thickness, Real group_size);

/** A warning naming where the thin parts are (at most max_regions of them), or "" if none. */
std::string thinRegionWarning(const std::vector<ThinRegion> &regions, Real dx, std::size_t max_regions = 5);
} // namespace bodyfit
