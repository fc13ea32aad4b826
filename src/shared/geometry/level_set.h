// Signed distance phi (negative inside) sampled on a Cartesian node mesh, but stored only in
// blocks of nodes near the surface: a block whose centre is farther from the surface than the
// band plus its own half-diagonal keeps one flag (far inside / far outside) instead of data, so
// memory grows with the surface area. phi and the normal N = grad(phi)/|grad(phi)| are
// interpolated multilinearly from the nodes (phi with a second-order term for its curvature, see
// secondOrderCorrection()), except in the cells that the middle of a thin part
// runs through: there they are those of the nearer side (see interpolate()), so a part down to
// one node across keeps the right normal on either side of its middle.
#pragma once

#include "base_data_type.h"
#include "bounding_box.h"
#include "shape.h"

#include <cmath>
#include <vector>

namespace bodyfit
{
class LevelSet
{
  public:
    /** Nodes per block edge; small blocks hug the surface tightly. */
    static constexpr int block_size = 4;
    static constexpr std::size_t nodes_per_block = [] {
        std::size_t n = 1;
        for (int d = 0; d < Dimensions; ++d)
            n *= block_size;
        return n;
    }();
    /** Nodal values are kept in single precision: within the band their error (1e-7 of the band
     *  width) is far below the interpolation error, and the band takes half the memory. phi is
     *  stored in units of storageUnit() (a power of two near the spacing), so that no length a
     *  double holds overflows or underflows a float, and scaling by it is exact. */
    using StoredReal = float;
    using StoredVector = Eigen::Matrix<float, Dimensions, 1>;
    static constexpr std::size_t bytes_per_node = sizeof(StoredReal) + sizeof(StoredVector) + 1;

    /** Samples shape.signedDistance() at the nodes of every block within band_width of the
     *  surface; spacing is the node distance (dx, or dx/2 to resolve thinner features).
     *  With edges_have_middles, the bisector inside a convex edge (normals more than 60 degrees
     *  apart) is a middle too, not only that between opposite sides (100 degrees): interpolating
     *  across it overestimates phi, by 0.28 dx at the axis of a 3 dx square beam turned 45 degrees
     *  to the nodes at dx/2. At nodes as coarse as dx, though, the smooth differenced normals
     *  along an edge serve the particles' wall model better than the faces' own. */
    LevelSet(const Shape &shape, Real spacing, Real band_width, bool edges_have_middles = false);

    /** From now on phi at points within `reach` inside the surface (and everywhere outside it)
     *  is the exact shape's distance where the quadratic model of phi fails (see
     *  secondOrderCorrection()): at sharp edges and corners, and blended in as the model fades.
     *  probe() with a stencil still interpolates, as the per-node fields interpolated with the
     *  stencil do (see MissingNeighbourIntegral). The shape must outlive the level set. */
    void useExactDistanceWhereSharp(const Shape &exact_shape, Real reach);

    Real probeSignedDistance(const Vecd &point) const;
    /** Unit outward normal; zero far from the surface where phi is flat. */
    Vecd probeNormal(const Vecd &point) const;
    struct Stencil;
    /** phi and the normal; `stencil`, if given, gets the nodes that interpolated them. */
    void probe(const Vecd &point, Real &phi, Vecd &normal, Stencil *stencil = nullptr) const;
    /** Distance from an inside point to the surface on the far side of the part it is in, along
     *  -normal, found by walking inward until phi falls by less than half the walk's step (the
     *  middle of the part, or a ridge of depth the walk runs along): the distance to the middle
     *  plus the depth there. max_distance if farther than that. */
    Real distanceToOppositeSurface(const Vecd &point, const Vecd &normal, Real max_distance) const;

    Real spacing() const { return spacing_; }
    /** The power of two nearest below the spacing: stored phi is phi / storageUnit(). Fields of
     *  lengths kept per node by other classes use it too (see MissingNeighbourIntegral). */
    Real storageUnit() const { return storage_unit_; }
    /** The power of two at or below a positive finite length. */
    static Real storageUnitOf(Real length) { return std::ldexp(Real(1), std::ilogb(length)); }
    Real bandWidth() const { return band_width_; }
    std::size_t numberOfBlocks() const { return block_state_.size(); }
    std::size_t numberOfBandBlocks() const { return phi_.size() / nodes_per_block; }
    std::size_t memoryBytes() const;
    /** Before building one: the memory of a level set of a surface of this area (in 2-D, this
     *  length) in this box, as the constructor lays it out (the block index over the whole box,
     *  data for the blocks within the band), with the band blocks estimated as the surface times
     *  the band's thickness. No overflow for any finite box. */
    static double estimatedMemoryBytes(const BoundingBox &box, Real surface_area, Real spacing, Real band_width);
    /** The band blocks of that estimate. */
    static double estimatedBandBlocks(const BoundingBox &box, Real surface_area, Real spacing, Real band_width);

