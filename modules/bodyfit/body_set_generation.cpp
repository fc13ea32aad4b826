#include "body_set_generation.h"

#include "memory_estimate.h"
#include "multi_body_fitting.h"
#include "progress.h"
#include "shape_expression.h"
#include "thin_feature_detection.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <unordered_map>

namespace bodyfit_cli
{
using namespace bodyfit;

namespace
{
std::string named(const std::string &text) { return "'" + text + "'"; }

std::string pointText(const Vecd &p)
{
    std::string text = "(";
    for (int d = 0; d < Dimensions; ++d)
        text += (d ? ", " : "") + formatG(p[d], 4);
    return text + ")";
}

bool boxesMeet(const BoundingBox &a, const BoundingBox &b, Real reach)
{
    const BoundingBox grown = a.expanded(reach);
    return !BoundingBox(grown.lower.cwiseMax(b.lower), grown.upper.cwiseMin(b.upper)).isEmpty();
}

/** Volume and area of a combination of shapes, sampled at the centres of a lattice over its box
 *  (about 10^5 points, never finer than dx): area = band volume / band width. */
void sampleVolumeAndArea(const Shape &shape, Real dx, double &volume, double &area)
{
    const BoundingBox box = shape.boundingBox();
    const Vecd size = box.size();
    const double box_volume = size.prod();
    const Real spacing = std::max<Real>(dx, std::cbrt(box_volume / 1.0e5));
    Arrayi cells;
    for (int d = 0; d < Dimensions; ++d)
        cells[d] = std::max(1, static_cast<int>(std::ceil(size[d] / spacing)));
    std::atomic<long long> inside{0}, band{0};
    tbb::parallel_for(0, cells[0], [&](int i) {
        long long in = 0, near = 0;
        for (int j = 0; j < cells[1]; ++j)
            for (int k = 0; k < cells[2]; ++k)
            {
                const Vecd p = box.lower + Vecd(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(size).cwiseQuotient(cells.cast<Real>().matrix());
                const Real d = shape.signedDistanceWithin(p, 2.0 * spacing);
                in += d < 0.0;
                near += std::abs(d) < 0.5 * spacing;
            }
        inside += in;
        band += near;
    });
    const double cell_volume = box_volume / (double(cells[0]) * cells[1] * cells[2]);
    volume = inside * cell_volume;
    area = band * cell_volume / spacing;
}

/** For a parallel search over a body's particles: the first index whose test holds, and the count. */
struct Finding
{
    std::atomic<std::size_t> count{0};
    std::atomic<std::size_t> first{std::numeric_limits<std::size_t>::max()};
    void add(std::size_t i)
    {
        ++count;
        std::size_t current = first.load();
        while (i < current && !first.compare_exchange_weak(current, i))
        {
        }
    }
};

/** Bodies overlapping by more than dx: a lattice particle of one lies deeper than dx in another. */
void requireNoOverlap(const std::vector<PlannedBody> &planned, const std::vector<std::unique_ptr<SPHBody>> &bodies, Real dx)
{
    for (std::size_t a = 0; a < bodies.size(); ++a)
        for (std::size_t b = 0; b < bodies.size(); ++b)
        {
            if (a == b || !boxesMeet(planned[a].box, planned[b].box, dx))
                continue;
            const auto &positions = bodies[a]->particles().positions();
            const Shape &other = *planned[b].shape;
            const BoundingBox reach = planned[b].box;
            Finding deep;
            tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t i) {
                if (reach.contains(positions[i]) && other.signedDistanceWithin(positions[i], 2.0 * dx) < -dx)
                    deep.add(i);
            });
            if (deep.count == 0)
                continue;
            // A part in millimetres among parts in metres lands inside them a thousand times too large or small.
            const double size_a = planned[a].box.size().maxCoeff(), size_b = planned[b].box.size().maxCoeff();
            const double ratio = std::max(size_a, size_b) / std::max(std::min(size_a, size_b), 1e-300);
            const std::string units =
                ratio > 100.0 ? " (" + named(size_a < size_b ? planned[a].spec.name : planned[b].spec.name) + " is " +
                                    formatG(ratio, 3) + " times smaller: are its meshes in other units than the rest?)"
                              : "";
            throw InputError("bodies " + named(planned[a].spec.name) + " and " + named(planned[b].spec.name) +
                             " overlap by more than dx: " + std::to_string(deep.count.load()) + " particles of " +
                             named(planned[a].spec.name) + " lie deeper than dx inside " + named(planned[b].spec.name) +
                             ", e.g. at " + pointText(positions[deep.first]) + units + "; subtract one from the other (--body " +
                             planned[a].spec.name + "=\"... - " + planned[b].spec.name + "\")");
        }
}

/** A fluid reaching beyond every wall: some of its particles lie outside the box of all walls
 *  (with dx to spare), as a fluid in other units or moved out of its tank does. A set-up without
 *  walls (a droplet, a jet) has nothing to enclose its fluids. */
void requireFluidsWithinTheWalls(const std::vector<PlannedBody> &planned, const std::vector<std::unique_ptr<SPHBody>> &bodies,
                                 Real dx)
{
    std::vector<std::string> walls;
    BoundingBox box;
    for (const PlannedBody &body : planned)
        if (body.spec.role == Role::wall)
        {
            box = walls.empty() ? body.box
                                : BoundingBox(box.lower.cwiseMin(body.box.lower), box.upper.cwiseMax(body.box.upper));
            walls.push_back(named(body.spec.name));
        }
    if (walls.empty())
        return;
    const BoundingBox within = box.expanded(dx);
    for (std::size_t f = 0; f < planned.size(); ++f)
    {
        if (planned[f].spec.role != Role::fluid)
            continue;
        const auto &positions = bodies[f]->particles().positions();
        Finding outside;
        tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t i) {
            if (!within.contains(positions[i]))
                outside.add(i);
        });
        if (outside.count == 0)
            continue;
        std::string names;
        for (const std::string &wall : walls)
            names += (names.empty() ? "" : ", ") + wall;
        throw InputError("fluid " + named(planned[f].spec.name) + " is not enclosed by the walls: " +
                         std::to_string(outside.count.load()) + " of its particles lie outside the box of the walls (" +
                         names + ": " + pointText(box.lower) + " to " + pointText(box.upper) + "), e.g. at " +
                         pointText(positions[outside.first]) + "; is it in other units, or moved out of its tank?");
    }
}

