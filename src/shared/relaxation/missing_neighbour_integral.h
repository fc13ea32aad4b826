// Near the surface a particle lacks the neighbours that would lie beyond it, and the relaxation
// force adds their share of the kernel-gradient sum, the integral of grad W over the outside
// region within a cut-off (RelaxationAcceleration's level-set correction).
//
// For a flat wall at distance |phi| that integral is F(phi) N, F being the kernel's integral over
// the plane: exact, and all the sphere needs. Where the surface within a cut-off is not one plane
// the plane is off: a convex edge misses more neighbours than a plane does, so the particles near
// it are pushed out onto the edge and crowd there; a concave edge misses fewer; a part thinner
// than two cut-offs misses those beyond its far side too. So each level-set node near the surface
// also keeps what the plane leaves out,
//   D(x) = sum_y [H(phi(y)) - H(phi(x) + N(x).(y - x))] grad_x W(x - y) q^3,
// the integral over the true outside minus that over the outside of the node's tangent plane, by
// quadrature on a grid of spacing q <= dx/2 (the level-set nodes, subdivided where coarser), H a
// quadrature cell's outside fraction. The quadrature's errors cancel between the two terms: on a
// flat wall D is zero and the analytic plane term stands.
//
// D jumps across the middle of a thin part, where the nearest wall changes sides, and so does the
// plane term. In a level-set cell that the middle runs through, interpolating D would blur one
// jump while the other stays sharp and leave a spurious push towards the middle; there the whole
// integral, F(phi_c) N_c + D_c, which is smooth, is interpolated from the corners instead: where
// the level set is at least twice as fine as dx. On a level set at dx, whose cells are half a
// kernel wide, that interpolation is coarser than the spurious push it would remove.
#pragma once

#include "level_set.h"
#include "wendland_c2_kernel.h"

#include <vector>

namespace bodyfit
{
class MissingNeighbourIntegral
{
  public:
    MissingNeighbourIntegral(const LevelSet &level_set, const WendlandC2Kernel &kernel, Real dx);

    /** The integral of grad W over the outside within a cut-off of a point, with the level set's
     *  phi and normal there and the stencil that interpolated them (LevelSet::probe). */
    Vecd at(const LevelSet::Stencil &stencil, Real phi, const Vecd &normal) const
    {
        const bool whole = stencil.across_middle && whole_integral_across_middles_;
        Vecd sum = Vecd::Zero();
        for (int c = 0; c < LevelSet::Stencil::corners; ++c)
            if (stencil.slot[c] >= 0)
                sum += stencil.weight[c] * (whole ? nodeIntegral(stencil.slot[c]) : correction(stencil.slot[c]));
        return whole ? sum : Vecd(planeIntegral(phi) * normal + sum);
    }
    /** The same at a point, probing the level set. */
    Vecd at(const Vecd &point) const
    {
        Real phi;
        Vecd normal;
        LevelSet::Stencil stencil;
        level_set_.probe(point, phi, normal, &stencil);
        return at(stencil, phi, normal);
    }
    /** F(phi): the kernel's integral over a plane at distance |phi|. */
    Real planeIntegral(Real phi) const;
    /** Spacing of the quadrature grid. */
    Real quadratureSpacing() const { return quadrature_spacing_; }
    /** Before building one: its memory on a level set of `band_blocks` stored blocks (see
     *  LevelSet::estimatedBandBlocks) around a surface of this area, with this kernel cut-off. */
    static double estimatedMemoryBytes(double band_blocks, Real surface_area, Real level_set_spacing, Real cutoff);
    std::size_t memoryBytes() const
    {
        return correction_.capacity() * sizeof(LevelSet::StoredVector) + block_data_.capacity() * sizeof(long);
    }

  private:
    static constexpr std::size_t nodes_per_block = LevelSet::nodes_per_block;

    /** D at a stored level-set node; zero in blocks farther from the surface than a particle's cell. */
    Vecd correction(std::size_t slot) const
    {
        const long data = block_data_[slot / nodes_per_block];
        return data < 0 ? Vecd(Vecd::Zero())
                        : Vecd(correction_[data * nodes_per_block + slot % nodes_per_block].cast<Real>() *
                               inverse_storage_unit_);
    }
    Vecd nodeIntegral(std::size_t slot) const
    {
        return planeIntegral(level_set_.storedSignedDistance(slot)) * level_set_.nodeNormal(slot) + correction(slot);
    }
    void computeCorrection(const WendlandC2Kernel &kernel, Real dx);

    const LevelSet &level_set_;
    Real cutoff_;
    Real quadrature_spacing_ = 0.0;
    bool whole_integral_across_middles_;
    std::vector<Real> plane_integral_table_;         // F at equal steps over [0, cutoff]
    std::vector<long> block_data_;                   // per stored level-set block: its data, or -1
    // D (an inverse length) times the level set's storage unit, so that the float holds it for
    // any spacing a double holds; the unit is a power of two, so scaling back is exact.
    Real inverse_storage_unit_;
    std::vector<LevelSet::StoredVector> correction_; // D at the nodes of the blocks with data
};
} // namespace bodyfit
