#include "triangle_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bodyfit
{
namespace
{
constexpr int triangles_per_leaf = 4;
// A cluster farther than this many radii from the point counts as a dipole.
constexpr Real far_field_ratio = 2.0;

/** Solid angle of triangle (a, b, c) seen from the origin, signed by the triangle's orientation
 *  (Van Oosterom and Strackee). */
Real solidAngle(const Vec3d &a, const Vec3d &b, const Vec3d &c)
{
    const Real la = a.norm(), lb = b.norm(), lc = c.norm();
    const Real numerator = a.dot(b.cross(c));
    const Real denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    return 2.0 * std::atan2(numerator, denominator);
}
}

Vec3d closestPointOnTriangle(const Vec3d &p, const Vec3d &a, const Vec3d &b, const Vec3d &c)
{
    const Vec3d ab = b - a, ac = c - a, ap = p - a;
    const Real d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return a;
    const Vec3d bp = p - b;
    const Real d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3)
        return b;
    const Real vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        return a + (d1 / (d1 - d3)) * ab;
    const Vec3d cp = p - c;
    const Real d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6)
        return c;
    const Real vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        return a + (d2 / (d2 - d6)) * ac;
    const Real va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const Real denominator = va + vb + vc;
    if (!(std::abs(denominator) > 0.0)) // degenerate triangle: the nearest vertex will do
    {
        const Real da = (p - a).squaredNorm(), db = (p - b).squaredNorm(), dc = (p - c).squaredNorm();
        return da <= db && da <= dc ? a : (db <= dc ? b : c);
    }
    return a + (vb / denominator) * ab + (vc / denominator) * ac;
}

TriangleTree::TriangleTree(const SurfaceMesh &mesh) : mesh_(mesh)
{
    const int n = static_cast<int>(mesh.triangles.size());
    triangle_order_.resize(n);
    std::vector<Vec3d> centroids(n);
    for (int t = 0; t < n; ++t)
    {
        triangle_order_[t] = t;
        const auto &tri = mesh.triangles[t];
        centroids[t] = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    }
    nodes_.reserve(2 * (n / triangles_per_leaf + 1));
    if (n > 0)
        build(0, n, centroids);
}

