#include "triangle_mesh_shape.h"
#include "bodyfit_error.h"

#include <Simbody.h>
#include <tbb/parallel_for.h>
#include <algorithm>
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
const SurfaceMesh &validated(const std::string &name, const SurfaceMesh &mesh)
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

namespace
{
BoundingBox boxOf(const SurfaceMesh &mesh)
{
    BoundingBox box;
    for (const Vec3d &v : mesh.vertices)
        box.add(v);
    return box;
}

bool overlap(const BoundingBox &a, const BoundingBox &b)
{
    return (a.lower.array() <= b.upper.array()).all() && (b.lower.array() <= a.upper.array()).all();
}

/** Solids whose boxes do not touch cannot overlap, and one surface made of them answers distance
 *  and inside queries exactly: merge them, so a body of many parts costs few queries. */
std::vector<MeshSolid> mergeSeparateSolids(std::vector<MeshSolid> solids)
{
    std::vector<MeshSolid> groups;
    std::vector<std::vector<BoundingBox>> member_boxes;
    for (auto &solid : solids)
    {
        const BoundingBox box = boxOf(solid.mesh);
        std::size_t g = 0;
        for (; g < groups.size(); ++g)
            if (std::none_of(member_boxes[g].begin(), member_boxes[g].end(),
                             [&](const BoundingBox &other) { return overlap(box, other); }))
                break;
        if (g == groups.size())
        {
            groups.push_back(std::move(solid));
            member_boxes.push_back({box});
            continue;
        }
        SurfaceMesh &into = groups[g].mesh;
        const int offset = static_cast<int>(into.vertices.size());
        into.vertices.insert(into.vertices.end(), solid.mesh.vertices.begin(), solid.mesh.vertices.end());
        for (auto tri : solid.mesh.triangles)
            into.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
        groups[g].closed = groups[g].closed && solid.closed;
        member_boxes[g].push_back(box);
    }
    return groups;
}
} // namespace

/** One outer shell and its cavities, with its own inside test: the ray winding number when it is
 *  closed, the generalized winding number from its own tree when holes leave it open. */
struct TriangleMeshShape::Solid
{
    explicit Solid(MeshSolid solid) : mesh(std::move(solid.mesh)), closed(solid.closed), rays(mesh)
    {
        for (const Vec3d &v : mesh.vertices)
            box.add(v);
        if (!closed)
            winding_tree = std::make_unique<TriangleTree>(mesh);
    }
    bool contains(const Vec3d &p) const
    {
        if (!box.contains(p))
            return false;
        return closed ? rays.contains(p) : winding_tree->windingNumber(p) > 0.5;
    }

    SurfaceMesh mesh;
    bool closed;
    BoundingBox box;
    VerticalRayContainment rays;
    std::unique_ptr<TriangleTree> winding_tree;
    std::unique_ptr<TriangleTree> surface_tree; // only where solids overlap: to clip the others
};

namespace
{
/** A triangle piece of one solid is split where another solid's surface may cross it (comes
 *  nearer its centre than its farthest corner): at least 5 times, so the union's surface is found
 *  to a thirty-second of a facet, and on while pieces are larger than `finest`, at most 8 times. */
constexpr int min_visible_part_splits = 5, max_visible_part_splits = 8;

/** Appends to `out` the part of triangle t outside the solids `others`, as pieces with t's
 *  orientation. A piece no other surface crosses is wholly in or out, as its centre is. */
template <class Solid>
void appendVisiblePart(const std::array<Vec3d, 3> &t, const std::vector<const Solid *> &others, int splits,
                       Real finest, SurfaceMesh &out)
{
    const Vec3d centre = (t[0] + t[1] + t[2]) / 3.0;
    const Real radius =
        std::max({(t[0] - centre).norm(), (t[1] - centre).norm(), (t[2] - centre).norm()});
    const bool crossed = std::any_of(others.begin(), others.end(), [&](const Solid *o) {
        return o->surface_tree->distanceWithin(centre, radius) < radius;
    });
    const bool finer = splits < max_visible_part_splits && (splits < min_visible_part_splits || radius > finest);
    if (crossed && finer)
    {
        const Vec3d ab = 0.5 * (t[0] + t[1]), bc = 0.5 * (t[1] + t[2]), ca = 0.5 * (t[2] + t[0]);
        for (const std::array<Vec3d, 3> &piece : {std::array<Vec3d, 3>{t[0], ab, ca}, std::array<Vec3d, 3>{ab, t[1], bc},
                                                  std::array<Vec3d, 3>{ca, bc, t[2]}, std::array<Vec3d, 3>{ab, bc, ca}})
            appendVisiblePart(piece, others, splits + 1, finest, out);
        return;
    }
    if (std::any_of(others.begin(), others.end(), [&](const Solid *o) { return o->contains(centre); }))
        return;
    const int first = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), t.begin(), t.end());
    out.triangles.push_back({first, first + 1, first + 2});
}
} // namespace


