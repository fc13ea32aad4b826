#include "triangle_proximity_grid.h"
#include "mesh_iterators.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bodyfit
{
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
    if (!(std::abs(denominator) > 0.0)) // degenerate triangle: nearest of its vertices will do
    {
        const Real da = (p - a).squaredNorm(), db = (p - b).squaredNorm(), dc = (p - c).squaredNorm();
        return da <= db && da <= dc ? a : (db <= dc ? b : c);
    }
    const Real v = vb / denominator, w = vc / denominator;
    return a + v * ab + w * ac;
}

TriangleProximityGrid::TriangleProximityGrid(const SurfaceMesh &mesh) : mesh_(mesh)
{
    BoundingBox box;
    for (const Vec3d &v : mesh.vertices)
        box.add(v);
    // Cells about the size of the triangles where the surface is dense, and never more than a
    // few cells per triangle overall.
    const Vec3d extent = box.size().cwiseMax(Vec3d::Constant(1e-12 * std::max(1.0, box.size().maxCoeff())));
    const double target_cells = std::clamp(4.0 * mesh.triangles.size(), 64.0, 8.0e6);
    cell_size_ = std::cbrt(extent.prod() / target_cells);
    cell_size_ = std::max(cell_size_, extent.maxCoeff() / 1024.0);
    origin_ = box.lower - Vec3d::Constant(0.5 * cell_size_);
    for (int d = 0; d < 3; ++d)
        number_of_cells_[d] = static_cast<int>(std::ceil((extent[d] + cell_size_) / cell_size_)) + 1;

    auto cellRange = [&](const std::array<int, 3> &tri, Arrayi &lower, Arrayi &upper) {
        BoundingBox t;
        for (int k = 0; k < 3; ++k)
            t.add(mesh.vertices[tri[k]]);
        lower = cellOf(t.lower);
        upper = cellOf(t.upper) + 1;
    };
    cell_start_.assign(numberOfCells(number_of_cells_) + 1, 0);
    Arrayi lower, upper;
    for (const auto &tri : mesh.triangles)
    {
        cellRange(tri, lower, upper);
        forEachIndexInBox(lower, upper, [&](const Arrayi &c) { ++cell_start_[linearCellIndex(c, number_of_cells_) + 1]; });
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c)
        cell_start_[c] += cell_start_[c - 1];
    cell_triangles_.resize(cell_start_.back());
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int n = 0; n < static_cast<int>(mesh.triangles.size()); ++n)
    {
        cellRange(mesh.triangles[n], lower, upper);
        forEachIndexInBox(lower, upper,
                          [&](const Arrayi &c) { cell_triangles_[fill[linearCellIndex(c, number_of_cells_)]++] = n; });
    }
}

Arrayi TriangleProximityGrid::cellOf(const Vec3d &p) const
{
    Arrayi cell;
    for (int d = 0; d < 3; ++d)
    {
        const Real x = (p[d] - origin_[d]) / cell_size_;
        cell[d] = x <= 0.0 ? 0 : std::min(static_cast<int>(x), number_of_cells_[d] - 1);
    }
    return cell;
}

Real TriangleProximityGrid::distanceWithin(const Vec3d &p, Real max_distance) const
{
    // Every triangle lies within the grid's box, so no search needs to reach beyond it.
    const Vec3d grid_upper = origin_ + number_of_cells_.cast<Real>().matrix() * cell_size_;
    const Real farthest = (p - origin_).cwiseAbs().cwiseMax((p - grid_upper).cwiseAbs()).norm();
    max_distance = std::min(max_distance, farthest);
    Real best_squared = max_distance * max_distance;
    const Arrayi centre = cellOf(p);
    // Rings of cells at Chebyshev distance k; a triangle in ring k+1 is at least k cells away.
    const int max_ring = static_cast<int>(std::ceil(max_distance / cell_size_)) + 1;
    for (int k = 0; k <= max_ring; ++k)
    {
        if (k > 1 && Real(k - 1) * cell_size_ * Real(k - 1) * cell_size_ >= best_squared)
            break;
        const Arrayi lower = (centre - k).max(0), upper = (centre + k + 1).min(number_of_cells_);
        forEachIndexInBox(lower, upper, [&](const Arrayi &c) {
            if ((c - centre).abs().maxCoeff() != k)
                return; // inner rings are done
            const std::size_t cell = linearCellIndex(c, number_of_cells_);
            for (int n = cell_start_[cell]; n < cell_start_[cell + 1]; ++n)
            {
                const auto &tri = mesh_.triangles[cell_triangles_[n]];
                const Vec3d q = closestPointOnTriangle(p, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]],
                                                       mesh_.vertices[tri[2]]);
                best_squared = std::min(best_squared, (p - q).squaredNorm());
            }
        });
    }
    return std::sqrt(best_squared);
}
} // namespace bodyfit
