#include "surface_mesh_file.h"
#include "bodyfit_error.h"

#include <Simbody.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace bodyfit
{
namespace
{
std::string lowerCaseExtension(const std::string &path)
{
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

SurfaceMesh readThroughSimbody(const std::string &path)
{
    if (!std::filesystem::exists(path))
        throw InputError("mesh file '" + path + "' does not exist");
    SimTK::PolygonalMesh polygons;
    try
    {
        polygons.loadFile(path);
    }
    catch (const std::exception &e)
    {
        throw InputError("cannot read mesh file '" + path + "': " + std::string(e.what()));
    }
    SurfaceMesh mesh;
    for (int v = 0; v < polygons.getNumVertices(); ++v)
    {
        const SimTK::Vec3 &p = polygons.getVertexPosition(v);
        mesh.vertices.emplace_back(p[0], p[1], p[2]);
        if (!mesh.vertices.back().allFinite())
            throw InputError("mesh file '" + path + "': vertex " + std::to_string(v + 1) +
                             " has a NaN or infinite coordinate");
    }
    for (int f = 0; f < polygons.getNumFaces(); ++f)
    {
        const int n = polygons.getNumVerticesForFace(f);
        for (int k = 1; k + 1 < n; ++k)
        {
            const std::array<int, 3> tri{polygons.getFaceVertex(f, 0), polygons.getFaceVertex(f, k),
                                         polygons.getFaceVertex(f, k + 1)};
            if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
                ++mesh.dropped_degenerate_triangles;
            else
                mesh.triangles.push_back(tri);
        }
    }
    if (mesh.triangles.empty())
        throw InputError("mesh file '" + path + "' is an empty mesh: it has no triangles");
    return mesh;
}
} // namespace

SurfaceMesh readSurfaceMesh(const std::string &path)
{
    const std::string extension = lowerCaseExtension(path);
    if (extension == ".stl")
        return readStlFile(path);
    if (extension == ".obj" || extension == ".vtp")
        return readThroughSimbody(path);
    throw InputError("mesh file '" + path + "' has an unknown format '" + extension +
                     "': bodyfit reads .stl (ASCII or binary), .obj and .vtp");
}
} // namespace bodyfit
