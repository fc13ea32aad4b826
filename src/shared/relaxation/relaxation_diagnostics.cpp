#include "relaxation_diagnostics.h"
#include "atomic_file.h"
#include "relaxation_dynamics.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace bodyfit
{
namespace
{
/** Per-particle sums, combined in a fixed order so the figures do not depend on threads. */
struct Accumulator
{
    double surface_distance = 0, surface_distance_exact = 0, residual_interior = 0, residual_surface = 0;
    double spacing = 0, spacing_squared = 0, spacing_min = std::numeric_limits<double>::max();
    double with_neighbour = 0; // the particles a spacing is measured for
    std::size_t surface = 0, interior = 0, outside = 0, surface_exact = 0, outside_exact = 0, misplaced_exact = 0;

    void merge(const Accumulator &o)
    {
        surface_distance += o.surface_distance;
        surface_distance_exact += o.surface_distance_exact;
        surface_exact += o.surface_exact;
        outside_exact += o.outside_exact;
        misplaced_exact += o.misplaced_exact;
        residual_interior += o.residual_interior;
        residual_surface += o.residual_surface;
        spacing += o.spacing;
        with_neighbour += o.with_neighbour;
        spacing_squared += o.spacing_squared;
        spacing_min = std::min(spacing_min, o.spacing_min);
        surface += o.surface;
        interior += o.interior;
        outside += o.outside;
    }
};
} // namespace

LastStepMotion measureLastStepMotion(const BaseParticles &particles, Real last_time_step)
{
    if (!particles.hasVariable<Vecd>("Acceleration"))
        return {};
    const auto &acceleration = particles.getVariable<Vecd>("Acceleration");
    const auto &volumes = particles.volumes();
    using Sums = std::pair<double, double>; // max |a|^2, kinetic energy
    const Sums sums = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, particles.size(), 1024), Sums(0.0, 0.0),
        [&](const tbb::blocked_range<std::size_t> &range, Sums sum) {
            for (std::size_t i = range.begin(); i != range.end(); ++i)
            {
                const double a2 = acceleration[i].squaredNorm();
                sum.first = std::max(sum.first, a2);
                sum.second += 0.5 * volumes[i] * 0.25 * a2 * last_time_step * last_time_step;
            }
            return sum;
        },
        [](const Sums &a, const Sums &b) { return Sums(std::max(a.first, b.first), a.second + b.second); });
    return {std::sqrt(sums.first), sums.second};
}

RelaxationDiagnostics measureRelaxation(InnerRelation &inner, int step, Real last_time_step)
{
    BaseParticles &particles = inner.body().particles();
    const LastStepMotion motion = measureLastStepMotion(particles, last_time_step);
    // The kernel sums of Eq. 4 alone, without moving anything: the Acceleration the sweep writes
    // is put back, so that a step in progress still moves by its own.
    InteractionDynamics<RelaxationAcceleration> sweep(inner, false, CloseRangeRepulsion::off());
    ParticleVariable<Vecd> &acceleration = particles.getVariable<Vecd>("Acceleration");
    const ParticleVariable<Vecd> last_acceleration = acceleration;
    inner.update();
    sweep.exec();
    acceleration = last_acceleration;
    return measureSweptConfiguration(inner, nullptr, step, motion);
}