/** Particle layers of a wall a fluid particle beside it reaches: those whose centres lie within
 *  2h of it, from dx/2 outside the wall's surface. */
int layersReached(const SPHBody &fluid) { return static_cast<int>(std::ceil(fluid.kernel().cutoffRadius() / fluid.dx() - 1.0)); }

/** A wall (or solid) beside a fluid must hold every layer of particles the fluid's kernel reaches;
 *  the fluid particles where it does not, and the first of them. */
void findThinWall(const SPHBody &fluid, const Shape &wall, const BoundingBox &wall_box, Finding &thin)
{
    const Real dx = fluid.dx();
    const Real depth = (layersReached(fluid) - 0.5) * dx; // the deepest layer's centre
    const auto &positions = fluid.particles().positions();
    const BoundingBox reach = wall_box.expanded(dx);
    tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t i) {
        if (!reach.contains(positions[i]))
            return;
        Vecd normal;
        const Real d = wall.signedDistanceAndNormalWithin(positions[i], 2.0 * dx, normal);
        if (!(d > 0.0 && d <= dx) || normal.squaredNorm() == 0.0)
            return;
        if (!wall.contains(positions[i] - (d + depth) * normal))
            thin.add(i);
    });
}

/** A fluid's open surface, from its lattice: the surface-layer particles (within dx of its own
 *  surface) whose nearest surface point has no wall or solid within dx, each standing for dx^2
 *  of surface. */
