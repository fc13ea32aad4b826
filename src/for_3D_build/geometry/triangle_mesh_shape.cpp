#include "triangle_mesh_shape.h"
#include "bodyfit_error.h"

#include <Simbody.h>
#include <limits>

namespace bodyfit
{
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
SurfaceMesh validated(const std::string &name, SurfaceMesh mesh)
{
    if (mesh.triangles.empty())
        throw InputError("mesh '" + name + "' has no triangles (empty mesh)");
    for (const Vec3d &v : mesh.vertices)
        if (!v.allFinite())
            throw InputError("mesh '" + name + "' has a NaN or infinite vertex coordinate");
    const int vertices = static_cast<int>(mesh.vertices.size());
    for (const auto &tri : mesh.triangles)
        for (int k : tri)
            if (k < 0 || k >= vertices)
                throw InputError("mesh '" + name + "' has a triangle with a vertex index out of range");
    return mesh;
}
} // namespace

TriangleMeshShape::TriangleMeshShape(const std::string &name, SurfaceMesh mesh)
    : Shape(name), mesh_(validated(name, std::move(mesh))), containment_(mesh_), distance_tree_(mesh_)
{
    for (const Vec3d &v : mesh_.vertices)
        box_.add(v);
}


std::shared_ptr<TriangleMeshShape> TriangleMeshShape::fromFile(const std::string &path,
                                                                  const Vec3d &translation, Real scale)
{
    if (!(scale > 0.0) || !std::isfinite(scale))
        throw InputError("scale must be a positive finite number, got " + std::to_string(scale));
    if (!translation.allFinite())
        throw InputError("translation must be finite");
    SurfaceMesh mesh = readSurfaceMesh(path);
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
    return signedDistanceWithin(point, std::numeric_limits<Real>::max());
}

Real TriangleMeshShape::signedDistanceWithin(const Vecd &point, Real max_distance) const
{
    const Real distance = distance_tree_.distanceWithin(point, max_distance);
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
