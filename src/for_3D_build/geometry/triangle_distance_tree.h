// Nearest distance from a point to a triangle soup, within a search radius, by a bounding-volume
// hierarchy of axis-aligned boxes searched nearest box first. A query looks at the triangles near
// the closest point, not at the empty space between (as a uniform grid would), and a bounded radius
// makes points far from the surface cheap: what a narrow-band level set needs. It takes triangles
// one by one, so open or broken meshes work as well as closed ones.
#pragma once

#include "base_data_type.h"
#include "stl_file.h"

#include <vector>

namespace bodyfit
{
/** Closest point to p on triangle (a, b, c), by the Voronoi regions of its vertices and edges. */
Vec3d closestPointOnTriangle(const Vec3d &p, const Vec3d &a, const Vec3d &b, const Vec3d &c);

class TriangleDistanceTree
{
  public:
    explicit TriangleDistanceTree(const SurfaceMesh &mesh);

    /** Distance from p to the nearest triangle, or max_distance if none is nearer. */
    Real distanceWithin(const Vec3d &p, Real max_distance) const;

  private:
    struct Node
    {
        Vec3d lower, upper;
        int first = 0, count = 0; // leaf: triangles [first, first + count) of the order
        int left = -1, right = -1; // inner node: children
    };
    int build(int begin, int end, std::vector<Vec3d> &centroids);
    static Real squaredDistanceToBox(const Vec3d &p, const Node &node);

    const SurfaceMesh &mesh_;
    std::vector<int> triangle_order_;
    std::vector<Node> nodes_;
};
} // namespace bodyfit