OpenSurface measureOpenSurface(std::size_t f, const std::vector<PlannedBody> &planned, const SPHBody &fluid, const Vecd &up)
{
    const Real dx = fluid.dx();
    std::vector<std::size_t> holders;
    for (std::size_t b = 0; b < planned.size(); ++b)
        if (planned[b].spec.role != Role::fluid && boxesMeet(planned[f].box, planned[b].box, dx))
            holders.push_back(b);
    const auto &positions = fluid.particles().positions();
    const Real not_open = std::numeric_limits<Real>::quiet_NaN();
    std::vector<Vecd> normals(positions.size(), Vecd::Constant(not_open));
    tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t i) {
        Vecd normal;
        const Real d = planned[f].shape->signedDistanceAndNormalWithin(positions[i], 2.0 * dx, normal);
        if (!(d >= -dx && d < 0.0) || normal.squaredNorm() == 0.0)
            return;
        const Vecd surface_point = positions[i] - d * normal;
        for (const std::size_t b : holders)
            if (planned[b].box.expanded(dx).contains(surface_point) &&
                planned[b].shape->signedDistanceWithin(surface_point, 2.0 * dx) < dx)
                return;
        normals[i] = normal.normalized();
    });
    OpenSurface open;
    open.body = fluid.name();
    std::size_t count = 0;
    Vecd sum = Vecd::Zero();
    for (const Vecd &normal : normals) // in order: the sum is the same on any number of threads
        if (!std::isnan(normal[0]))
            ++count, sum += normal;
    if (count == 0)
        return open;
    const double per_particle = std::pow(dx, Dimensions - 1);
    open.area = count * per_particle;
    if (sum.norm() > 1e-6 * count)
        open.mean_normal = sum.normalized();
    const bool up_given = up.squaredNorm() > 0.0;
    Finding off, not_up;
    tbb::parallel_for(std::size_t(0), normals.size(), [&](std::size_t i) {
        if (std::isnan(normals[i][0]))
            return;
        if (!(normals[i].dot(open.mean_normal) >= std::sqrt(3.0) / 2.0))
            off.add(i);
        if (up_given && !(normals[i].dot(up) >= 0.5))
            not_up.add(i);
    });
    open.area_off_mean = off.count * per_particle;
    open.area_not_up = not_up.count * per_particle;
    const std::size_t example = not_up.count > 0 ? not_up.first.load() : off.first.load();
    if (example < positions.size())
        open.first_off = positions[example];
    return open;
}

/** The open surfaces of a set-up's fluids: with --up, one facing sideways or down leaks and is
 *  refused; without it, one facing several ways is a warning. */
void checkOpenSurfaces(FittedBodySet &run, const std::vector<SPHBody *> &bodies, const Vecd &up)
{
    const auto &planned = run.plan.bodies;
    if (std::none_of(planned.begin(), planned.end(), [](const PlannedBody &b) { return b.spec.role != Role::fluid; }))
        return;
    for (std::size_t f = 0; f < bodies.size(); ++f)
    {
        if (planned[f].spec.role != Role::fluid)
            continue;
        const OpenSurface open = measureOpenSurface(f, planned, *bodies[f], up);
        run.open_surfaces.push_back(open);
        const std::string where = formatG(open.area, 4) + " of its surface has no wall or solid within dx";
        if (open.area_not_up > 0.0)
            throw InputError("fluid " + named(open.body) + " is not enclosed by the walls: " + where + ", and " +
                             formatG(open.area_not_up, 4) + " of that faces sideways or down (more than 60 degrees from "
                             "--up), e.g. at " + pointText(open.first_off) +
                             "; close the gap in the walls there, or check --up");
        if (open.area_off_mean > 0.0)
            run.warnings.push_back("fluid " + named(open.body) + ": " + where + ", and " + formatG(open.area_off_mean, 4) +
                                   " of that faces more than 30 degrees away from the rest, e.g. at " +
                                   pointText(open.first_off) +
                                   ": a gap in the walls? (--up AXIS refuses a fluid whose open surface does not face up)");
    }
}

/** Cells of size dx holding a body's particles, to find the nearest of them to a point. */
class ParticleGrid
{
  public:
    ParticleGrid(const std::vector<Vecd> &positions, Real dx) : positions_(positions), dx_(dx)
    {
        for (std::size_t i = 0; i < positions.size(); ++i)
            cells_[key(cellOf(positions[i]))].push_back(i);
    }
    Real nearestDistance(const Vecd &p) const
    {
        Real best = std::numeric_limits<Real>::infinity();
        const Arrayi centre = cellOf(p);
        for (int i = -1; i <= 1; ++i)
            for (int j = -1; j <= 1; ++j)
                for (int k = -1; k <= 1; ++k)
                {
                    const auto cell = cells_.find(key(centre + Arrayi(i, j, k)));
                    if (cell == cells_.end())
                        continue;
                    for (const std::size_t n : cell->second)
                        best = std::min(best, (positions_[n] - p).norm());
                }
        return best;
    }

