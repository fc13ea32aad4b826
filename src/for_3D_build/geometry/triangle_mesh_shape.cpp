#include "triangle_mesh_shape.h"
#include "bodyfit_error.h"

#include <Simbody.h>

namespace bodyfit
{
struct TriangleMeshShape::SimbodyMesh
{
    explicit SimbodyMesh(const SimTK::PolygonalMesh &mesh) : triangles(mesh) {}
    SimTK::ContactGeometry::TriangleMesh triangles;
};

namespace
{
SurfaceMesh surfaceMeshFromPolygonalMesh(const SimTK::PolygonalMesh &polygons, const Vec3d &offset)
{
    SurfaceMesh mesh;
    for (int v = 0; v < polygons.getNumVertices(); ++v)
    {
        const SimTK::Vec3 &p = polygons.getVertexPosition(v);
        mesh.vertices.emplace_back(p[0] + offset[0], p[1] + offset[1], p[2] + offset[2]);
    }
    for (int f = 0; f < polygons.getNumFaces(); ++f)
    {
        const int n = polygons.getNumVerticesForFace(f);
        for (int k = 1; k + 1 < n; ++k) // fan-triangulate quads of the primitives
            mesh.triangles.push_back({polygons.getFaceVertex(f, 0), polygons.getFaceVertex(f, k),
                                      polygons.getFaceVertex(f, k + 1)});
    }
    return mesh;
}
} // namespace

TriangleMeshShape::TriangleMeshShape(const std::string &name, SurfaceMesh mesh)
    : Shape(name), mesh_(std::move(mesh)), containment_(mesh_)
{
    if (mesh_.triangles.empty())
        throw InputError("mesh '" + name + "' has no triangles (empty mesh)");
    for (const Vec3d &v : mesh_.vertices)
    {
        if (!v.allFinite())
            throw InputError("mesh '" + name + "' has a NaN or infinite vertex coordinate");
        box_.add(v);
    }
    SimTK::PolygonalMesh polygons;
    for (const Vec3d &v : mesh_.vertices)
        polygons.addVertex(SimTK::Vec3(v[0], v[1], v[2]));
    SimTK::Array_<int> face(3);
    for (const auto &tri : mesh_.triangles)
    {
        face[0] = tri[0], face[1] = tri[1], face[2] = tri[2];
        polygons.addFace(face);
    }
    try
    {
        simbody_mesh_ = std::make_unique<SimbodyMesh>(polygons);
    }
    catch (const std::exception &e)
    {
        // Simbody insists on a closed, manifold surface: every edge shared by exactly two faces.
        throw InputError("mesh '" + name + "' is not a closed surface (" + std::string(e.what()) + ")");
    }
}

TriangleMeshShape::~TriangleMeshShape() = default;

std::shared_ptr<TriangleMeshShape> TriangleMeshShape::fromStlFile(const std::string &path,
                                                                  const Vec3d &translation, Real scale)
{
    if (!(scale > 0.0) || !std::isfinite(scale))
        throw InputError("scale must be a positive finite number, got " + std::to_string(scale));
    if (!translation.allFinite())
        throw InputError("translation must be finite");
    SurfaceMesh mesh = readStlFile(path);
    for (Vec3d &v : mesh.vertices)
        v = scale * v + translation;
    return std::make_shared<TriangleMeshShape>(path, std::move(mesh));
}

std::shared_ptr<TriangleMeshShape> TriangleMeshShape::sphere(const Vec3d &center, Real radius, int resolution)
{
    if (!(radius > 0.0))
        throw InputError("sphere radius must be positive");
    return std::make_shared<TriangleMeshShape>(
        "sphere", surfaceMeshFromPolygonalMesh(SimTK::PolygonalMesh::createSphereMesh(radius, resolution), center));
}

std::shared_ptr<TriangleMeshShape> TriangleMeshShape::brick(const Vec3d &center, const Vec3d &half_size,
                                                            int resolution)
{
    if (!(half_size.array() > 0.0).all())
        throw InputError("brick half sizes must be positive");
    const SimTK::Vec3 half(half_size[0], half_size[1], half_size[2]);
    return std::make_shared<TriangleMeshShape>(
        "brick", surfaceMeshFromPolygonalMesh(SimTK::PolygonalMesh::createBrickMesh(half, resolution), center));
}

std::shared_ptr<TriangleMeshShape> TriangleMeshShape::cylinder(const Vec3d &center, const Vec3d &axis, Real radius,
                                                               Real half_length, int resolution)
{
    if (!(radius > 0.0) || !(half_length > 0.0) || !(axis.norm() > 0.0))
        throw InputError("cylinder needs a positive radius, half length and a non-zero axis");
    const SimTK::UnitVec3 unit_axis(SimTK::Vec3(axis[0], axis[1], axis[2]));
    return std::make_shared<TriangleMeshShape>(
        "cylinder", surfaceMeshFromPolygonalMesh(
                        SimTK::PolygonalMesh::createCylinderMesh(unit_axis, radius, half_length, resolution), center));
}

bool TriangleMeshShape::contains(const Vecd &point) const { return containment_.contains(point); }

Real TriangleMeshShape::signedDistance(const Vecd &point) const
{
    bool inside_by_face = false;
    SimTK::UnitVec3 normal;
    const SimTK::Vec3 nearest =
        simbody_mesh_->triangles.findNearestPoint(SimTK::Vec3(point[0], point[1], point[2]), inside_by_face, normal);
    const Real distance = (point - Vecd(nearest[0], nearest[1], nearest[2])).norm();
    return containment_.contains(point) ? -distance : distance;
}

Real TriangleMeshShape::enclosedVolume() const
{
    Real six_volume = 0.0;
    for (const auto &tri : mesh_.triangles)
        six_volume += mesh_.vertices[tri[0]].dot(mesh_.vertices[tri[1]].cross(mesh_.vertices[tri[2]]));
    return six_volume / 6.0;
}
} // namespace bodyfit
