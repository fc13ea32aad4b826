#include "thin_feature_detection.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace bodyfit
{
std::vector<Real> wallThicknesses(const TriangleMeshShape &shape, Real max_thickness)
{
    const SurfaceMesh &surface = shape.surface();
    const TriangleTree &tree = shape.surfaceTree();
    std::vector<Real> walls(surface.triangles.size(), max_thickness);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, walls.size(), 256),
                      [&](const tbb::blocked_range<std::size_t> &range) {
                          for (std::size_t t = range.begin(); t != range.end(); ++t)
                          {
                              const auto &tri = surface.triangles[t];
                              const Vec3d &a = surface.vertices[tri[0]], &b = surface.vertices[tri[1]],
                                          &c = surface.vertices[tri[2]];
                              const Vec3d normal = (b - a).cross(c - a);
                              if (normal.norm() > 0.0)
                                  walls[t] = tree.rayHitDistance((a + b + c) / 3.0, -normal.normalized(), max_thickness,
                                                                 static_cast<int>(t));
                          }
                      });
    return walls;
}

std::vector<ThinRegion> findThinRegions(const TriangleMeshShape &shape, Real thickness, Real group_size)
{
    return findThinRegions(shape, wallThicknesses(shape, thickness), thickness, group_size);
}

std::vector<ThinRegion> findThinRegions(const TriangleMeshShape &shape, const std::vector<Real> &walls, Real thickness,
                                        Real group_size)
{
    const SurfaceMesh &surface = shape.surface();
    std::map<std::array<long, 3>, ThinRegion> groups; // ordered: the report does not depend on hashing
    for (std::size_t t = 0; t < surface.triangles.size() && t < walls.size(); ++t)
    {
        const Real wall = walls[t];
        if (!(wall < thickness))
            continue;
        const auto &tri = surface.triangles[t];
        const Vec3d &a = surface.vertices[tri[0]], &b = surface.vertices[tri[1]], &c = surface.vertices[tri[2]];
        const Vec3d centroid = (a + b + c) / 3.0;
        const std::array<long, 3> key{std::lround(std::floor(centroid.x() / group_size)),
                                      std::lround(std::floor(centroid.y() / group_size)),
                                      std::lround(std::floor(centroid.z() / group_size))};
        ThinRegion &region = groups[key];
        if (region.triangles == 0 || wall < region.min_thickness)
        {
            region.min_thickness = wall;
            region.thinnest_point = centroid;
        }
        region.box.add(a);
        region.box.add(b);
        region.box.add(c);
        ++region.triangles;
    }
    std::vector<ThinRegion> regions;
    for (auto &entry : groups)
        regions.push_back(entry.second);
    std::stable_sort(regions.begin(), regions.end(),
                     [](const ThinRegion &x, const ThinRegion &y) { return x.min_thickness < y.min_thickness; });
    return regions;
}

std::string thinRegionWarning(const std::vector<ThinRegion> &regions, Real dx, std::size_t max_regions)
{
    if (regions.empty())
        return "";
    std::size_t triangles = 0;
    BoundingBox all;
    for (const auto &region : regions)
    {
        triangles += region.triangles;
        all.add(region.box);
    }
    std::ostringstream out;
    out.precision(4);
    out << "warning: parts thinner than dx = " << dx << " in " << regions.size() << " places (" << triangles
        << " triangles, within " << all.lower.transpose() << " to " << all.upper.transpose()
        << "); particles cannot resolve them. Thinnest:";
    for (std::size_t k = 0; k < std::min(max_regions, regions.size()); ++k)
        out << "\n  " << regions[k].min_thickness << " thick near (" << regions[k].thinnest_point.transpose() << ")";
    return out.str();
}
} // namespace bodyfit