  private:
    Arrayi cellOf(const Vecd &p) const { return (p / dx_).array().floor().cast<int>(); }
    static std::uint64_t key(const Arrayi &c)
    {
        return (std::uint64_t(std::uint32_t(c[0]) & 0x1FFFFF) << 42) | (std::uint64_t(std::uint32_t(c[1]) & 0x1FFFFF) << 21) |
               std::uint64_t(std::uint32_t(c[2]) & 0x1FFFFF);
    }
    const std::vector<Vecd> &positions_;
    Real dx_;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

InterfaceFigures measureInterface(const SPHBody &body, const SPHBody &other_body, const Shape &other)
{
    InterfaceFigures figures;
    figures.body = body.name();
    figures.other = other_body.name();
    const Real dx = body.dx();
    const auto &positions = body.particles().positions();
    std::vector<Real> offsets(positions.size(), std::numeric_limits<Real>::quiet_NaN());
    tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t i) {
        const Real d = other.signedDistanceWithin(positions[i], 2.0 * dx);
        if (std::abs(d) <= dx)
            offsets[i] = d;
    });
    const ParticleGrid grid(other_body.particles().positions(), dx);
    figures.min_distance = std::numeric_limits<double>::infinity();
    std::mutex mutex;
    double sum = 0.0, sum_abs = 0.0;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size()), [&](const tbb::blocked_range<std::size_t> &range) {
        double s = 0.0, s_abs = 0.0, nearest = std::numeric_limits<double>::infinity();
        std::size_t n = 0, in = 0;
        for (std::size_t i = range.begin(); i < range.end(); ++i)
        {
            if (std::isnan(offsets[i]))
                continue;
            ++n;
            in += offsets[i] < 0.0;
            s += (offsets[i] - 0.5 * dx) / dx;
            s_abs += std::abs(offsets[i] - 0.5 * dx) / dx;
            nearest = std::min<double>(nearest, grid.nearestDistance(positions[i]) / dx);
        }
        const std::lock_guard<std::mutex> lock(mutex);
        figures.particles += n;
        figures.inside_other += in;
        sum += s;
        sum_abs += s_abs;
        figures.min_distance = std::min(figures.min_distance, nearest);
    });
    if (figures.particles > 0)
    {
        figures.mean_offset = sum / figures.particles;
        figures.mean_abs_offset = sum_abs / figures.particles;
    }
    return figures;
}
} // namespace

double BodySetPlan::particleBytes() const
{
    double bytes = 0.0;
    for (const PlannedBody &body : bodies)
        bytes += body.expected_particles * relaxationBytesPerParticle(smoothingRatioOf(options));
    return bytes;
}

double BodySetPlan::expectedParticles() const
{
    double particles = 0.0;
    for (const PlannedBody &body : bodies)
        particles += body.expected_particles;
    return particles;
}

double BodySetPlan::relaxationRate(int threads) const
{
    // The OWSC set-up's rate at h = 1.3 dx on two threads, scaled by the neighbours in reach of
    // the kernel and the Verlet list's skin, and by the threads.
    const double reach = 2.0 * smoothingRatioOf(options) + 0.3, reach_measured = 2.0 * 1.3 + 0.3;
    return 8.6e5 * std::pow(reach_measured / reach, 3) * std::max(1, threads) / 2.0;
}

double BodySetPlan::levelSetBytes() const
{
    double bytes = 0.0;
    for (const PlannedBody &body : bodies)
        bytes += body.level_set_bytes;
    return bytes;
}

