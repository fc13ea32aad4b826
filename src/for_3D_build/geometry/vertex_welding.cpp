#include "vertex_welding.h"
#include "bounding_box.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace bodyfit
{
namespace
{
struct CellKey
{
    std::int64_t index[3];
    bool operator==(const CellKey &other) const
    {
        return index[0] == other.index[0] && index[1] == other.index[1] && index[2] == other.index[2];
    }
};

struct CellKeyHash
{
    static std::uint64_t mix(std::uint64_t x) // splitmix64 finaliser
    {
        x ^= x >> 30;
        x *= 0xbf58476d1ce4e5b9ull;
        x ^= x >> 27;
        x *= 0x94d049bb133111ebull;
        return x ^ (x >> 31);
    }
    std::size_t operator()(const CellKey &key) const
    {
        return static_cast<std::size_t>(mix(mix(mix(std::uint64_t(key.index[0])) ^ std::uint64_t(key.index[1])) ^
                                            std::uint64_t(key.index[2])));
    }
};
} // namespace

std::size_t weldNearbyVertices(SurfaceMesh &mesh, Real relative_distance)
{
    if (mesh.vertices.size() < 2 || !(relative_distance > 0.0))
        return 0;
    BoundingBox box;
    for (const Vec3d &v : mesh.vertices)
        box.add(v);
    // Relative to the size, but never more than a millionth of the typical edge: in a mesh of small
    // parts far apart the diagonal is no measure of the parts' detail.
    std::vector<Real> edges;
    edges.reserve(3 * mesh.triangles.size());
    const int count = static_cast<int>(mesh.vertices.size());
    for (const auto &tri : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            if (tri[k] >= 0 && tri[k] < count && tri[(k + 1) % 3] >= 0 && tri[(k + 1) % 3] < count)
                edges.push_back((mesh.vertices[tri[k]] - mesh.vertices[tri[(k + 1) % 3]]).norm());
    Real distance = relative_distance * (box.upper - box.lower).norm();
    if (!edges.empty())
    {
        std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
        distance = std::min(distance, relative_welding_distance_to_edge * edges[edges.size() / 2]);
    }
    if (!(distance > 0.0) || !std::isfinite(distance))
        return 0; // all vertices in one point (nothing to weld apart from bit-identical ones) or non-finite

    // Cells of the welding distance: a vertex's partners lie in its own cell or the 26 around it.
    // Each cell lists the vertices kept (representatives) in it, chained through next_in_cell.
    std::unordered_map<CellKey, int, CellKeyHash> first_in_cell;
    first_in_cell.reserve(mesh.vertices.size());
    std::vector<int> next_in_cell(mesh.vertices.size(), -1), weld_to(mesh.vertices.size(), -1);
    const Real squared = distance * distance;
    std::size_t merged = 0;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    {
        const Vec3d &p = mesh.vertices[v];
        CellKey home;
        for (int d = 0; d < 3; ++d)
            home.index[d] = static_cast<std::int64_t>(std::floor((p[d] - box.lower[d]) / distance));
        int partner = -1;
        for (int dx = -1; dx <= 1 && partner < 0; ++dx)
            for (int dy = -1; dy <= 1 && partner < 0; ++dy)
                for (int dz = -1; dz <= 1 && partner < 0; ++dz)
                {
                    const CellKey key{{home.index[0] + dx, home.index[1] + dy, home.index[2] + dz}};
                    const auto found = first_in_cell.find(key);
                    if (found == first_in_cell.end())
                        continue;
                    for (int r = found->second; r >= 0 && partner < 0; r = next_in_cell[r])
                        if ((mesh.vertices[r] - p).squaredNorm() <= squared)
                            partner = r;
                }
        if (partner >= 0)
        {
            weld_to[v] = partner;
            ++merged;
            continue;
        }
        weld_to[v] = static_cast<int>(v);
        const auto [entry, inserted] = first_in_cell.try_emplace(home, static_cast<int>(v));
        if (!inserted)
        {
            next_in_cell[v] = entry->second;
            entry->second = static_cast<int>(v);
        }
    }
    if (merged == 0)
        return 0;

    // Renumber: kept vertices in their order, triangles onto them.
    std::vector<int> new_index(mesh.vertices.size(), -1);
    std::vector<Vec3d> kept;
    kept.reserve(mesh.vertices.size() - merged);
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        if (weld_to[v] == static_cast<int>(v))
        {
            new_index[v] = static_cast<int>(kept.size());
            kept.push_back(mesh.vertices[v]);
        }
    std::size_t kept_triangles = 0;
    for (const auto &tri : mesh.triangles)
    {
        std::array<int, 3> renumbered;
        for (int k = 0; k < 3; ++k)
        {
            const int v = tri[k];
            renumbered[k] = v >= 0 && static_cast<std::size_t>(v) < weld_to.size() ? new_index[weld_to[v]] : v;
        }
        if (renumbered[0] == renumbered[1] || renumbered[1] == renumbered[2] || renumbered[2] == renumbered[0])
        {
            ++mesh.dropped_degenerate_triangles;
            continue;
        }
        mesh.triangles[kept_triangles++] = renumbered;
    }
    mesh.triangles.resize(kept_triangles);
    mesh.vertices = std::move(kept);
    return merged;
}
} // namespace bodyfit
