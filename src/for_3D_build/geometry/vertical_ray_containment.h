// Inside/outside test for a triangle surface by the winding number along a vertical ray: the
// signed count of surface crossings above the point (+1 where the surface faces up). Triangles
// are binned by their footprint in x-y, so a query looks only at the triangles over its column.
// Edges and vertices hit by the ray are counted once through a top-left tie-break rule, which
// keeps the answer right for lattice points that line up with mesh edges.
#pragma once

#include "base_data_type.h"
#include "bounding_box.h"
#include "stl_file.h"

#include <vector>

namespace bodyfit
{
class VerticalRayContainment
{
  public:
    explicit VerticalRayContainment(const SurfaceMesh &mesh);

    /** Winding number of the surface around the point: 0 outside, 1 inside a closed,
     *  outward-oriented shell, 2 where two such shells overlap. */
    int windingNumber(const Vec3d &point) const;
    bool contains(const Vec3d &point) const { return windingNumber(point) != 0; }

    /** The intervals [z_in, z_out] of the vertical line through (x, y) inside the surface
     *  (winding number not 0), appended to `intervals` in increasing z. */
    void insideIntervals(double x, double y, std::vector<std::pair<double, double>> &intervals) const;

  private:
    /** A triangle projected onto x-y, counter-clockwise, with the plane to find z on it. */
    struct ProjectedTriangle
    {
        double x[3], y[3];
        double z0, dzdx, dzdy; // z = z0 + dzdx (x - x[0]) + dzdy (y - y[0])
        int facing;            // +1 when the triangle's normal points up, -1 down
    };
    bool footprintContains(const ProjectedTriangle &t, double px, double py) const;

    std::vector<ProjectedTriangle> triangles_;
    double lower_x_ = 0, lower_y_ = 0, bin_size_ = 1;
    double upper_z_ = 0;
    int bins_x_ = 1, bins_y_ = 1;
    BoundingBox box_;
    std::vector<int> bin_start_;
    std::vector<int> bin_triangles_;
};
} // namespace bodyfit
