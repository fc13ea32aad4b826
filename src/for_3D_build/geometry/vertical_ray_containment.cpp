#include "vertical_ray_containment.h"

#include <algorithm>
#include <cmath>

namespace bodyfit
{
VerticalRayContainment::VerticalRayContainment(const SurfaceMesh &mesh)
{
    for (const Vec3d &v : mesh.vertices)
        box_.add(v);
    triangles_.reserve(mesh.triangles.size());
    for (const auto &tri : mesh.triangles)
    {
        const Vec3d &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
        const double area2 = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        if (area2 == 0.0)
            continue; // a vertical triangle is never crossed by a vertical ray
        ProjectedTriangle t;
        const Vec3d *v[3] = {&a, &b, &c};
        if (area2 < 0.0)
            std::swap(v[1], v[2]);
        for (int k = 0; k < 3; ++k)
        {
            t.x[k] = v[k]->x();
            t.y[k] = v[k]->y();
        }
        t.facing = area2 > 0.0 ? 1 : -1;
        const Vec3d normal = (*v[1] - *v[0]).cross(*v[2] - *v[0]);
        t.z0 = v[0]->z();
        t.dzdx = -normal.x() / normal.z();
        t.dzdy = -normal.y() / normal.z();
        triangles_.push_back(t);
    }

    // About one triangle per bin on average keeps queries short without wasting memory.
    lower_x_ = box_.lower.x();
    lower_y_ = box_.lower.y();
    const double extent_x = std::max(box_.size().x(), 1e-300);
    const double extent_y = std::max(box_.size().y(), 1e-300);
    const double target_bins = std::max<double>(1.0, static_cast<double>(triangles_.size()));
    bin_size_ = std::sqrt(extent_x * extent_y / target_bins);
    if (!(bin_size_ > 0.0))
        bin_size_ = std::max(extent_x, extent_y);
    bins_x_ = std::clamp(static_cast<int>(std::ceil(extent_x / bin_size_)), 1, 4096);
    bins_y_ = std::clamp(static_cast<int>(std::ceil(extent_y / bin_size_)), 1, 4096);
    bin_size_ = std::max(extent_x / bins_x_, extent_y / bins_y_);

    auto binRange = [&](const ProjectedTriangle &t, int &x0, int &x1, int &y0, int &y1) {
        const double min_x = std::min({t.x[0], t.x[1], t.x[2]}), max_x = std::max({t.x[0], t.x[1], t.x[2]});
        const double min_y = std::min({t.y[0], t.y[1], t.y[2]}), max_y = std::max({t.y[0], t.y[1], t.y[2]});
        x0 = std::clamp(static_cast<int>((min_x - lower_x_) / bin_size_), 0, bins_x_ - 1);
        x1 = std::clamp(static_cast<int>((max_x - lower_x_) / bin_size_), 0, bins_x_ - 1);
        y0 = std::clamp(static_cast<int>((min_y - lower_y_) / bin_size_), 0, bins_y_ - 1);
        y1 = std::clamp(static_cast<int>((max_y - lower_y_) / bin_size_), 0, bins_y_ - 1);
    };
    bin_start_.assign(static_cast<std::size_t>(bins_x_) * bins_y_ + 1, 0);
    for (const auto &t : triangles_)
    {
        int x0, x1, y0, y1;
        binRange(t, x0, x1, y0, y1);
        for (int i = x0; i <= x1; ++i)
            for (int j = y0; j <= y1; ++j)
                ++bin_start_[static_cast<std::size_t>(i) * bins_y_ + j + 1];
    }
    for (std::size_t b = 1; b < bin_start_.size(); ++b)
        bin_start_[b] += bin_start_[b - 1];
    bin_triangles_.resize(bin_start_.back());
    std::vector<int> fill(bin_start_.begin(), bin_start_.end() - 1);
    for (int n = 0; n < static_cast<int>(triangles_.size()); ++n)
    {
        int x0, x1, y0, y1;
        binRange(triangles_[n], x0, x1, y0, y1);
        for (int i = x0; i <= x1; ++i)
            for (int j = y0; j <= y1; ++j)
                bin_triangles_[fill[static_cast<std::size_t>(i) * bins_y_ + j]++] = n;
    }
}

namespace
{
/** Which side of the edge u -> v the point is on, computed from the lexicographically smaller end
 *  so that the two triangles sharing an edge get exactly opposite values, never two rounded ones. */
double sideOfEdge(double ux, double uy, double vx, double vy, double px, double py)
{
    const bool u_first = ux < vx || (ux == vx && uy < vy);
    if (!u_first)
        return -((ux - vx) * (py - vy) - (uy - vy) * (px - vx));
    return (vx - ux) * (py - uy) - (vy - uy) * (px - ux);
}
} // namespace

bool VerticalRayContainment::footprintContains(const ProjectedTriangle &t, double px, double py) const
{
    for (int k = 0; k < 3; ++k)
    {
        const int m = (k + 1) % 3;
        const double side = sideOfEdge(t.x[k], t.y[k], t.x[m], t.y[m], px, py);
        if (side < 0.0)
            return false;
        if (side == 0.0)
        {
            // On the edge: only "left" edges (going down) and "top" edges (going left) own it,
            // so two triangles sharing the edge count the point once between them.
            const double ex = t.x[m] - t.x[k], ey = t.y[m] - t.y[k];
            const bool owns = ey < 0.0 || (ey == 0.0 && ex < 0.0);
            if (!owns)
                return false;
        }
    }
    return true;
}

void VerticalRayContainment::insideIntervals(double x, double y, std::vector<std::pair<double, double>> &intervals) const
{
    if (x < box_.lower.x() || x > box_.upper.x() || y < box_.lower.y() || y > box_.upper.y())
        return;
    const int i = std::clamp(static_cast<int>((x - lower_x_) / bin_size_), 0, bins_x_ - 1);
    const int j = std::clamp(static_cast<int>((y - lower_y_) / bin_size_), 0, bins_y_ - 1);
    const std::size_t bin = static_cast<std::size_t>(i) * bins_y_ + j;
    std::vector<std::pair<double, int>> crossings;
    for (int n = bin_start_[bin]; n < bin_start_[bin + 1]; ++n)
    {
        const ProjectedTriangle &t = triangles_[bin_triangles_[n]];
        if (footprintContains(t, x, y))
            crossings.emplace_back(t.z0 + t.dzdx * (x - t.x[0]) + t.dzdy * (y - t.y[0]), t.facing);
    }
    std::sort(crossings.begin(), crossings.end());
    // From below, the winding number is minus the facings passed so far (all of them lie above).
    int winding = 0;
    double enter = 0.0;
    for (const auto &[z, facing] : crossings)
    {
        const int next = winding - facing;
        if (winding == 0 && next != 0)
            enter = z;
        else if (winding != 0 && next == 0)
            intervals.emplace_back(enter, z);
        winding = next;
    }
}

int VerticalRayContainment::windingNumber(const Vec3d &point) const
{
    if (!box_.contains(point))
        return 0;
    const int i = std::clamp(static_cast<int>((point.x() - lower_x_) / bin_size_), 0, bins_x_ - 1);
    const int j = std::clamp(static_cast<int>((point.y() - lower_y_) / bin_size_), 0, bins_y_ - 1);
    const std::size_t bin = static_cast<std::size_t>(i) * bins_y_ + j;
    int winding = 0;
    for (int n = bin_start_[bin]; n < bin_start_[bin + 1]; ++n)
    {
        const ProjectedTriangle &t = triangles_[bin_triangles_[n]];
        if (!footprintContains(t, point.x(), point.y()))
            continue;
        const double z = t.z0 + t.dzdx * (point.x() - t.x[0]) + t.dzdy * (point.y() - t.y[0]);
        if (z > point.z())
            winding += t.facing;
    }
    return winding;
}
} // namespace bodyfit
