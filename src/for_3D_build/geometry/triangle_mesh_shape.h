// A shape bounded by triangle surfaces: a mesh file or one of Simbody's primitive meshes.
// The mesh is repaired first (see surface_mesh_repair.h) and split into solids, each an outer
// shell with its cavities; the body is the union of the solids, so overlapping shells (a hub and
// its blades) and several disjoint parts both work. The inside test of a solid is a winding
// number: along a vertical ray for closed solids, right at sharp edges unlike the nearest face's
// normal, and the generalized winding number where holes leave the surface open. Distances come
// from a bounding-volume tree over the triangles on the surface of the union (Simbody's OBB-tree
// nearest-point query takes about a millisecond per point on an 80 k-triangle sphere, too slow
// for a level set).
#pragma once

#include "shape.h"
#include "surface_mesh_file.h"
#include "surface_mesh_repair.h"
#include "triangle_tree.h"
#include "vertical_ray_containment.h"

#include <memory>
#include <vector>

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

    /** Throws InputError for an empty mesh, NaN/Inf vertices or indices out of range. */
    TriangleMeshShape(const std::string &name, const SurfaceMesh &mesh);
    ~TriangleMeshShape() override;

    bool contains(const Vecd &point) const override;
    Real signedDistance(const Vecd &point) const override;
    Real signedDistanceWithin(const Vecd &point, Real max_distance) const override;
    Real signedDistanceAndNormalWithin(const Vecd &point, Real max_distance, Vecd &normal) const override;
    BoundingBox boundingBox() const override { return box_; }
    /** The boxes of the solids. */
    std::vector<BoundingBox> partBoxes() const override { return part_boxes_; }

    /** The triangles on the surface of the union of the solids, and their tree. */
    const SurfaceMesh &surface() const { return surface_; }
    const TriangleTree &surfaceTree() const { return *distance_tree_; }
    /** What the repair found and did. */
    const MeshRepairReport &repairReport() const { return report_; }
    std::size_t numberOfTriangles() const;
    /** Volume of the body: by the divergence theorem for one solid (with its cavities); for
     *  overlapping solids, the union of their inside intervals along 1024^2 vertical lines. */
    Real enclosedVolume() const;

  private:
    struct Solid;
    std::vector<std::unique_ptr<Solid>> solids_;
    SurfaceMesh surface_; // the triangles on the surface of the union of the solids
    std::unique_ptr<TriangleTree> distance_tree_;
    MeshRepairReport report_;
    BoundingBox box_;
    std::vector<BoundingBox> part_boxes_;
};
} // namespace bodyfit