RelaxationDiagnostics measureSweptConfiguration(InnerRelation &inner, const VerletList *pairs, int step,
                                                const LastStepMotion &motion)
{
    SPHBody &body = inner.body();
    BaseParticles &particles = body.particles();
    const auto &positions = particles.positions();
    const auto &kernel_gradient_sum = particles.getVariable<Vecd>("KernelGradientSum");
    const auto &phi = particles.getVariable<Real>("Phi");
    const auto &normal = particles.getVariable<Vecd>("Normal");
    const LevelSet &level_set = body.shape().levelSet();
    const Shape &exact_shape = body.shape().exactShape();
    const Real dx = body.dx();
    // The exact shape is asked only near the surface: the level set is off by far less than dx,
    // so a particle deeper than this by the level set is neither in the exact layer nor outside.
    // The answer is exact within a reach a little over dx; beyond it the shape may answer
    // +-reach, which still puts a particle outside the layer on the right side, and the
    // shorter the reach, the fewer triangles the query looks at.
    const Real exact_band = -2.0 * dx, exact_reach = 1.1 * dx;
    const Real interior_phi = -2.0 * body.kernel().smoothingLength();
    const Real cutoff_squared = body.kernel().cutoffRadius() * body.kernel().cutoffRadius();

    const Accumulator total = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, particles.size(), 1024), Accumulator(),
        [&](const tbb::blocked_range<std::size_t> &range, Accumulator sum) {
            for (std::size_t i = range.begin(); i != range.end(); ++i)
            {
                Real nearest = std::numeric_limits<Real>::max();
                if (pairs)
                {
                    // The nearest candidate, if within the cut-off, is the nearest neighbour.
                    Real nearest_squared = cutoff_squared;
                    for (const std::uint32_t *k = pairs->firstCandidate(i); k != pairs->lastCandidate(i); ++k)
                        nearest_squared = std::min(nearest_squared, (positions[i] - positions[*k]).squaredNorm());
                    if (nearest_squared < cutoff_squared)
                        nearest = std::sqrt(nearest_squared);
                }
                else
                    inner.forEachNeighbor(i, [&](std::size_t, const Vecd &, Real distance) {
                        nearest = std::min(nearest, distance);
                    });
                const double residual = kernel_gradient_sum[i].norm() * dx;
                // The depth bounding aims at: dx/2, or the middle of a part thinner than dx.
                Real target_depth = -1.0; // computed once, if needed
                const auto target = [&] {
                    if (target_depth < 0.0)
                        target_depth = phi[i] >= -0.5 * dx
                                           ? SurfaceBounding::targetDepth(level_set, positions[i], phi[i], normal[i], dx)
                                           : 0.5 * dx;
                    return target_depth;
                };
                if (phi[i] >= -dx)
                {
                    ++sum.surface;
                    sum.surface_distance += std::abs(phi[i] + target()) / dx;
                    sum.residual_surface += residual;
                }
                if (phi[i] >= exact_band)
                {
                    const Real d = exact_shape.signedDistanceWithin(positions[i], exact_reach);
                    if (d >= -dx)
                    {
                        ++sum.surface_exact;
                        const Real off = std::abs(d + target()) / dx;
                        sum.surface_distance_exact += off;
                        sum.misplaced_exact += off > 0.05;
                    }
                    if (d > 0.0)
                        ++sum.outside_exact;
                }
                if (phi[i] < interior_phi)
                {
                    ++sum.interior;
                    sum.residual_interior += residual;
                }
                if (phi[i] > 0.0)
                    ++sum.outside;
                if (nearest < std::numeric_limits<Real>::max()) // a particle with no neighbour has no spacing
                {
                    const double spacing = nearest / dx;
                    sum.spacing += spacing;
                    sum.with_neighbour += 1;
                    sum.spacing_squared += spacing * spacing;
                    sum.spacing_min = std::min(sum.spacing_min, spacing);
                }
            }
            return sum;
        },
        [](Accumulator a, const Accumulator &b) {
            a.merge(b);
            return a;
        });

    RelaxationDiagnostics d;
    d.step = step;
    d.particles = particles.size();
    d.surface_particles = total.surface;
    d.interior_particles = total.interior;
    d.surface_distance = total.surface ? total.surface_distance / total.surface : 0.0;
    d.kinetic_energy = motion.kinetic_energy;
    d.max_acceleration = motion.max_acceleration;
    d.residual_interior = total.interior ? total.residual_interior / total.interior : 0.0;
    d.residual_surface = total.surface ? total.residual_surface / total.surface : 0.0;
    const double m = total.with_neighbour;
    d.spacing_mean = m > 0 ? total.spacing / m : 0.0;
    const double variance = m > 0 ? std::max(total.spacing_squared / m - d.spacing_mean * d.spacing_mean, 0.0) : 0.0;
    d.spacing_relative_std = d.spacing_mean > 0 ? std::sqrt(variance) / d.spacing_mean : 0.0;
    d.spacing_min = total.spacing_min < std::numeric_limits<double>::max() ? total.spacing_min : 0.0;
    d.particles_outside = total.outside;
    d.surface_particles_exact = total.surface_exact;
    d.surface_distance_exact = total.surface_exact ? total.surface_distance_exact / total.surface_exact : 0.0;
    d.particles_outside_exact = total.outside_exact;
    d.surface_misplaced_exact = total.misplaced_exact;
    return d;
}

std::string RelaxationDiagnostics::csvHeader()
{
    return "step,particles,surface_particles,interior_particles,D_avg,kinetic_energy,max_acceleration,"
           "residual_interior,residual_surface,spacing_mean,spacing_std_over_mean,spacing_min,particles_outside,"
           "surface_particles_exact,D_avg_exact,particles_outside_exact,surface_misplaced_exact";
}

std::string RelaxationDiagnostics::csvRow() const
{
    char line[512];
    std::snprintf(line, sizeof(line), "%d,%zu,%zu,%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu,%zu,%.9g,%zu,%zu", step,
                  particles, surface_particles, interior_particles, surface_distance, kinetic_energy,
                  max_acceleration, residual_interior, residual_surface, spacing_mean, spacing_relative_std,
                  spacing_min, particles_outside, surface_particles_exact, surface_distance_exact,
                  particles_outside_exact, surface_misplaced_exact);
    return line;
}

std::string RelaxationDiagnostics::tableHeader()
{
    return " step   D_avg/dx   D_exact    res_int    res_surf   spacing  std/mean  min/dx   max|a|      E_kin      outside";
}

std::string RelaxationDiagnostics::tableRow() const
{
    char line[256];
    std::snprintf(line, sizeof(line), "%5d  %9.5f  %9.5f  %9.6f  %9.6f  %7.4f  %7.4f  %7.4f  %10.4g  %10.4g  %6zu",
                  step, surface_distance, surface_distance_exact, residual_interior, residual_surface, spacing_mean,
                  spacing_relative_std, spacing_min, max_acceleration, kinetic_energy, particles_outside_exact);
    return line;
}

void DiagnosticsHistory::writeCsv(const std::string &path) const
{
    AtomicFileWriter file(path);
    file.stream() << RelaxationDiagnostics::csvHeader() << "\n";
    for (const auto &row : rows_)
        file.stream() << row.csvRow() << "\n";
    file.commit();
}
} // namespace bodyfit
