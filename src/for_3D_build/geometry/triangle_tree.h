// A bounding-volume hierarchy (axis-aligned boxes) over a triangle soup, for two queries:
// - the nearest distance within a search radius, searching the nearest box first: a query looks
//   at the triangles near the closest point, not at the empty space between (as a uniform grid
//   would), and a bounded radius makes points far from the surface cheap;
// - the generalized winding number (solid angle / 4 pi): exact for near triangles, a dipole
//   (area-weighted normal at the centroid) for far clusters, so it stays right, about 1 inside,
//   on surfaces with holes and gaps where a ray count would not.
// - the first triangle hit along a ray, for measuring wall thickness.
// All take triangles one by one, so open or broken meshes work as well as closed ones.
#pragma once

#include "base_data_type.h"
#include "stl_file.h"

#include <vector>

namespace bodyfit
{
/** Closest point to p on triangle (a, b, c), by the Voronoi regions of its vertices and edges. */
Vec3d closestPointOnTriangle(const Vec3d &p, const Vec3d &a, const Vec3d &b, const Vec3d &c);

class TriangleTree
{
  public:
    explicit TriangleTree(const SurfaceMesh &mesh);

    /** Distance from p to the nearest triangle, or max_distance if none is nearer. */
    Real distanceWithin(const Vec3d &p, Real max_distance) const;
    /** The same, and the nearest surface point; `closest` is p itself when nothing is nearer
     *  than max_distance. `triangle`, if given, gets the nearest triangle's index (-1 if none). */
    Real closestPointWithin(const Vec3d &p, Real max_distance, Vec3d &closest, int *triangle = nullptr) const;
    /** Unit normal of a triangle by its vertex order (zero if degenerate). */
    Vec3d triangleNormal(int triangle) const;
    /** Generalized winding number at p: 1 inside an outward closed surface, 0 outside. */
    Real windingNumber(const Vec3d &p) const;
    /** Distance along the ray origin + t direction (direction of unit length) to the first
     *  triangle it crosses other than `skip`, or max_distance if none is crossed before. */
    Real rayHitDistance(const Vec3d &origin, const Vec3d &direction, Real max_distance, int skip = -1) const;

  private:
    struct Node
    {
        Vec3d lower = Vec3d::Zero(), upper = Vec3d::Zero();
        int first = 0, count = 0; // leaf: triangles [first, first + count) of the order
        int left = -1, right = -1; // inner node: children
        Vec3d centroid = Vec3d::Zero();    // area-weighted centroid of the triangles below
        Vec3d area_normal = Vec3d::Zero(); // sum of area times unit normal of the triangles below
        Real radius = 0;           // of the ball around centroid holding the triangles below
    };
    Real windingNumber(const Vec3d &p, int node) const;
    int build(int begin, int end, std::vector<Vec3d> &centroids);
    static Real squaredDistanceToBox(const Vec3d &p, const Node &node);
    static bool rayMeetsBox(const Vec3d &origin, const Vec3d &inverse_direction, Real max_distance, const Node &node);

    const SurfaceMesh &mesh_;
    std::vector<int> triangle_order_;
    std::vector<Node> nodes_;
};
} // namespace bodyfit