int TriangleTree::build(int begin, int end, std::vector<Vec3d> &centroids)
{
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back(Node());
    Vec3d lower = Vec3d::Constant(std::numeric_limits<Real>::max()), upper = -lower;
    Vec3d centroid_lower = lower, centroid_upper = upper;
    for (int k = begin; k < end; ++k)
    {
        const auto &tri = mesh_.triangles[triangle_order_[k]];
        for (int v = 0; v < 3; ++v)
        {
            lower = lower.cwiseMin(mesh_.vertices[tri[v]]);
            upper = upper.cwiseMax(mesh_.vertices[tri[v]]);
        }
        centroid_lower = centroid_lower.cwiseMin(centroids[triangle_order_[k]]);
        centroid_upper = centroid_upper.cwiseMax(centroids[triangle_order_[k]]);
    }
    nodes_[index].lower = lower;
    nodes_[index].upper = upper;
    Vec3d area_normal = Vec3d::Zero(), weighted_centroid = Vec3d::Zero();
    Real area = 0.0;
    for (int k = begin; k < end; ++k)
    {
        const auto &tri = mesh_.triangles[triangle_order_[k]];
        const Vec3d twice_area_normal =
            (mesh_.vertices[tri[1]] - mesh_.vertices[tri[0]]).cross(mesh_.vertices[tri[2]] - mesh_.vertices[tri[0]]);
        area_normal += 0.5 * twice_area_normal;
        area += 0.5 * twice_area_normal.norm();
        weighted_centroid += 0.5 * twice_area_normal.norm() * centroids[triangle_order_[k]];
    }
    nodes_[index].area_normal = area_normal;
    nodes_[index].centroid = area > 0.0 ? Vec3d(weighted_centroid / area) : Vec3d(0.5 * (lower + upper));
    nodes_[index].radius = (nodes_[index].centroid - lower).cwiseAbs().cwiseMax((nodes_[index].centroid - upper).cwiseAbs()).norm();
    if (end - begin <= triangles_per_leaf)
    {
        nodes_[index].first = begin;
        nodes_[index].count = end - begin;
        return index;
    }
    // Median split along the longest extent of the centroids.
    int axis;
    (centroid_upper - centroid_lower).maxCoeff(&axis);
    const int middle = begin + (end - begin) / 2;
    std::nth_element(triangle_order_.begin() + begin, triangle_order_.begin() + middle, triangle_order_.begin() + end,
                     [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
    const int left = build(begin, middle, centroids);
    const int right = build(middle, end, centroids);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
}

Real TriangleTree::windingNumber(const Vec3d &p) const
{
    return nodes_.empty() ? 0.0 : windingNumber(p, 0) / (4.0 * M_PI);
}

Real TriangleTree::windingNumber(const Vec3d &p, int index) const
{
    const Node &node = nodes_[index];
    const Vec3d to_cluster = node.centroid - p;
    const Real distance = to_cluster.norm();
    if (distance > far_field_ratio * node.radius)
        return node.area_normal.dot(to_cluster) / (distance * distance * distance);
    if (node.count > 0)
    {
        Real angle = 0.0;
        for (int k = node.first; k < node.first + node.count; ++k)
        {
            const auto &tri = mesh_.triangles[triangle_order_[k]];
            angle += solidAngle(mesh_.vertices[tri[0]] - p, mesh_.vertices[tri[1]] - p, mesh_.vertices[tri[2]] - p);
        }
        return angle;
    }
    return windingNumber(p, node.left) + windingNumber(p, node.right);
}

bool TriangleTree::rayMeetsBox(const Vec3d &origin, const Vec3d &inverse_direction, Real max_distance,
                               const Node &node)
{
    Real enter = 0.0, leave = max_distance;
    for (int d = 0; d < 3; ++d)
    {
        if (std::isinf(inverse_direction[d])) // parallel to this slab: inside it or never
        {
            if (origin[d] < node.lower[d] || origin[d] > node.upper[d])
                return false;
            continue;
        }
        Real t0 = (node.lower[d] - origin[d]) * inverse_direction[d];
        Real t1 = (node.upper[d] - origin[d]) * inverse_direction[d];
        if (t0 > t1)
            std::swap(t0, t1);
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
        if (enter > leave)
            return false;
    }
    return true;
}

Real TriangleTree::rayHitDistance(const Vec3d &origin, const Vec3d &direction, Real max_distance, int skip) const
{
    if (nodes_.empty())
        return max_distance;
    const Vec3d inverse_direction = direction.cwiseInverse();
    Real best = max_distance;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0)
    {
        const Node &node = nodes_[stack[--top]];
        if (!rayMeetsBox(origin, inverse_direction, best, node))
            continue;
        if (node.count == 0)
        {
            stack[top++] = node.left;
            stack[top++] = node.right;
            continue;
        }
        for (int k = node.first; k < node.first + node.count; ++k)
        {
            if (triangle_order_[k] == skip)
                continue;
            // Moller-Trumbore: solve origin + t d = a + u (b - a) + v (c - a).
            const auto &tri = mesh_.triangles[triangle_order_[k]];
            const Vec3d &a = mesh_.vertices[tri[0]];
            const Vec3d e1 = mesh_.vertices[tri[1]] - a, e2 = mesh_.vertices[tri[2]] - a;
            const Vec3d p = direction.cross(e2);
            const Real determinant = e1.dot(p);
            if (std::abs(determinant) < 1e-300)
                continue;
            const Vec3d s = origin - a;
            const Real u = s.dot(p) / determinant;
            if (u < 0.0 || u > 1.0)
                continue;
            const Vec3d q = s.cross(e1);
            const Real v = direction.dot(q) / determinant;
            if (v < 0.0 || u + v > 1.0)
                continue;
            const Real t = e2.dot(q) / determinant;
            if (t > 0.0 && t < best)
                best = t;
        }
    }
    return best;
}

Real TriangleTree::squaredDistanceToBox(const Vec3d &p, const Node &node)
{
    const Vec3d gap = (node.lower - p).cwiseMax(p - node.upper).cwiseMax(Vec3d::Zero());
    return gap.squaredNorm();
}

Real TriangleTree::distanceWithin(const Vec3d &p, Real max_distance) const
{
    Vec3d closest;
    return closestPointWithin(p, max_distance, closest);
}

Vec3d TriangleTree::triangleNormal(int triangle) const
{
    const auto &tri = mesh_.triangles[triangle];
    const Vec3d n = (mesh_.vertices[tri[1]] - mesh_.vertices[tri[0]]).cross(mesh_.vertices[tri[2]] - mesh_.vertices[tri[0]]);
    const Real norm = n.norm();
    return norm > 0.0 ? Vec3d(n / norm) : Vec3d(Vec3d::Zero());
}

Real TriangleTree::closestPointWithin(const Vec3d &p, Real max_distance, Vec3d &closest, int *triangle) const
{
    closest = p;
    if (triangle)
        *triangle = -1;
    if (nodes_.empty())
        return max_distance;
    // The root box bounds every triangle, so nothing is farther than its farthest corner.
    const Node &root = nodes_[0];
    max_distance = std::min(max_distance, (p - root.lower).cwiseAbs().cwiseMax((p - root.upper).cwiseAbs()).norm());
    Real best_squared = max_distance * max_distance;

    // Each entry keeps its box's distance, measured when it was pushed, for the test on popping.
    struct Pending
    {
        int node;
        Real squared;
    };
    Pending stack[128];
    int top = 0;
    stack[top++] = {0, squaredDistanceToBox(p, root)};
    while (top > 0)
    {
        const Pending pending = stack[--top];
        if (pending.squared >= best_squared)
            continue;
        const Node &node = nodes_[pending.node];
        if (node.count > 0)
        {
            for (int k = node.first; k < node.first + node.count; ++k)
            {
                const auto &tri = mesh_.triangles[triangle_order_[k]];
                const Vec3d q =
                    closestPointOnTriangle(p, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]]);
                const Real squared = (p - q).squaredNorm();
                if (squared < best_squared)
                {
                    best_squared = squared;
                    closest = q;
                    if (triangle)
                        *triangle = triangle_order_[k];
                }
            }
            continue;
        }
        // Push the farther child first so the nearer one is searched first and tightens the bound.
        const int left = node.left, right = node.right;
        const Real dl = squaredDistanceToBox(p, nodes_[left]), dr = squaredDistanceToBox(p, nodes_[right]);
        if (dl <= dr)
        {
            stack[top++] = {right, dr};
            stack[top++] = {left, dl};
        }
        else
        {
            stack[top++] = {left, dl};
            stack[top++] = {right, dr};
        }
    }
    return std::sqrt(best_squared);
}
} // namespace bodyfit