TriangleMeshShape::TriangleMeshShape(const std::string &name, const SurfaceMesh &mesh) : Shape(name)
{
    std::vector<MeshSolid> repaired = repairSurfaceMesh(validated(name, mesh), report_);
    for (const MeshSolid &solid : repaired)
        part_boxes_.push_back(boxOf(solid.mesh));
    for (auto &solid : mergeSeparateSolids(std::move(repaired)))
        solids_.push_back(std::make_unique<Solid>(std::move(solid)));
    for (const auto &solid : solids_)
        box_.add(solid->box);

    // The surface of the union: where solids overlap, the part of a triangle inside another solid
    // is not part of it and must not attract distance queries (a blade's faces inside the hub, a
    // plate's face under a boss standing on it).
    if (solids_.size() > 1)
        for (auto &solid : solids_)
            solid->surface_tree = std::make_unique<TriangleTree>(solid->mesh);
    const Real finest = 1e-3 * (box_.upper - box_.lower).norm();
    for (std::size_t s = 0; s < solids_.size(); ++s)
    {
        const SurfaceMesh &part = solids_[s]->mesh;
        const int offset = static_cast<int>(surface_.vertices.size());
        surface_.vertices.insert(surface_.vertices.end(), part.vertices.begin(), part.vertices.end());
        std::vector<const Solid *> others;
        for (const auto &tri : part.triangles)
        {
            const std::array<Vec3d, 3> corners{part.vertices[tri[0]], part.vertices[tri[1]], part.vertices[tri[2]]};
            BoundingBox box;
            for (const Vec3d &corner : corners)
                box.add(corner);
            others.clear();
            for (std::size_t o = 0; o < solids_.size(); ++o)
                if (o != s && overlap(box, solids_[o]->box))
                    others.push_back(solids_[o].get());
            if (others.empty())
                surface_.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
            else
                appendVisiblePart(corners, others, 0, finest, surface_);
        }
    }
    distance_tree_ = std::make_unique<TriangleTree>(surface_);
}

TriangleMeshShape::~TriangleMeshShape() = default;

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
    return std::make_shared<TriangleMeshShape>(path, mesh);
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

bool TriangleMeshShape::contains(const Vecd &point) const
{
    for (const auto &solid : solids_)
        if (solid->contains(point))
            return true;
    return false;
}

Real TriangleMeshShape::signedDistance(const Vecd &point) const
{
    return signedDistanceWithin(point, std::numeric_limits<Real>::max());
}

Real TriangleMeshShape::signedDistanceWithin(const Vecd &point, Real max_distance) const
{
    Vecd normal;
    return signedDistanceAndNormalWithin(point, max_distance, normal);
}

Real TriangleMeshShape::signedDistanceAndNormalWithin(const Vecd &point, Real max_distance, Vecd &normal) const
{
    Vec3d closest;
    int triangle;
    const Real distance = distance_tree_->closestPointWithin(point, max_distance, closest, &triangle);
    const bool inside = contains(point);
    normal.setZero();
    // On the surface, to rounding, the direction to the nearest point is noise: there the
    // nearest triangle's own normal (a point of a flat face often lies on level-set nodes).
    const Real on_surface = 1e-9 * (box_.upper - box_.lower).norm();
    if (distance > on_surface && distance < max_distance)
        normal = (inside ? closest - point : point - closest) / distance;
    else if (triangle >= 0)
        normal = distance_tree_->triangleNormal(triangle);
    return inside ? -distance : distance;
}

std::size_t TriangleMeshShape::numberOfTriangles() const
{
    std::size_t count = 0;
    for (const auto &solid : solids_)
        count += solid->mesh.triangles.size();
    return count;
}

Real TriangleMeshShape::enclosedVolume() const
{
    if (solids_.size() == 1)
    {
        // The divergence theorem, relative to one of its points so the sum keeps its digits.
        const SurfaceMesh &mesh = solids_.front()->mesh;
        const Vec3d origin = mesh.vertices.front();
        Real six_volume = 0.0;
        for (const auto &tri : mesh.triangles)
            six_volume += (mesh.vertices[tri[0]] - origin)
                              .dot((mesh.vertices[tri[1]] - origin).cross(mesh.vertices[tri[2]] - origin));
        return six_volume / 6.0;
    }
    // Overlapping solids: along vertical lines on a fine grid, the length of the union of the
    // solids' inside intervals, exact in z, by the midpoint rule across.
    const int columns = 1024;
    const Vec3d size = box_.size();
    const Real step = std::max(size.x(), size.y()) / columns;
    const int nx = std::max(1, static_cast<int>(std::ceil(size.x() / step)));
    const int ny = std::max(1, static_cast<int>(std::ceil(size.y() / step)));
    std::vector<Real> row_length(nx, 0.0);
    tbb::parallel_for(0, nx, [&](int i) {
        std::vector<std::pair<double, double>> intervals;
        for (int j = 0; j < ny; ++j)
        {
            const double x = box_.lower.x() + (i + 0.5) * step, y = box_.lower.y() + (j + 0.5) * step;
            intervals.clear();
            for (const auto &solid : solids_)
                solid->rays.insideIntervals(x, y, intervals);
            std::sort(intervals.begin(), intervals.end());
            double covered_to = -std::numeric_limits<double>::max();
            for (const auto &[enter, leave] : intervals)
            {
                const double from = std::max(enter, covered_to);
                if (leave > from)
                    row_length[i] += leave - from;
                covered_to = std::max(covered_to, leave);
            }
        }
    });
    Real length = 0.0;
    for (Real l : row_length)
        length += l;
    return length * step * step;
}
} // namespace bodyfit