BodySetPlan planBodySet(const GenerateOptions &options)
{
    Timer timer;
    BodySetPlan plan;
    plan.options = options;
    const double dx = options.dx;
    const double h_ratio = smoothingRatioOf(options);
    const Real cutoff = WendlandC2Kernel(h_ratio * dx).cutoffRadius();
    std::map<std::string, std::shared_ptr<TriangleMeshShape>> meshes;
    std::vector<int> state(options.bodies.size(), 0); // 0 not yet, 1 being read, 2 read
    plan.bodies.resize(options.bodies.size());

    const std::function<std::shared_ptr<const Shape>(std::size_t)> resolve = [&](std::size_t k) -> std::shared_ptr<const Shape> {
        PlannedBody &body = plan.bodies[k];
        const BodySpec &spec = options.bodies[k];
        if (state[k] == 2)
            return body.shape;
        if (state[k] == 1)
            throw InputError("the shape of body " + named(spec.name) + " refers to itself (through the bodies its --body names)");
        state[k] = 1;
        body.spec = spec;
        ShapeTerms terms;
        terms.scale = options.scale;
        terms.translation = Vecd(options.translation[0], options.translation[1], options.translation[2]);
        terms.body = [&](const std::string &name) -> std::shared_ptr<const Shape> {
            for (std::size_t j = 0; j < options.bodies.size(); ++j)
                if (options.bodies[j].name == name)
                    return resolve(j);
            return nullptr;
        };
        terms.mesh = [&](const std::string &path) -> std::shared_ptr<const Shape> {
            if (!spec.shape_is_path && !std::filesystem::exists(path))
                throw InputError("body " + named(spec.name) + ": " + named(path) +
                                 " in its shape names no body and no file");
            if (std::find(body.meshes.begin(), body.meshes.end(), path) == body.meshes.end())
                body.meshes.push_back(path);
            auto &mesh = meshes[path];
            if (!mesh)
            {
                requireRegularFile(path);
                mesh = readScaledMesh(path, options);
                plan.meshes.push_back(describeMesh(*mesh, path));
                const MeshRepairReport &repair = mesh->repairReport();
                if (!repair.isClosed())
                    throw InputError("mesh " + named(path) + " of body " + named(spec.name) + " is not closed (" +
                                     (repair.open_edges > 0 ? repair.openSurfaceDescription()
                                                            : std::to_string(repair.non_manifold_edges) +
                                                                  " edges shared by more than two triangles") +
                                     "): bodies fitted together need closed meshes, as the gap between two of them is "
                                     "measured from both sides");
            }
            return mesh;
        };
        body.shape = spec.shape_is_path ? terms.mesh(spec.shape) : parseShapeExpression(spec.name, spec.shape, terms);
        body.box = body.shape->boundingBox();
        if (body.box.isEmpty() || !body.box.lower.allFinite() || !body.box.upper.allFinite())
            throw InputError("body " + named(spec.name) + " has an empty shape");
        state[k] = 2;
        return body.shape;
    };
    for (std::size_t k = 0; k < options.bodies.size(); ++k)
        resolve(k);
    plan.read_seconds = timer.lap();
    plan.mesh_bytes = static_cast<double>(peakResidentMemoryBytes());

    for (PlannedBody &body : plan.bodies)
    {
        const auto *mesh = dynamic_cast<const TriangleMeshShape *>(body.shape.get());
        if (mesh)
        {
            const MeshFacts facts = describeMesh(*mesh, body.meshes.front());
            body.expected_particles = std::abs(facts.enclosed_volume) / std::pow(dx, Dimensions);
            body.surface_area = facts.surface_area;
        }
        else
        {
            double volume = 0.0;
            sampleVolumeAndArea(*body.shape, dx, volume, body.surface_area);
            body.expected_particles = volume / std::pow(dx, Dimensions);
        }
        body.refinement = options.refinement;
        if (body.refinement == 0) // as for one body: level-set nodes closer than dx where walls are thinner than 3 dx
        {
            const std::vector<Real> walls = mesh ? wallThicknesses(*mesh, 3.0 * dx) : std::vector<Real>();
            body.refinement = std::any_of(walls.begin(), walls.end(), [&](Real wall) { return wall < 3.0 * dx; }) ? 2 : 1;
        }
        const Real spacing = dx / body.refinement, band = LevelSetShape::default_band_in_dx * dx;
        const double blocks = LevelSet::estimatedBandBlocks(body.box, body.surface_area, spacing, band);
        body.level_set_bytes = LevelSet::estimatedMemoryBytes(body.box, body.surface_area, spacing, band) +
                               MissingNeighbourIntegral::estimatedMemoryBytes(blocks, body.surface_area, spacing, cutoff);
        if (!std::isfinite(body.level_set_bytes))
            body.level_set_bytes = std::numeric_limits<double>::infinity();
    }

    // A body apart from every other is not part of the set-up: most often its mesh is in other units.
    BoundingBox all = plan.bodies.front().box;
    for (std::size_t a = 0; a < plan.bodies.size(); ++a)
    {
        all = BoundingBox(all.lower.cwiseMin(plan.bodies[a].box.lower), all.upper.cwiseMax(plan.bodies[a].box.upper));
        bool meets = false;
        double largest_other = 0.0;
        for (std::size_t b = 0; b < plan.bodies.size(); ++b)
            if (b != a)
            {
                meets = meets || boxesMeet(plan.bodies[a].box, plan.bodies[b].box, cutoff);
                largest_other = std::max<double>(largest_other, plan.bodies[b].box.size().maxCoeff());
            }
        if (!meets)
        {
            const double size = plan.bodies[a].box.size().maxCoeff(), ratio = std::max(size, largest_other) /
                                                                             std::max(std::min(size, largest_other), 1e-300);
            throw InputError("body " + named(plan.bodies[a].spec.name) + " (box " + pointText(plan.bodies[a].box.lower) +
                             " to " + pointText(plan.bodies[a].box.upper) + ") lies apart from every other body" +
                             (ratio > 30.0 ? ", and is " + formatG(ratio, 3) + " times " +
                                                 (size < largest_other ? "smaller" : "larger") +
                                                 ": are its meshes in other units than the rest (--scale applies to all)?"
                                           : ": bodies fitted together must touch, within the kernel's reach"));
        }
    }
    if (options.domain.empty())
        plan.domain = all.expanded(4.0 * dx);
    else
    {
        plan.domain = BoundingBox(Vecd(options.domain[0], options.domain[1], options.domain[2]),
                                  Vecd(options.domain[3], options.domain[4], options.domain[5]));
        for (const PlannedBody &body : plan.bodies)
            if (!plan.domain.contains(body.box))
                throw InputError("--domain does not hold body " + named(body.spec.name) + " (box " + pointText(body.box.lower) +
                                 " to " + pointText(body.box.upper) + ")");
    }
    if (!plan.domain.lower.allFinite() || !plan.domain.upper.allFinite())
        throw InputError("--dx " + formatG(dx) + " is too large: the domain (the bodies' box grown by 4 dx) is not finite");
    return plan;
}

