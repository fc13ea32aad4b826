#include "surface_mesh_repair.h"
#include "vertex_welding.h"
#include "vertical_ray_containment.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <queue>
#include <sstream>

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
    std::vector<int> renumber(mesh.vertices.size(), -1);
    for (int t : triangles)
    {
        Triangle tri = mesh.triangles[t];
        for (int &v : tri)
        {
            if (renumber[v] < 0)
            {
                renumber[v] = static_cast<int>(part.vertices.size());
                part.vertices.push_back(mesh.vertices[v]);
            }
            v = renumber[v];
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
    add(welded_vertices, "vertices welded to a vertex within rounding of them (1e-9 of the mesh's size)");
    if (closed_holes > 0)
        lines.push_back(std::to_string(closed_holes) + " small holes closed (" + std::to_string(closed_hole_edges) +
                        " open edges patched)");
    add(degenerate_triangles, "degenerate triangles removed");
    add(closed_cracks, "cracks closed (T-junctions: a triangle split at the vertices lying on its edge)");
    add(duplicate_triangles, "duplicate triangles removed");
    add(reoriented_triangles, "triangles turned over (against their neighbours, or a shell inside out)");
    if (open_edges > 0)
        lines.push_back(openSurfaceDescription() +
                        ": inside/outside decided by the generalized winding number, the result is degraded there");
    add(non_manifold_edges, "edges shared by more than two triangles");
    return lines;
}

std::string MeshRepairReport::openSurfaceDescription() const
{
    if (open_edges == 0)
        return std::string();
    std::ostringstream text;
    text.precision(4);
    text << open_edges << " open edges (holes or gaps)";
    if (!open_holes.empty())
    {
        text << ", holes around";
        const std::size_t shown = std::min<std::size_t>(open_holes.size(), 4);
        for (std::size_t h = 0; h < shown; ++h)
        {
            const Vec3d &c = open_holes[h].centre;
            text << (h ? "; " : " ") << "(" << c.x() << ", " << c.y() << ", " << c.z() << ") of "
                 << open_holes[h].vertices.size() << " edges";
        }
        if (open_holes.size() > shown)
            text << " and " << open_holes.size() - shown << " more";
    }
    return text.str();
}

namespace
{
/** Removes the triangles with repeated corners or an area negligible against their edges;
 *  returns how many. */
std::size_t dropDegenerateTriangles(SurfaceMesh &mesh)
{
    std::size_t kept = 0;
    for (const Triangle &tri : mesh.triangles)
    {
        const Vec3d &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
        const Real longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || !((b - a).cross(c - a).norm() > 1e-12 * longest))
            continue;
        mesh.triangles[kept++] = tri;
    }
    const std::size_t dropped = mesh.triangles.size() - kept;
    mesh.triangles.resize(kept);
    return dropped;
}
} // namespace

std::vector<MeshSolid> repairSurfaceMesh(const SurfaceMesh &given, MeshRepairReport &report)
{
    report = MeshRepairReport();
    SurfaceMesh input = given;
    report.welded_vertices = weldNearbyVertices(input);
    // Degenerate triangles go before holes are looked for: a zero-area sliver removed leaves a
    // crack, which hole closing then closes by splitting the triangle beside it.
    report.degenerate_triangles = input.dropped_degenerate_triangles + dropDegenerateTriangles(input);
    {
        const HoleClosing closing = closeSmallHoles(input);
        report.closed_holes = closing.holes_closed;
        report.closed_cracks = closing.cracks_closed;
        report.closed_hole_edges = closing.edges_closed;
        report.open_holes = closing.holes_left;
        // Largest first: the user looks there.
        std::sort(report.open_holes.begin(), report.open_holes.end(),
                  [](const BoundaryLoop &a, const BoundaryLoop &b) { return a.perimeter > b.perimeter; });
    }
    SurfaceMesh mesh;
    mesh.vertices = input.vertices;

    std::vector<std::pair<Triangle, int>> corners; // sorted corners, triangle: duplicates sort together
    for (const Triangle &tri : input.triangles)
    {
        Triangle key = tri;
        std::sort(key.begin(), key.end());
        corners.emplace_back(key, static_cast<int>(corners.size()));
        mesh.triangles.push_back(tri);
    }
    std::sort(corners.begin(), corners.end());
    std::vector<char> duplicate(mesh.triangles.size(), 0);
    for (std::size_t k = 1; k < corners.size(); ++k)
        if (corners[k].first == corners[k - 1].first)
            duplicate[corners[k].second] = 1; // keeps the first read of each
    std::size_t kept = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (!duplicate[t])
            mesh.triangles[kept++] = mesh.triangles[t];
    report.duplicate_triangles = mesh.triangles.size() - kept;
    mesh.triangles.resize(kept);
    const std::vector<Triangle> as_read = mesh.triangles;

    // Edges and the triangles on them, by sorting (key, triangle) pairs: edge e of triangle t is
    // triangle_edges[t][k], and its triangles are edge_triangles[edge_start[e] .. edge_start[e+1]).
    const int n = static_cast<int>(mesh.triangles.size());
    std::vector<std::pair<std::uint64_t, int>> keyed(3 * static_cast<std::size_t>(n));
    for (int t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k)
            keyed[3 * t + k] = {edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]), 3 * t + k};
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::array<int, 3>> triangle_edges(n);
    std::vector<int> edge_start, edge_triangles(keyed.size());
    for (std::size_t k = 0; k < keyed.size(); ++k)
    {
        if (k == 0 || keyed[k].first != keyed[k - 1].first)
            edge_start.push_back(static_cast<int>(k));
        triangle_edges[keyed[k].second / 3][keyed[k].second % 3] = static_cast<int>(edge_start.size()) - 1;
        edge_triangles[k] = keyed[k].second / 3;
    }
    edge_start.push_back(static_cast<int>(keyed.size()));
    auto trianglesOnEdge = [&](int e) { return edge_start[e + 1] - edge_start[e]; };
    for (std::size_t e = 0; e + 1 < edge_start.size(); ++e)
    {
        report.open_edges += trianglesOnEdge(static_cast<int>(e)) == 1;
        report.non_manifold_edges += trianglesOnEdge(static_cast<int>(e)) > 2;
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
                const int e = triangle_edges[t][k];
                if (trianglesOnEdge(e) != 2)
                    continue; // across an open or non-manifold edge orientation is not defined
                const int first = edge_triangles[edge_start[e]], second = edge_triangles[edge_start[e] + 1];
                const int u = first == t ? second : first;
                if (shell_of[u] >= 0)
                    continue;
                if (runsForward(mesh.triangles[u], a, b)) // neighbours must run an edge both ways
                {
                    std::swap(mesh.triangles[u][1], mesh.triangles[u][2]);
                    std::swap(triangle_edges[u][0], triangle_edges[u][2]); // edge k runs from corner k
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
                if (trianglesOnEdge(triangle_edges[t][k]) != 2)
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
