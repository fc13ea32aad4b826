#include "missing_neighbour_integral.h"
#include "kernel_plane_integral.h"
#include "memory_estimate.h"
#include "mesh_iterators.h"

#include <tbb/parallel_for.h>
#include <algorithm>
#include <cmath>

namespace bodyfit
{
namespace
{
constexpr int corners = 1 << Dimensions;
constexpr int plane_integral_samples = 256;

/** A point y = x + offset of the quadrature around a node x. phi(y) is interpolated from the
 *  level-set nodes around it, given as offsets into the gathered neighbourhood of x. */
struct QuadraturePoint
{
    Vecd offset;
    Vecd kernel_gradient_volume; // grad_x W(x - y) q^3
    int number_of_corners;       // 1 where y is a level-set node
    long corner_offset[corners];
    Real corner_weight[corners];
};

int floorDivide(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/** Fraction of a quadrature cell of size q outside the surface, from phi at its centre. */
Real outsideFraction(Real phi, Real q) { return std::clamp(0.5 + phi / q, 0.0, 1.0); }
} // namespace

MissingNeighbourIntegral::MissingNeighbourIntegral(const LevelSet &level_set, const WendlandC2Kernel &kernel, Real dx)
    : level_set_(level_set), cutoff_(kernel.cutoffRadius()),
      whole_integral_across_middles_(level_set.spacing() <= 0.5 * dx * (1.0 + 1e-9)),
      inverse_storage_unit_(1.0 / level_set.storageUnit())
{
    plane_integral_table_.resize(plane_integral_samples + 1);
    for (int n = 0; n <= plane_integral_samples; ++n)
        plane_integral_table_[n] = kernelIntegralOverPlane(kernel, cutoff_ * n / plane_integral_samples);
    computeCorrection(kernel, dx);
}

double MissingNeighbourIntegral::estimatedMemoryBytes(double band_blocks, Real surface_area, Real level_set_spacing,
                                                      Real cutoff)
{
    // Data in the blocks with a node from a cut-off and a node diagonal inside the surface to a
    // node diagonal outside it (see computeCorrection): a shell that thick, widened by a block's
    // nodes seen along the normal, (block_size - 1) spacings times 1.5 (the mean over directions
    // of |n|_1 in 3-D, 4/pi in 2-D).
    const double node_diagonal = level_set_spacing * std::sqrt(double(Dimensions));
    const double block_length = LevelSet::block_size * level_set_spacing;
    const double mean_width = (Dimensions == 3 ? 1.5 : 4.0 / M_PI) * (LevelSet::block_size - 1) * level_set_spacing;
    const double shell_thickness = cutoff + 2.0 * node_diagonal + mean_width;
    const double blocks_with_data =
        std::min(band_blocks, surface_area * shell_thickness / std::pow(block_length, Dimensions));
    return band_blocks * sizeof(long) + blocks_with_data * nodes_per_block * sizeof(LevelSet::StoredVector);
}

Real MissingNeighbourIntegral::planeIntegral(Real phi) const
{
    const Real x = std::min(std::abs(phi) / cutoff_, 1.0) * plane_integral_samples;
    const int n = std::min(static_cast<int>(x), plane_integral_samples - 1);
    const Real t = x - n;
    return (1.0 - t) * plane_integral_table_[n] + t * plane_integral_table_[n + 1];
}

void MissingNeighbourIntegral::computeCorrection(const WendlandC2Kernel &kernel, Real dx)
{
    const LevelSet &level_set = level_set_;
    const Real spacing = level_set.spacing();
    const int subdivisions = std::max(1, static_cast<int>(std::ceil(spacing / (0.5 * dx) - 1e-9)));
    const Real q = spacing / subdivisions;
    quadrature_spacing_ = q;
    const Real cutoff = cutoff_;
    const int reach = static_cast<int>(std::ceil(cutoff / q));       // in quadrature cells
    const int halo = floorDivide(reach, subdivisions) + 2;           // in level-set nodes
    const int block = LevelSet::block_size;
    const Arrayi gathered = Arrayi::Constant(block + 2 * halo);      // nodes gathered per block

    std::vector<QuadraturePoint> points;
    forEachIndexInBox(Arrayi::Constant(-reach), Arrayi::Constant(reach + 1), [&](const Arrayi &o) {
        QuadraturePoint p;
        p.offset = o.cast<Real>().matrix() * q;
        const Real r = p.offset.norm();
        if (r == 0.0 || r >= cutoff)
            return;
        p.kernel_gradient_volume = -(kernel.dW(r) / r) * std::pow(q, Dimensions) * p.offset;
        Arrayi base;
        Vecd fraction;
        for (int d = 0; d < Dimensions; ++d)
        {
            base[d] = floorDivide(o[d], subdivisions);
            fraction[d] = Real(o[d] - base[d] * subdivisions) / subdivisions;
        }
        p.number_of_corners = 0;
        for (int c = 0; c < corners; ++c)
        {
            Arrayi node;
            const Real w = LevelSet::cornerNode(base + halo, fraction, c, node);
            if (w == 0.0)
                continue;
            p.corner_offset[p.number_of_corners] = static_cast<long>(linearCellIndex(node, gathered)) -
                                                   static_cast<long>(linearCellIndex(Arrayi::Constant(halo), gathered));
            p.corner_weight[p.number_of_corners] = w;
            ++p.number_of_corners;
        }
        points.push_back(p);
    });

    // Particles are corrected where phi > -cutoff; the nodes of their cells lie within a cell
    // diagonal of that. Only the level-set blocks holding such nodes get data.
    const Real diagonal = spacing * std::sqrt(Real(Dimensions));
    const Real lowest_phi = -(cutoff + diagonal), highest_phi = diagonal;
    const std::size_t blocks = level_set.numberOfStoredNodes() / nodes_per_block;
    std::vector<char> needed(blocks, 0);
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        const Arrayi first = level_set.firstNodeOfStoredBlock(b);
        forEachIndexInBox(Arrayi::Zero(), Arrayi::Constant(block), [&](const Arrayi &l) {
            const Real phi = level_set.nodeSignedDistance(first + l);
            needed[b] = needed[b] || (phi > lowest_phi && phi < highest_phi);
        });
    });
    block_data_.assign(blocks, -1);
    std::size_t blocks_with_data = 0;
    for (std::size_t b = 0; b < blocks; ++b)
        if (needed[b])
            block_data_[b] = static_cast<long>(blocks_with_data++);
    requireMemory(double(blocks_with_data) * nodes_per_block * sizeof(LevelSet::StoredVector),
                  "the missing-neighbour integral on the level set");
    correction_.assign(blocks_with_data * nodes_per_block, LevelSet::StoredVector::Zero());
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        if (block_data_[b] < 0)
            return;
        const Arrayi first = level_set.firstNodeOfStoredBlock(b);
        std::vector<Real> phi(numberOfCells(gathered));
        const Arrayi lower = first - halo;
        forEachIndexInBox(Arrayi::Zero(), gathered, [&](const Arrayi &l) {
            phi[linearCellIndex(l, gathered)] = level_set.nodeSignedDistance(lower + l);
        });
        forEachIndexInBox(Arrayi::Zero(), Arrayi::Constant(block), [&](const Arrayi &l) {
            const long here = static_cast<long>(linearCellIndex(l + halo, gathered));
            const Real phi_here = phi[here];
            if (!(phi_here > lowest_phi && phi_here < highest_phi))
                return;
            Real far_phi;
            const long slot = level_set.nodeSlot(first + l, far_phi);
            const Vecd normal = level_set.nodeNormal(slot);
            Vecd sum = Vecd::Zero();
            for (const QuadraturePoint &p : points)
            {
                Real phi_y = 0.0;
                for (int c = 0; c < p.number_of_corners; ++c)
                    phi_y += p.corner_weight[c] * phi[here + p.corner_offset[c]];
                const Real difference =
                    outsideFraction(phi_y, q) - outsideFraction(phi_here + normal.dot(p.offset), q);
                if (difference != 0.0)
                    sum += difference * p.kernel_gradient_volume;
            }
            correction_[block_data_[b] * nodes_per_block + (slot - b * nodes_per_block)] =
                (sum * level_set.storageUnit()).cast<float>();
        });
    });
}
} // namespace bodyfit
