// A shape bounded by a closed triangle surface: an STL file or one of Simbody's primitive meshes.
// Primitive meshes come from Simbody's PolygonalMesh. Distances come from a bounding-volume tree
// searched within a radius (Simbody's OBB-tree nearest-point query takes about a millisecond per
// point on an 80 k-triangle sphere, too slow for a level set); the sign comes from a
// winding-number ray test, which unlike the nearest face's normal is right at sharp edges.
#pragma once

#include "shape.h"
#include "surface_mesh_file.h"
#include "triangle_distance_tree.h"
#include "vertical_ray_containment.h"

#include <memory>

namespace bodyfit
{
class TriangleMeshShape : public Shape
{
  public:
    /** Reads a mesh file (.stl, .obj, .vtp); vertices become scale * v + translation. */
    static std::shared_ptr<TriangleMeshShape> fromFile(const std::string &path,
                                                          const Vec3d &translation = Vec3d::Zero(),
                                                          Real scale = 1.0);
    /** Simbody's primitive meshes; resolution as in SimTK::PolygonalMesh::create*Mesh. */
    static std::shared_ptr<TriangleMeshShape> sphere(const Vec3d &center, Real radius, int resolution = 4);
    static std::shared_ptr<TriangleMeshShape> brick(const Vec3d &center, const Vec3d &half_size, int resolution = 1);
    static std::shared_ptr<TriangleMeshShape> cylinder(const Vec3d &center, const Vec3d &axis, Real radius,
                                                       Real half_length, int resolution = 4);

    TriangleMeshShape(const std::string &name, SurfaceMesh mesh);

    bool contains(const Vecd &point) const override;
    Real signedDistance(const Vecd &point) const override;
    Real signedDistanceWithin(const Vecd &point, Real max_distance) const override;
    BoundingBox boundingBox() const override { return box_; }

    const SurfaceMesh &surfaceMesh() const { return mesh_; }
    /** Enclosed volume from the divergence theorem (winding-weighted). */
    Real enclosedVolume() const;

  private:
    SurfaceMesh mesh_;
    BoundingBox box_;
    VerticalRayContainment containment_;
    TriangleDistanceTree distance_tree_;
};
} // namespace bodyfit
