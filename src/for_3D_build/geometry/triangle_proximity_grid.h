// Nearest point on a triangle soup within a search radius: triangles are bucketed in a uniform
// grid and the search grows ring by ring until no closer triangle can remain. Bounding the radius
// keeps queries far from the surface cheap, which is what a narrow-band level set needs. Works on
// open or broken meshes too, since it looks at triangles one by one.
#pragma once

#include "base_data_type.h"
#include "bounding_box.h"
#include "stl_file.h"

#include <vector>

namespace bodyfit
{
/** Closest point to p on triangle (a, b, c), by the Voronoi regions of its vertices and edges. */
Vec3d closestPointOnTriangle(const Vec3d &p, const Vec3d &a, const Vec3d &b, const Vec3d &c);

class TriangleProximityGrid
{
  public:
    explicit TriangleProximityGrid(const SurfaceMesh &mesh);

    /** Distance from p to the nearest triangle, or max_distance if none is nearer. */
    Real distanceWithin(const Vec3d &p, Real max_distance) const;

  private:
    Arrayi cellOf(const Vec3d &p) const;

    const SurfaceMesh &mesh_;
    Vec3d origin_;
    Real cell_size_;
    Arrayi number_of_cells_;
    std::vector<int> cell_start_;
    std::vector<int> cell_triangles_;
};
} // namespace bodyfit