void requireBodySetMemory(const BodySetPlan &plan)
{
    std::ostringstream what;
    what.precision(3);
    double particles = 0.0;
    for (const PlannedBody &body : plan.bodies)
        particles += body.expected_particles;
    what << "about " << particles << " particles of " << plan.bodies.size() << " bodies at dx = " << plan.options.dx
         << " and their level sets (particles " << formatBytes(plan.particleBytes()) << ", level sets "
         << formatBytes(plan.levelSetBytes()) << ")";
    requireMemory(plan.runBytes(), what.str());
    for (const PlannedBody &body : plan.bodies)
        requireMemoryForParticles(body.shape->partBoxes(), plan.options.dx, body.spec.name);
}

FittedBodySet fitBodySet(const GenerateOptions &given, GenerationObserver &observer)
{
    const ThreadLimit thread_limit(given.threads);
    FittedBodySet run;
    run.threads = thread_limit.threads();
    run.plan = planBodySet(given);
    const GenerateOptions &options = run.plan.options;
    const double dx = options.dx;
    requireBodySetMemory(run.plan);
    for (const MeshFacts &mesh : run.plan.meshes)
    {
        observer.note("read " + mesh.path + ": " + std::to_string(mesh.triangles) + " triangles");
        for (const auto &warning : mesh.warnings)
            observer.note("mesh " + mesh.path + ": " + warning);
    }

    Timer timer;
    run.system = std::make_unique<SPHSystem>(run.plan.domain, dx);
    std::vector<SPHBody *> bodies;
    for (const PlannedBody &planned : run.plan.bodies)
    {
        auto shape = std::make_shared<LevelSetShape>(planned.shape, dx, planned.refinement);
        run.level_set_bytes += double(shape->levelSet().memoryBytes());
        run.bodies.push_back(std::make_unique<SPHBody>(*run.system, planned.spec.name, shape, smoothingRatioOf(options)));
        bodies.push_back(run.bodies.back().get());
    }
    run.level_set_seconds = timer.lap();
    observer.note("level sets: " + formatBytes(run.level_set_bytes) + " in " + formatG(run.level_set_seconds, 3) + " s");

    FittingSettings fitting;
    fitting.relax_steps = options.steps;
    fitting.perturbation = options.perturbation;
    fitting.seed = options.seed;
    placeLattices(bodies, fitting);
    std::size_t particles = 0;
    for (const SPHBody *body : bodies)
        particles += body->particles().size();
    run.generation_seconds = timer.lap();
    observer.note(std::to_string(particles) + " particles in " + std::to_string(bodies.size()) + " bodies in " +
                  formatG(run.generation_seconds, 3) + " s");

    // The set-up's checks on the particles themselves, before the long part.
    requireFluidsWithinTheWalls(run.plan.bodies, run.bodies, dx);
    requireNoOverlap(run.plan.bodies, run.bodies, dx);
    checkOpenSurfaces(run, bodies, Vecd(options.up[0], options.up[1], options.up[2]));
    for (std::size_t f = 0; f < bodies.size(); ++f)
    {
        if (run.plan.bodies[f].spec.role != Role::fluid)
            continue;
        for (std::size_t w = 0; w < bodies.size(); ++w)
        {
            const PlannedBody &wall = run.plan.bodies[w];
            if (wall.spec.role == Role::fluid || !boxesMeet(run.plan.bodies[f].box, wall.box, dx))
                continue;
            Finding thin;
            findThinWall(*bodies[f], *wall.shape, wall.box, thin);
            if (thin.count == 0)
                continue;
            const std::string problem = nameOf(wall.spec.role) + " " + named(wall.spec.name) + " is thinner than the " +
                                        std::to_string(layersReached(*bodies[f])) + " particle layers (" +
                                        formatG(layersReached(*bodies[f]) * dx, 4) + ") that the kernel of fluid " +
                                        named(bodies[f]->name()) + " reaches into it beside " +
                                        std::to_string(thin.count.load()) + " of its particles, e.g. at " +
                                        pointText(bodies[f]->particles().positions()[thin.first]);
            // A gap in a wall shows first as the wall's edge beside the fluid.
            const auto open = std::find_if(run.open_surfaces.begin(), run.open_surfaces.end(),
                                           [&](const OpenSurface &s) { return s.body == bodies[f]->name(); });
            const std::string gap = open != run.open_surfaces.end() && open->area_off_mean > 0.0
                                        ? " (and " + formatG(open->area_off_mean, 4) + " of the fluid's surface beside no "
                                          "wall or solid faces away from the rest, e.g. at " + pointText(open->first_off) +
                                          ": is there a gap in the walls?)"
                                        : "";
            if (wall.spec.role == Role::wall)
                throw InputError(problem + gap + ": make the wall thicker, or give it --role " + wall.spec.name + "=solid");
            run.warnings.push_back(problem + ": the fluid there sees part of its kernel empty");
        }
    }
    for (const std::string &warning : run.warnings)
        observer.note("warning: " + warning);

    observer.relaxationStarting();
    const int interval = Progress::milestoneInterval(options.steps);
    const std::vector<Real> time_steps = relaxTogether(bodies, options.steps, [&](int step) {
        observer.step(step, std::nan(""), std::nan(""), step % interval == 0 || step == options.steps);
    });
    run.relaxation_seconds = timer.lap();
    observer.relaxationFinished();

    for (std::size_t k = 0; k < bodies.size(); ++k)
    {
        InnerRelation inner(*bodies[k]);
        run.diagnostics.push_back(measureRelaxation(inner, options.steps, time_steps[k]));
    }
    for (std::size_t a = 0; a < bodies.size(); ++a)
        for (std::size_t b = 0; b < bodies.size(); ++b)
            if (a != b && boxesMeet(run.plan.bodies[a].box, run.plan.bodies[b].box, dx))
            {
                InterfaceFigures figures = measureInterface(*bodies[a], *bodies[b], *run.plan.bodies[b].shape);
                if (figures.particles > 0)
                    run.interfaces.push_back(figures);
            }
    run.measure_seconds = timer.lap();
    return run;
}

BaseParticles startingParticles(const SPHBody &body, Role role)
{
    BaseParticles particles;
    const BaseParticles &relaxed = body.particles();
    particles.resize(relaxed.size());
    particles.positions() = relaxed.positions();
    particles.volumes() = relaxed.volumes();
    if (role != Role::fluid)
        particles.registerVariable<Vecd>("Normal", Vecd::Zero()) = relaxed.getVariable<Vecd>("Normal");
    return particles;
}
} // namespace bodyfit_cli
