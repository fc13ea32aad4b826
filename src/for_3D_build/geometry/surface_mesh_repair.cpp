#include "surface_mesh_repair.h"
#include "vertical_ray_containment.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <queue>

namespace bodyfit
{
namespace
{
using Triangle = std::array<int, 3>;

std::uint64_t edgeKey(int a, int b)
{
    const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
    return (hi << 32) | lo;
}

/** Whether triangle t runs along edge a -> b (rather than b -> a). */
bool runsForward(const Triangle &t, int a, int b)
{
    for (int k = 0; k < 3; ++k)
        if (t[k] == a && t[(k + 1) % 3] == b)
            return true;
    return false;
}

Real signedVolume(const SurfaceMesh &mesh, const std::vector<int> &triangles)
{
    // Relative to the first vertex, so the sum does not lose digits far from the origin.
    const Vec3d origin = mesh.vertices[mesh.triangles[triangles.front()][0]];
    Real six_volume = 0.0;
    for (int t : triangles)
    {
        const Triangle &tri = mesh.triangles[t];
        six_volume += (mesh.vertices[tri[0]] - origin).dot((mesh.vertices[tri[1]] - origin).cross(mesh.vertices[tri[2]] - origin));
    }
    return six_volume / 6.0;
}

SurfaceMesh subMesh(const SurfaceMesh &mesh, const std::vector<int> &triangles)
{
    SurfaceMesh part;
    std::map<int, int> renumber;
    for (int t : triangles)
    {
        Triangle tri = mesh.triangles[t];
        for (int &v : tri)
        {
            auto [it, inserted] = renumber.emplace(v, static_cast<int>(part.vertices.size()));
            if (inserted)
                part.vertices.push_back(mesh.vertices[v]);
            v = it->second;
        }
        part.triangles.push_back(tri);
    }
    return part;
}
} // namespace

std::vector<std::string> MeshRepairReport::warnings() const
{
    std::vector<std::string> lines;
    auto add = [&](std::size_t count, const std::string &what) {
        if (count > 0)
            lines.push_back(std::to_string(count) + " " + what);
    };
    add(degenerate_triangles, "degenerate triangles removed");
    add(duplicate_triangles, "duplicate triangles removed");
    add(reoriented_triangles, "triangles turned over (against their neighbours, or a shell inside out)");
    add(open_edges, "open edges (holes or gaps): inside/outside decided by the generalized winding number");
    add(non_manifold_edges, "edges shared by more than two triangles");
    return lines;
}

std::vector<MeshSolid> repairSurfaceMesh(const SurfaceMesh &input, MeshRepairReport &report)
{
    report = MeshRepairReport();
    report.degenerate_triangles = input.dropped_degenerate_triangles;
    SurfaceMesh mesh;
    mesh.vertices = input.vertices;

    // Degenerate triangles: repeated corners or an area negligible against their edges.
    std::map<Triangle, int> seen; // sorted corners -> first triangle
    for (const Triangle &tri : input.triangles)
    {
        const Vec3d &a = input.vertices[tri[0]], &b = input.vertices[tri[1]], &c = input.vertices[tri[2]];
        const Real longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || !((b - a).cross(c - a).norm() > 1e-12 * longest))
        {
            ++report.degenerate_triangles;
            continue;
        }
        Triangle key = tri;
        std::sort(key.begin(), key.end());
        if (!seen.emplace(key, static_cast<int>(mesh.triangles.size())).second)
        {
            ++report.duplicate_triangles;
            continue;
        }
        mesh.triangles.push_back(tri);
    }
    const std::vector<Triangle> as_read = mesh.triangles;

