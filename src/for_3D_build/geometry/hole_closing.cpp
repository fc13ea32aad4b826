#include "hole_closing.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace bodyfit
{
namespace
{
std::uint64_t edgeKey(int a, int b)
{
    const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
    return (hi << 32) | lo;
}

/** The open edges, each as its one triangle runs it (from -> to). */
std::vector<std::pair<int, int>> openEdges(const SurfaceMesh &mesh)
{
    std::vector<std::pair<std::uint64_t, std::pair<int, int>>> keyed;
    keyed.reserve(3 * mesh.triangles.size());
    for (const auto &tri : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            keyed.push_back({edgeKey(tri[k], tri[(k + 1) % 3]), {tri[k], tri[(k + 1) % 3]}});
    std::sort(keyed.begin(), keyed.end(),
              [](const auto &x, const auto &y) { return x.first < y.first; });
    std::vector<std::pair<int, int>> open;
    for (std::size_t k = 0; k < keyed.size();)
    {
        std::size_t end = k + 1;
        while (end < keyed.size() && keyed[end].first == keyed[k].first)
            ++end;
        if (end - k == 1)
            open.push_back(keyed[k].second);
        k = end;
    }
    return open;
}

/** Root of a vertex in a union-find forest, halving paths on the way. */
int rootOf(std::vector<int> &parent, int v)
{
    while (parent[v] != v)
        v = parent[v] = parent[parent[v]];
    return v;
}

/** The bounding-box diagonal of the connected part (triangles sharing vertices) each vertex is in. */
std::vector<Real> partDiagonals(const SurfaceMesh &mesh)
{
    const int n = static_cast<int>(mesh.vertices.size());
    std::vector<int> parent(n);
    for (int v = 0; v < n; ++v)
        parent[v] = v;
    for (const auto &tri : mesh.triangles)
        for (int k = 1; k < 3; ++k)
        {
            const int a = rootOf(parent, tri[0]), b = rootOf(parent, tri[k]);
            if (a != b)
                parent[b] = a;
        }
    std::vector<Vec3d> lower(n, Vec3d::Constant(std::numeric_limits<Real>::max())),
        upper(n, Vec3d::Constant(-std::numeric_limits<Real>::max()));
    for (int v = 0; v < n; ++v)
    {
        const int r = rootOf(parent, v);
        lower[r] = lower[r].cwiseMin(mesh.vertices[v]);
        upper[r] = upper[r].cwiseMax(mesh.vertices[v]);
    }
    std::vector<Real> diagonal(n);
    for (int v = 0; v < n; ++v)
    {
        const int r = rootOf(parent, v);
        diagonal[v] = (upper[r] - lower[r]).norm();
    }
    return diagonal;
}
} // namespace

std::vector<BoundaryLoop> findBoundaryLoops(const SurfaceMesh &mesh)
{
    const std::vector<std::pair<int, int>> open = openEdges(mesh);
    std::unordered_map<int, std::vector<int>> neighbours; // along open edges
    for (const auto &[a, b] : open)
    {
        neighbours[a].push_back(b);
        neighbours[b].push_back(a);
    }
    std::vector<BoundaryLoop> loops;
    std::unordered_map<int, char> visited;
    for (const auto &[start, unused] : open)
    {
        if (visited.count(start))
            continue;
        // Walk the component from start; it is a loop if every vertex on it has two open edges.
        BoundaryLoop loop;
        bool simple = true;
        int previous = -1, at = start;
        while (true)
        {
            visited[at] = 1;
            const std::vector<int> &next = neighbours[at];
            if (next.size() != 2)
                simple = false;
            loop.vertices.push_back(at);
            int step = -1;
            for (int candidate : next)
                if (candidate != previous && (candidate == start || !visited.count(candidate)))
                {
                    step = candidate;
                    break;
                }
            if (step < 0 || step == start)
            {
                simple = simple && step == start && loop.vertices.size() >= 3;
                break;
            }
            previous = at;
            at = step;
        }
        if (!simple)
            continue;
        loop.lower = loop.upper = mesh.vertices[loop.vertices.front()];
        for (std::size_t k = 0; k < loop.vertices.size(); ++k)
        {
            const Vec3d &p = mesh.vertices[loop.vertices[k]];
            loop.perimeter += (mesh.vertices[loop.vertices[(k + 1) % loop.vertices.size()]] - p).norm();
            loop.centre += p;
            loop.lower = loop.lower.cwiseMin(p);
            loop.upper = loop.upper.cwiseMax(p);
        }
        loop.centre /= static_cast<Real>(loop.vertices.size());
        loops.push_back(std::move(loop));
    }
    return loops;
}

namespace
{
/** The loop's vertex farthest from `from`. */
int farthestFrom(const SurfaceMesh &mesh, const BoundaryLoop &loop, int from)
{
    int farthest = from;
    Real largest = -1.0;
    for (int v : loop.vertices)
        if (const Real d = (mesh.vertices[v] - mesh.vertices[from]).squaredNorm(); d > largest)
            largest = d, farthest = v;
    return farthest;
}

/** True when every vertex of the loop lies on the line through its two ends, by the
 *  degenerate-triangle test's measure (|cross| at most 1e-12 of the squared length). On a line
 *  the vertex farthest from any vertex is one end, and the vertex farthest from it the other. */
bool liesOnALine(const SurfaceMesh &mesh, const BoundaryLoop &loop, int &end_a, int &end_b)
{
    end_a = farthestFrom(mesh, loop, loop.vertices.front());
    end_b = farthestFrom(mesh, loop, end_a);
    const Real farthest = (mesh.vertices[end_b] - mesh.vertices[end_a]).squaredNorm();
    if (!(farthest > 0.0))
        return false;
    const Vec3d &a = mesh.vertices[end_a], along = mesh.vertices[end_b] - a;
    for (int v : loop.vertices)
        if (!((mesh.vertices[v] - a).cross(along).norm() <= 1e-12 * farthest))
            return false;
    return true;
}

/** Closes a crack: the loop runs the line's whole length as one open edge a-b of a triangle T on
 *  one side, and through the vertices between on the other; T becomes a fan from its third corner
 *  over those vertices, in order along the edge. False (nothing changed) for a crack of another
 *  shape: vertices between on both sides, or out of order along the line. */
bool closeCrack(SurfaceMesh &mesh, const BoundaryLoop &loop, int end_a, int end_b,
                const std::unordered_map<std::uint64_t, int> &triangle_on_open_edge)
{
    const std::size_t n = loop.vertices.size();
    std::size_t k = 0; // loop edge k -> k + 1 is a-b
    while (k < n && edgeKey(loop.vertices[k], loop.vertices[(k + 1) % n]) != edgeKey(end_a, end_b))
        ++k;
    const auto found = triangle_on_open_edge.find(edgeKey(end_a, end_b));
    if (k == n || found == triangle_on_open_edge.end())
        return false;
    const int t = found->second;
    auto triangle = mesh.triangles[t];
    int corner = 0; // T runs the edge from triangle[corner] to triangle[corner + 1]
    while (corner < 3 && edgeKey(triangle[corner], triangle[(corner + 1) % 3]) != edgeKey(end_a, end_b))
        ++corner;
    if (corner == 3)
        return false;
    const int from = triangle[corner], to = triangle[(corner + 1) % 3], apex = triangle[(corner + 2) % 3];
    // The loop's other way from `from` to `to`: the vertices on the edge, in order.
    std::vector<int> chain;
    const std::size_t start = loop.vertices[k] == from ? k : (k + 1) % n;
    const int step = loop.vertices[k] == from ? -1 : 1; // away from the edge a-b
    for (std::size_t m = 0, at = start; m < n; ++m, at = (at + n + step) % n)
        chain.push_back(loop.vertices[at]);
    if (chain.back() != to)
        return false;
    const Vec3d &origin = mesh.vertices[from], along = mesh.vertices[to] - origin;
    for (std::size_t m = 1; m < chain.size(); ++m)
        if (!((mesh.vertices[chain[m]] - origin).dot(along) > (mesh.vertices[chain[m - 1]] - origin).dot(along)))
            return false;
    mesh.triangles[t] = {chain[0], chain[1], apex};
    for (std::size_t m = 1; m + 1 < chain.size(); ++m)
        mesh.triangles.push_back({chain[m], chain[m + 1], apex});
    return true;
}
} // namespace

HoleClosing closeSmallHoles(SurfaceMesh &mesh, Real relative_perimeter)
{
    HoleClosing closing;
    const std::vector<BoundaryLoop> loops = findBoundaryLoops(mesh);
    if (loops.empty())
        return closing;
    const std::vector<Real> diagonal = partDiagonals(mesh);
    std::unordered_map<std::uint64_t, int> runs_from; // open edge -> the vertex its triangle runs it from
    std::unordered_map<std::uint64_t, Vec3d> normal_beside; // open edge -> unit normal of its triangle
    std::unordered_map<std::uint64_t, int> triangle_on_open_edge;
    for (const auto &[a, b] : openEdges(mesh))
        runs_from[edgeKey(a, b)] = a;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
        {
            const auto &tri = mesh.triangles[t];
            const auto key = edgeKey(tri[k], tri[(k + 1) % 3]);
            if (runs_from.count(key))
            {
                triangle_on_open_edge[key] = static_cast<int>(t);
                const Vec3d &p = mesh.vertices[tri[0]], &q = mesh.vertices[tri[1]], &r = mesh.vertices[tri[2]];
                const Vec3d n = (q - p).cross(r - p);
                normal_beside[key] = n.norm() > 0.0 ? Vec3d(n.normalized()) : Vec3d(Vec3d::Zero());
            }
        }
    for (const BoundaryLoop &loop : loops)
    {
        if (int end_a = -1, end_b = -1; liesOnALine(mesh, loop, end_a, end_b))
        {
            if (closeCrack(mesh, loop, end_a, end_b, triangle_on_open_edge))
                ++closing.cracks_closed;
            else
                closing.holes_left.push_back(loop);
            continue;
        }
        if (!(loop.perimeter <= relative_perimeter * diagonal[loop.vertices.front()]))
        {
            closing.holes_left.push_back(loop);
            continue;
        }
        const std::size_t n = loop.vertices.size();
        // The patch runs each open edge b -> a where the triangle beside it runs a -> b.
        auto against = [&](int u, int v) {
            return runs_from[edgeKey(u, v)] == u ? std::pair<int, int>{v, u} : std::pair<int, int>{u, v};
        };
        if (n == 3)
        {
            const auto [p, q] = against(loop.vertices[0], loop.vertices[1]);
            const int r = loop.vertices[2];
            mesh.triangles.push_back({p, q, r});
        }
        else
        {
            // The patch's outward normal: the rim triangles' normals turned as the patch runs
            // their edges (against them), summed. A rim triangle tilted away from the hole's
            // centre says the surface rises towards it (a bulge), tilted towards it, that it sinks.
            Vec3d patch_normal = Vec3d::Zero();
            for (std::size_t k = 0; k < n; ++k)
                patch_normal += normal_beside[edgeKey(loop.vertices[k], loop.vertices[(k + 1) % n])];
            Vec3d apex = loop.centre;
            if (patch_normal.norm() > 0.0)
            {
                patch_normal.normalize();
                Real rise = 0.0;
                bool consistent = true;
                for (std::size_t k = 0; k < n; ++k)
                {
                    const int a = loop.vertices[k], b = loop.vertices[(k + 1) % n];
                    const Vec3d &beside = normal_beside[edgeKey(a, b)];
                    consistent = consistent && beside.dot(patch_normal) > 0.0;
                    Vec3d out = 0.5 * (mesh.vertices[a] + mesh.vertices[b]) - loop.centre;
                    out -= out.dot(patch_normal) * patch_normal; // in the patch's plane
                    const Real r = out.norm();
                    if (r > 0.0)
                        rise += 0.5 * beside.dot(out / r) * r;
                }
                if (consistent) // neighbours turned every way say nothing about the bend
                    apex += rise / static_cast<Real>(n) * patch_normal;
            }
            const int centre = static_cast<int>(mesh.vertices.size());
            mesh.vertices.push_back(apex);
            for (std::size_t k = 0; k < n; ++k)
            {
                const auto [p, q] = against(loop.vertices[k], loop.vertices[(k + 1) % n]);
                mesh.triangles.push_back({p, q, centre});
            }
        }
        ++closing.holes_closed;
        closing.edges_closed += n;
    }
    return closing;
}
} // namespace bodyfit
