#include "lattice_generator.h"
#include "number_text.h"
#include "bodyfit_error.h"
#include "memory_estimate.h"
#include "mesh_iterators.h"

#include <tbb/parallel_for.h>
#include <cmath>
#include <cstdio>
#include <string>

namespace bodyfit
{
namespace
{
void latticeRange(const SPHBody &body, Arrayi &lower, Arrayi &upper)
{
    const Real dx = body.dx();
    const Vecd origin = body.system().domain().lower;
    const BoundingBox box = body.shape().boundingBox();
    for (int d = 0; d < Dimensions; ++d)
    {
        lower[d] = static_cast<int>(std::floor((box.lower[d] - origin[d]) / dx));
        upper[d] = static_cast<int>(std::ceil((box.upper[d] - origin[d]) / dx));
    }
}

/** "%.6g": a spacing of 1e-30 or 1e30 in a few characters, not std::to_string's 30 digits. */
std::uint64_t splitmix64(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}
} // namespace

void generateLatticeParticles(SPHBody &body)
{
    requireMemoryForParticles(body.shape().partBoxes(), body.dx(), body.name());

    Arrayi lower, upper;
    latticeRange(body, lower, upper);
    const Real dx = body.dx();
    const Vecd origin = body.system().domain().lower;
    const Shape &shape = body.shape().exactShape();
    const int slabs = upper[0] - lower[0];

    // Count per slab in parallel, then fill each slab at its offset: the order is the lattice order
    // whatever the thread count.
    std::vector<std::vector<Vecd>> slab_positions(slabs);
    tbb::parallel_for(0, slabs, [&](int s) {
        Arrayi slab_lower = lower, slab_upper = upper;
        slab_lower[0] = lower[0] + s;
        slab_upper[0] = lower[0] + s + 1;
        forEachIndexInBox(slab_lower, slab_upper, [&](const Arrayi &cell) {
            const Vecd centre = origin + (cell.cast<Real>() + 0.5).matrix() * dx;
            if (shape.contains(centre))
                slab_positions[s].push_back(centre);
        });
    });
    std::size_t total = 0;
    for (const auto &slab : slab_positions)
        total += slab.size();
    if (total == 0)
        throw InputError("body '" + body.name() + "' holds no lattice cell centre at dx = " + shortNumber(dx) +
                         " (is dx larger than the body, or the mesh inside out?)");

    BaseParticles &particles = body.particles();
    particles.resize(total);
    auto &positions = particles.positions();
    std::size_t offset = 0;
    for (auto &slab : slab_positions)
    {
        std::copy(slab.begin(), slab.end(), positions.begin() + offset);
        offset += slab.size();
        std::vector<Vecd>().swap(slab);
    }
    std::fill(particles.volumes().begin(), particles.volumes().end(), latticeCellVolume(dx));
}

void perturbPositions(BaseParticles &particles, Real amplitude, std::uint64_t seed)
{
    auto &positions = particles.positions();
    tbb::parallel_for(std::size_t(0), particles.size(), [&](std::size_t i) {
        for (int d = 0; d < Dimensions; ++d)
        {
            const std::uint64_t bits = splitmix64(seed ^ splitmix64(i * Dimensions + d));
            const Real unit = static_cast<Real>(bits >> 11) * (1.0 / 9007199254740992.0); // [0, 1)
            positions[i][d] += amplitude * (2.0 * unit - 1.0);
        }
    });
}

void generateParticlesAt(SPHBody &body, const std::vector<Vecd> &points)
{
    BaseParticles &particles = body.particles();
    particles.resize(points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
        particles.positions()[k] = points[k];
}
} // namespace bodyfit