    // Edges and the triangles on them.
    const int n = static_cast<int>(mesh.triangles.size());
    std::map<std::uint64_t, std::vector<int>> edge_triangles;
    for (int t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k)
            edge_triangles[edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])].push_back(t);
    for (const auto &[key, triangles] : edge_triangles)
    {
        report.open_edges += triangles.size() == 1;
        report.non_manifold_edges += triangles.size() > 2;
    }

    // Shells: triangles connected across manifold edges, oriented like the first of them.
    std::vector<int> shell_of(n, -1);
    std::vector<std::vector<int>> shells;
    for (int seed = 0; seed < n; ++seed)
    {
        if (shell_of[seed] >= 0)
            continue;
        const int shell = static_cast<int>(shells.size());
        shells.emplace_back();
        std::queue<int> queue;
        queue.push(seed);
        shell_of[seed] = shell;
        while (!queue.empty())
        {
            const int t = queue.front();
            queue.pop();
            shells[shell].push_back(t);
            for (int k = 0; k < 3; ++k)
            {
                const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
                const auto &neighbours = edge_triangles[edgeKey(a, b)];
                if (neighbours.size() != 2)
                    continue; // across an open or non-manifold edge orientation is not defined
                const int u = neighbours[0] == t ? neighbours[1] : neighbours[0];
                if (shell_of[u] >= 0)
                    continue;
                if (runsForward(mesh.triangles[u], a, b)) // neighbours must run an edge both ways
                {
                    std::swap(mesh.triangles[u][1], mesh.triangles[u][2]);
                }
                shell_of[u] = shell;
                queue.push(u);
            }
        }
    }
    report.shells = shells.size();

    // Outward first, then cavities inward: a shell all of whose sampled vertices lie inside
    // another closed shell is nested in it (odd depth: a cavity); partly inside is an overlap.
    std::vector<SurfaceMesh> shell_meshes;
    for (auto &shell : shells)
    {
        if (signedVolume(mesh, shell) < 0.0)
            for (int t : shell)
                std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
        shell_meshes.push_back(subMesh(mesh, shell));
    }
    const std::size_t shell_count = shells.size();
    std::vector<int> parent(shell_count, -1), depth(shell_count, 0);
    std::vector<char> closed(shell_count, 1);
    for (std::size_t s = 0; s < shell_count; ++s)
        for (int t : shells[s])
            for (int k = 0; k < 3; ++k)
                if (edge_triangles[edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])].size() != 2)
                    closed[s] = 0;
    if (shell_count > 1 && shell_count <= 256)
    {
        std::vector<VerticalRayContainment> containment;
        containment.reserve(shell_count);
        for (const auto &m : shell_meshes)
            containment.emplace_back(m);
        std::vector<Real> volume(shell_count);
        for (std::size_t s = 0; s < shell_count; ++s)
            volume[s] = std::abs(signedVolume(mesh, shells[s]));
        for (std::size_t s = 0; s < shell_count; ++s)
        {
            const auto &vertices = shell_meshes[s].vertices;
            const std::size_t stride = std::max<std::size_t>(1, vertices.size() / 64);
            for (std::size_t o = 0; o < shell_count; ++o)
            {
                if (o == s || !closed[o] || volume[o] <= volume[s])
                    continue;
                bool all_inside = true;
                for (std::size_t v = 0; v < vertices.size() && all_inside; v += stride)
                    all_inside = containment[o].contains(vertices[v]);
                // The innermost (smallest) enclosing shell is the parent.
                if (all_inside && (parent[s] < 0 || volume[o] < volume[parent[s]]))
                    parent[s] = static_cast<int>(o);
            }
        }
        for (std::size_t s = 0; s < shell_count; ++s)
            for (int p = parent[s]; p >= 0; p = parent[p])
                ++depth[s];
    }

    // Count what ends up facing otherwise than it was read (cavities end up facing inward).
    for (std::size_t s = 0; s < shell_count; ++s)
    {
        std::size_t turned = 0;
        for (int t : shells[s])
            turned += !runsForward(as_read[t], mesh.triangles[t][0], mesh.triangles[t][1]);
        report.reoriented_triangles += depth[s] % 2 ? shells[s].size() - turned : turned;
    }

    // A cavity (odd depth) faces inward and joins the solid of its parent.
    std::vector<MeshSolid> solids;
    std::vector<int> solid_of(shell_count, -1);
    for (std::size_t s = 0; s < shell_count; ++s)
        if (depth[s] % 2 == 0)
        {
            solid_of[s] = static_cast<int>(solids.size());
            solids.push_back(MeshSolid{shell_meshes[s], closed[s] != 0});
        }
    for (std::size_t s = 0; s < shell_count; ++s)
    {
        if (depth[s] % 2 == 0)
            continue;
        ++report.cavities;
        SurfaceMesh cavity = shell_meshes[s];
        for (auto &tri : cavity.triangles)
            std::swap(tri[1], tri[2]);
        MeshSolid &solid = solids[solid_of[parent[s]]];
        const int offset = static_cast<int>(solid.mesh.vertices.size());
        solid.mesh.vertices.insert(solid.mesh.vertices.end(), cavity.vertices.begin(), cavity.vertices.end());
        for (auto tri : cavity.triangles)
            solid.mesh.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
        solid.closed = solid.closed && closed[s];
    }
    return solids;
}
} // namespace bodyfit