    // Fields of one value per stored node, kept by other classes (see MissingNeighbourIntegral).
    std::size_t numberOfStoredNodes() const { return phi_.size(); }
    /** Index of the first node of the stored block in data slot `block`. */
    Arrayi firstNodeOfStoredBlock(std::size_t block) const;
    /** Data slot of a node, or -1 with phi set to the far value when its block holds none. */
    long nodeSlot(const Arrayi &node, Real &far_phi) const;
    /** phi at a node: its stored value, or the far value beyond the band. */
    Real nodeSignedDistance(const Arrayi &node) const;
    /** Unit normal at a stored node (zero where undefined). */
    Vecd nodeNormal(std::size_t slot) const;
    Vecd nodePosition(const Arrayi &node) const { return origin_ + node.cast<Real>().matrix() * spacing_; }
    /** The nodes and multilinear weights that interpolate at a point, for per-node fields. */
    struct Stencil
    {
        static constexpr int corners = 1 << Dimensions;
        long slot[corners];   // -1 where the node is not stored
        Real weight[corners]; // all zero outside the mesh
        Real phi[corners];    // the node's phi, or the far value where not stored
        Vecd fraction;        // of the point across the cell
        bool across_middle;   // the cell holds the middle of a thin part (or, if edges have middles,
                              // the inside of an edge): corners' normals oppose
    };
    /** False outside the mesh. */
    bool stencil(const Vecd &point, Stencil &stencil) const;
    /** Corner `corner` of the cell whose lower node is `cell`, and its multilinear weight for a
     *  point at `fraction` across the cell. */
    static Real cornerNode(const Arrayi &cell, const Vecd &fraction, int corner, Arrayi &node);
    Real storedSignedDistance(std::size_t slot) const { return Real(phi_[slot]) * storage_unit_; }

  private:
    /** The index's state, and a flag while the band is found. */
    static constexpr double index_bytes_per_block = sizeof(int) + 1.0;
    /** The nodes reach this far beyond the shape's box: the band and two nodes. */
    static Real margin(Real spacing, Real band_width) { return band_width + 2.0 * spacing; }
    static constexpr int far_outside = -1;
    static constexpr int far_inside = -2;

    void interpolate(const Vecd &point, Real *phi, Vecd *gradient, Stencil *stencil = nullptr) const;
    /** The error of multilinear interpolation in the stencil's cell, sum_d w_d (1 - w_d) h^2
     *  phi_dd / 2, with phi_dd from the nodes' gradients along the cell's edges; model_fails is
     *  0 where the quadratic model holds, rising to 1 where it is left out. */
    Real secondOrderCorrection(const Stencil &stencil, Real &model_fails) const;
    /** The cell holding a point and the point's fractions across it; false outside the mesh. */
    bool locateCell(const Vecd &point, Arrayi &cell, Vecd &weight) const;
    Arrayi blockIndex(std::size_t linear) const;
    /** Blocks per axis over a shape's box as the constructor lays them, in double. */
    static Eigen::Array<double, Dimensions, 1> blocksPerAxis(const BoundingBox &box, Real spacing, Real band_width);

    Vecd origin_;
    Real spacing_;
    Real storage_unit_;
    Real band_width_;
    Real middle_normals_; // cosine below which two nodes' normals lie on two sides of a middle
    Real far_value_;
    Arrayi number_of_blocks_;
    std::vector<int> block_state_; // far_outside, far_inside, or the index of the block's data
    std::vector<std::size_t> stored_blocks_; // linear block index of each data slot
    std::vector<StoredReal> phi_;
    std::vector<StoredVector> gradient_;
    std::vector<char> beside_middle_; // the node's neighbour lies across the middle of a part
    const Shape *exact_shape_ = nullptr; // see useExactDistanceWhereSharp()
    Real exact_reach_ = 0.0;
};
} // namespace bodyfit
