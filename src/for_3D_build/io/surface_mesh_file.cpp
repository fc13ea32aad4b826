#include "surface_mesh_file.h"
#include "bodyfit_error.h"
#include "vtp_file.h"

#include <Simbody.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <filesystem>
#include <system_error>
#include <iterator>
#include <string>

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

/** Simbody's exceptions nest every caller's message ("SimTK Exception thrown at ...: Error
 *  detected by Simbody method ...: ... (Required condition ... was not met.)"); the innermost
 *  "Error detected by" line says what is wrong with the file. */
std::string innermostSimbodyMessage(const std::string &what)
{
    const std::string marker = "Error detected by Simbody method ";
    const auto at = what.rfind(marker);
    if (at == std::string::npos)
    {
        const auto end = what.find('\n');
        return what.substr(0, end);
    }
    std::string message = what.substr(at + marker.size());
    message = message.substr(0, message.find('\n'));
    const auto colon = message.find("(): ");
    if (colon != std::string::npos)
        message = message.substr(colon + 4);
    while (!message.empty() && (message.back() == ' ' || message.back() == '\r'))
        message.pop_back();
    return message;
}

/** The format by the file's first bytes: a binary STL by its size (84 + 50 n bytes, n from the
 *  header), "solid" then "facet" for ASCII STL, "<" for VTK XML; otherwise by the extension. A
 *  binary STL renamed .obj was read as an OBJ with no triangles. */
std::string formatByContent(const std::string &path, const std::string &extension)
{
    std::ifstream in(path, std::ios::binary);
    char head[512] = {};
    in.read(head, sizeof(head));
    const std::size_t got = static_cast<std::size_t>(in.gcount());
    std::error_code error;
    const auto size = std::filesystem::file_size(path, error);
    if (!error && got >= 84 && size >= 84)
    {
        const unsigned char *count_bytes = reinterpret_cast<const unsigned char *>(head + 80);
        const std::uint64_t count = std::uint64_t(count_bytes[0]) | std::uint64_t(count_bytes[1]) << 8 |
                                    std::uint64_t(count_bytes[2]) << 16 | std::uint64_t(count_bytes[3]) << 24;
        if (count > 0 && size == 84 + 50 * count)
            return ".stl";
    }
    const std::string text(head, got);
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos)
    {
        if (text.compare(first, 5, "solid") == 0 && text.find("facet", first) != std::string::npos)
            return ".stl";
        if (text[first] == '<')
            return ".vtp";
    }
    return extension;
}

/** Simbody's OBJ reader quotes a vertex line it cannot parse in a message formatted into a fixed
 *  stack buffer, which a long line overflows (the program aborts); such lines are refused first. */
void requireShortObjVertexLines(const std::string &path)
{
    constexpr std::size_t longest = 256;
    std::ifstream in(path, std::ios::binary);
    std::string line, continuation;
    for (std::size_t number = 1; std::getline(in, line); ++number)
    {
        while (!line.empty() && line.back() == '\\' && std::getline(in, continuation)) // joined as Simbody does
        {
            line.back() = ' ';
            line += continuation;
        }
        const auto first = line.find_first_not_of(" \t\r\v\f");
        const bool vertex = first != std::string::npos && line[first] == 'v' &&
                            (first + 1 == line.size() || std::isspace(static_cast<unsigned char>(line[first + 1])));
        if (vertex && line.size() > longest)
            throw InputError("mesh file '" + path + "', line " + std::to_string(number) + ": a vertex line of " +
                             std::to_string(line.size()) + " characters (at most " + std::to_string(longest) + ")");
    }
}

SurfaceMesh readObjThroughSimbody(const std::string &path)
{
    std::error_code error; // a name too long, a folder not searchable: said, not thrown
    if (!std::filesystem::exists(path, error))
        throw InputError("mesh file '" + path + "' " + (error ? "cannot be looked up: " + error.message() : "does not exist"));
    requireShortObjVertexLines(path);
    SimTK::PolygonalMesh polygons;
    try
    {
        std::ifstream obj(path);
        polygons.loadObjFile(obj);
    }
    catch (const std::exception &e)
    {
        throw InputError("cannot read mesh file '" + path + "': " + innermostSimbodyMessage(e.what()));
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
    const std::string named = lowerCaseExtension(path);
    const std::string extension =
        named == ".stl" || named == ".obj" || named == ".vtp" ? formatByContent(path, named) : named;
    if (extension == ".stl")
        return readStlFile(path);
    if (extension == ".obj")
        return readObjThroughSimbody(path);
    if (extension == ".vtp")
        return readVtpFile(path);
    throw InputError("mesh file '" + path + "' has an unknown format '" + extension +
                     "': bodyfit reads .stl (ASCII or binary), .obj and .vtp");
}
} // namespace bodyfit
