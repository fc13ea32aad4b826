#include "level_set.h"
#include "number_text.h"
#include "bodyfit_error.h"
#include "memory_estimate.h"
#include "mesh_iterators.h"

#include <tbb/parallel_for.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <limits>

namespace bodyfit
{
namespace
{
/** Normals more than 100 degrees apart belong to opposite sides of a part, not to one edge. */
constexpr Real opposing_normals = -0.17;
/** Normals more than 60 degrees apart: also the two faces of an edge, seen from inside it. */
constexpr Real edge_normals = 0.5;

/** "%.6g": a spacing in a few characters, not std::to_string's fixed six decimals. */
Arrayi unitOffset(int axis)
{
    Arrayi e = Arrayi::Zero();
    e[axis] = 1;
    return e;
}
} // namespace

LevelSet::LevelSet(const Shape &shape, Real spacing, Real band_width, bool edges_have_middles)
    : spacing_(spacing), storage_unit_(1.0), band_width_(band_width), middle_normals_(edges_have_middles ? edge_normals : opposing_normals)
{
    if (!(spacing > 0.0) || !std::isfinite(spacing))
        throw InputError("level-set spacing must be a positive finite number");
    storage_unit_ = storageUnitOf(spacing);
    const BoundingBox box = shape.boundingBox();
    if (box.isEmpty() || !box.lower.allFinite() || !box.upper.allFinite())
        throw InputError("shape '" + shape.name() + "' has an empty or non-finite bounding box");

    const Real block_length = block_size * spacing;
    const Real block_half_diagonal = 0.5 * block_length * std::sqrt(Real(Dimensions));
    far_value_ = band_width; // nodes beyond the band are clamped to it as well
    origin_ = box.lower.array() - margin(spacing, band_width);
    const auto blocks = blocksPerAxis(box, spacing, band_width);
    // The block index covers the whole bounding box, the space between parts far apart too: that
    // is what this needs (a sparse index of the band blocks would not).
    requireMemory(blocks.prod() * index_bytes_per_block,
                  "the level set of '" + shape.name() + "' at spacing " + shortNumber(spacing) +
                      " (its block index: a flag per block of " + std::to_string(block_size) +
                      "^d nodes over the whole bounding box, the space between separate parts included)");
    if ((blocks * block_size >= double(std::numeric_limits<int>::max())).any())
        throw InputError("the level set of '" + shape.name() + "' at spacing " + shortNumber(spacing) +
                         " would need more nodes along an axis than an index holds: a larger dx, or a smaller body");
    for (int d = 0; d < Dimensions; ++d)
        number_of_blocks_[d] = static_cast<int>(blocks[d]);

    // Which blocks the surface passes near: one exact distance at each block centre.
    const std::size_t total_blocks = numberOfCells(number_of_blocks_);
    block_state_.assign(total_blocks, far_outside);
    std::vector<char> near(total_blocks, 0);
    tbb::parallel_for(std::size_t(0), total_blocks, [&](std::size_t n) {
        const Vecd centre = origin_ + (blockIndex(n).cast<Real>() + 0.5).matrix() * block_length;
        const Real distance = shape.signedDistanceWithin(centre, 1.01 * (band_width + block_half_diagonal));
        near[n] = std::abs(distance) <= band_width + block_half_diagonal;
        if (!near[n])
            block_state_[n] = distance < 0.0 ? far_inside : far_outside;
    });
    std::vector<std::size_t> &band_blocks = stored_blocks_;
    for (std::size_t n = 0; n < total_blocks; ++n)
        if (near[n])
        {
            block_state_[n] = static_cast<int>(band_blocks.size());
            band_blocks.push_back(n);
        }

    // Exact signed distance at every node of the band blocks, and the exact normal where the
    // shape knows it.
    requireMemory(double(band_blocks.size()) * nodes_per_block * bytes_per_node,
                  "the narrow band of the level set of '" + shape.name() + "'");
    phi_.resize(band_blocks.size() * nodes_per_block);
    gradient_.resize(phi_.size());
    beside_middle_.assign(phi_.size(), 0);
    const Arrayi local_nodes = Arrayi::Constant(block_size);
    const auto forEachBandNode = [&](const auto &function) {
        tbb::parallel_for(std::size_t(0), band_blocks.size(), [&](std::size_t slot) {
            const Arrayi first_node = blockIndex(band_blocks[slot]) * block_size;
            forEachIndexInBox(Arrayi::Zero(), local_nodes, [&](const Arrayi &l) {
                function(first_node + l, slot * nodes_per_block + linearCellIndex(l, local_nodes));
            });
        });
    };
    forEachBandNode([&](const Arrayi &node, std::size_t here) {
        Vecd normal;
        phi_[here] = static_cast<StoredReal>(
            shape.signedDistanceAndNormalWithin(nodePosition(node), band_width, normal) / storage_unit_);
        gradient_[here] = normal.cast<StoredReal>();
    });
    // Next to the middle of a part thinner than a few nodes, where a neighbour's nearest surface
    // is the opposite one (normals more than 100 degrees apart, or 60 where edges have middles,
    // as in interpolate()), differences of distances cancel across the middle and leave a short
    // vector that points anywhere: there the exact normal stays.
    forEachBandNode([&](const Arrayi &node, std::size_t here) {
        const Vecd exact = gradient_[here].cast<Real>();
        if (exact.squaredNorm() == 0.0)
            return;
        for (int d = 0; d < Dimensions; ++d)
            for (int side = -1; side <= 1; side += 2)
            {
                Real far_phi;
                const long other = nodeSlot(node + side * unitOffset(d), far_phi);
                if (other >= 0 && exact.dot(gradient_[other].cast<Real>()) < middle_normals_)
                    beside_middle_[here] = 1;
            }
    });
    // Elsewhere grad(phi) by central differences (one-sided across the edge of the band): smooth
    // round edges and corners, where the particles' wall model wants it.
    forEachBandNode([&](const Arrayi &node, std::size_t here) {
        if (beside_middle_[here])
            return;
        Vecd gradient;
        for (int d = 0; d < Dimensions; ++d)
        {
            Real far_phi;
            const long up = nodeSlot(node + unitOffset(d), far_phi);
            const long down = nodeSlot(node - unitOffset(d), far_phi);
            if (up >= 0 && down >= 0)
                gradient[d] = Real(phi_[up] - phi_[down]) * storage_unit_ / (2.0 * spacing_);
            else if (up >= 0)
                gradient[d] = Real(phi_[up] - phi_[here]) * storage_unit_ / spacing_;
            else if (down >= 0)
                gradient[d] = Real(phi_[here] - phi_[down]) * storage_unit_ / spacing_;
            else
                gradient[d] = 0.0;
        }
        gradient_[here] = gradient.cast<StoredReal>();
    });
}

Arrayi LevelSet::blockIndex(std::size_t linear) const
{
    Arrayi b;
    for (int d = Dimensions - 1; d >= 0; --d)
    {
        b[d] = static_cast<int>(linear % number_of_blocks_[d]);
        linear /= number_of_blocks_[d];
    }
    return b;
}

Arrayi LevelSet::firstNodeOfStoredBlock(std::size_t block) const
{
    return blockIndex(stored_blocks_[block]) * block_size;
}

Real LevelSet::nodeSignedDistance(const Arrayi &node) const
{
    Real far_phi;
    const long slot = nodeSlot(node, far_phi);
    return slot >= 0 ? storedSignedDistance(slot) : far_phi;
}

Vecd LevelSet::nodeNormal(std::size_t slot) const
{
    const Vecd gradient = gradient_[slot].cast<Real>();
    const Real norm = gradient.norm();
    return norm > 0.0 ? Vecd(gradient / norm) : Vecd(Vecd::Zero());
}

bool LevelSet::locateCell(const Vecd &point, Arrayi &cell, Vecd &weight) const
{
    const Vecd scaled = (point - origin_) / spacing_;
    for (int d = 0; d < Dimensions; ++d)
    {
        const Real floor_value = std::floor(scaled[d]);
        if (!(floor_value >= 0.0) || floor_value >= Real(number_of_blocks_[d] * block_size - 1))
            return false;
        cell[d] = static_cast<int>(floor_value);
        weight[d] = scaled[d] - floor_value;
    }
    return true;
}

Real LevelSet::cornerNode(const Arrayi &cell, const Vecd &weight, int corner, Arrayi &node)
{
    node = cell;
    Real w = 1.0;
    for (int d = 0; d < Dimensions; ++d)
    {
        const int bit = (corner >> d) & 1;
        node[d] += bit;
        w *= bit ? weight[d] : 1.0 - weight[d];
    }
    return w;
}

bool LevelSet::stencil(const Vecd &point, Stencil &stencil) const
{
    Arrayi cell;
    if (!locateCell(point, cell, stencil.fraction))
    {
        // Outside the mesh (or NaN): far outside the shape by construction.
        for (int corner = 0; corner < Stencil::corners; ++corner)
        {
            stencil.slot[corner] = -1;
            stencil.weight[corner] = 0.0;
            stencil.phi[corner] = far_value_;
        }
        stencil.across_middle = false;
        return false;
    }
    Arrayi nodes[Stencil::corners];
    for (int corner = 0; corner < Stencil::corners; ++corner)
        stencil.weight[corner] = cornerNode(cell, stencil.fraction, corner, nodes[corner]);
    bool beside_middle = false;
    const Arrayi block = cell / block_size, local = cell - block * block_size;
    const int state = block_state_[linearCellIndex(block, number_of_blocks_)];
    if ((local < block_size - 1).all())
    {
        // Most cells lie within one block: one lookup serves every corner, whose slots are the
        // lower corner's plus a fixed offset each (or none, in a block far from the surface).
        const long lower = static_cast<long>(state) * nodes_per_block +
                           static_cast<long>(linearCellIndex(local, Arrayi::Constant(block_size)));
        const Real far_phi = state == far_inside ? -far_value_ : far_value_;
        for (int corner = 0; corner < Stencil::corners; ++corner)
        {
            long offset = 0;
            for (int d = 0; d < Dimensions; ++d)
                offset = offset * block_size + ((corner >> d) & 1);
            stencil.slot[corner] = state >= 0 ? lower + offset : -1;
            stencil.phi[corner] = state >= 0 ? storedSignedDistance(lower + offset) : far_phi;
            beside_middle = beside_middle || (state >= 0 && beside_middle_[lower + offset]);
        }
    }
    else
        for (int corner = 0; corner < Stencil::corners; ++corner)
        {
            const long slot = nodeSlot(nodes[corner], stencil.phi[corner]);
            stencil.slot[corner] = slot;
            if (slot >= 0)
            {
                stencil.phi[corner] = storedSignedDistance(slot);
                beside_middle = beside_middle || beside_middle_[slot];
            }
        }
    stencil.across_middle = false;
    if (beside_middle)
        for (int c = 0; c < Stencil::corners && !stencil.across_middle; ++c)
            for (int k = c + 1; k < Stencil::corners && !stencil.across_middle; ++k)
                stencil.across_middle = stencil.slot[c] >= 0 && stencil.slot[k] >= 0 &&
                                        gradient_[stencil.slot[c]].dot(gradient_[stencil.slot[k]]) < middle_normals_;
    return true;
}

long LevelSet::nodeSlot(const Arrayi &node, Real &far_phi) const
{
    far_phi = far_value_;
    const Arrayi block = node / block_size;
    if ((node < 0).any() || (block >= number_of_blocks_).any())
        return -1;
    const int state = block_state_[linearCellIndex(block, number_of_blocks_)];
    if (state < 0)
    {
        far_phi = state == far_inside ? -far_value_ : far_value_;
        return -1;
    }
    const Arrayi local = node - block * block_size;
    return static_cast<long>(state) * nodes_per_block +
           static_cast<long>(linearCellIndex(local, Arrayi::Constant(block_size)));
}

void LevelSet::interpolate(const Vecd &point, Real *phi, Vecd *gradient, Stencil *used) const
{
    constexpr int corners = Stencil::corners;
    Stencil local;
    Stencil &stencil = used ? *used : local;
    const bool in_mesh = this->stencil(point, stencil);
    const long *corner_slot = stencil.slot;
    const Real *corner_weight = stencil.weight;
    const Vecd &weight = stencil.fraction;
    bool all_stored = in_mesh;
    Real interpolated_phi = in_mesh ? 0.0 : far_value_;
    Vecd interpolated_gradient = Vecd::Zero();
    for (int c = 0; c < corners && in_mesh; ++c)
    {
        all_stored = all_stored && corner_slot[c] >= 0;
        interpolated_phi += corner_weight[c] * stencil.phi[c];
        if (corner_slot[c] >= 0)
            interpolated_gradient += corner_weight[c] * gradient_[corner_slot[c]].cast<Real>();
    }

    // Inside, in a cell that the middle of a thin part (where the nearest surface changes sides)
    // runs through, corners on its two sides have opposing normals (more than 100 degrees apart;
    // a right-angled edge is left to interpolation unless edges have middles), and interpolating
    // across blurs phi and turns the normal anywhere. There phi is the largest of the corners'
    // planes, phi_c + N_c . (x - x_c), as the distance to the nearer side is, and the normal that
    // side's.
    // Interpolation overestimates phi there (phi is convex across the middle), so a larger
    // largest plane means no such middle: near a concave edge, where a face's plane runs on
    // through the body, interpolation is the better answer. This holds where interpolation says
    // outside too: in a part thinner than a cell, whose nodes lie outside it, interpolation gives
    // phi >= 0 for points well inside, and switching to it at phi = 0 made phi jump by 0.2 dx
    // within 0.01 dx, and bounding threw the particle half a dx.
    if (stencil.across_middle && all_stored)
    {
        Vecd corner_gradient[corners];
        for (int c = 0; c < corners; ++c)
            corner_gradient[c] = gradient_[corner_slot[c]].cast<Real>();
        int nearest_side = 0;
        Real largest_plane = -std::numeric_limits<Real>::max();
        for (int c = 0; c < corners; ++c)
        {
            Vecd offset;
            for (int d = 0; d < Dimensions; ++d)
                offset[d] = (weight[d] - ((c >> d) & 1)) * spacing_;
            const Real plane = stencil.phi[c] + corner_gradient[c].dot(offset);
            if (plane > largest_plane)
            {
                largest_plane = plane;
                nearest_side = c;
            }
        }
        if (largest_plane < interpolated_phi)
        {
            interpolated_phi = largest_plane;
            interpolated_gradient.setZero();
            for (int c = 0; c < corners; ++c)
                if (corner_gradient[c].dot(corner_gradient[nearest_side]) > 0.0)
                    interpolated_gradient += corner_weight[c] * corner_gradient[c];
        }
    }
    // Elsewhere phi is smooth, and interpolation's error, h^2/8 times its curvature at the middle
    // of a cell, is a bias: on a convex surface phi is overestimated, and bounding to the
    // interpolated -dx/2 put the surface layer that much deeper. The second-order term takes it out,
    // in 3-D: on 2-D polygons it gains nothing measurable, and it moves the body-fitted particles of
    // the 2-D fluid cases whose checks were set on the plain interpolation (see the commit message).
    // Where phi bends too fast for the quadratic model (sharp edges and corners, curvature radii
    // under a few cells), interpolation errs by a good part of a cell, and the exact shape's
    // distance takes over as the model fades, within the reach that bounding works in. Not for a
    // caller that interpolates per-node fields with the stencil: those were made from the nodes'
    // phi and agree with its interpolation.
    else if (Dimensions == 3 && all_stored)
    {
        Real model_fails;
        interpolated_phi -= secondOrderCorrection(stencil, model_fails);
        if (model_fails > 0.0 && exact_shape_ && !used && interpolated_phi > -exact_reach_)
        {
            const Real exact = exact_shape_->signedDistanceWithin(point, band_width_);
            interpolated_phi += model_fails * (exact - interpolated_phi);
        }
    }
    if (phi)
        *phi = interpolated_phi;
    if (gradient)
        *gradient = interpolated_gradient;
}

void LevelSet::useExactDistanceWhereSharp(const Shape &exact_shape, Real reach)
{
    exact_shape_ = &exact_shape;
    exact_reach_ = reach;
}

Real LevelSet::secondOrderCorrection(const Stencil &stencil, Real &model_fails) const
{
    // Multilinear interpolation of f errs by sum_d w_d (1 - w_d) h^2 f_dd / 2; f_dd from the
    // difference of the nodes' differenced gradients along each edge of the cell. The quadratic
    // model holds where phi bends slowly across a cell: it is taken in full where h |f_dd| is
    // below 1/8 (a radius of curvature over 8 cells) and faded out by 1/4; nearer an edge or a
    // corner, where differences of gradients are no curvature, phi is left as interpolated.
    Real correction = 0.0, bend = 0.0;
    for (int d = 0; d < Dimensions; ++d)
    {
        Real jump = 0.0;
        for (int c = 0; c < Stencil::corners; ++c)
            if ((c >> d) & 1)
                jump += gradient_[stencil.slot[c]][d] - gradient_[stencil.slot[c & ~(1 << d)]][d];
        jump /= Stencil::corners / 2; // h f_dd
        const Real w = stencil.fraction[d];
        correction += 0.5 * w * (1.0 - w) * spacing_ * jump;
        bend = std::max(bend, std::abs(jump));
    }
    const Real full = 0.125, none = 0.25;
    const Real holds = std::clamp((none - bend) / (none - full), Real(0), Real(1));
    model_fails = 1.0 - holds;
    return correction * holds;
}

Real LevelSet::probeSignedDistance(const Vecd &point) const
{
    Real phi;
    interpolate(point, &phi, nullptr);
    return phi;
}

Vecd LevelSet::probeNormal(const Vecd &point) const
{
    Vecd gradient;
    interpolate(point, nullptr, &gradient);
    const Real norm = gradient.norm();
    return norm > 0.0 ? Vecd(gradient / norm) : Vecd(Vecd::Zero());
}

void LevelSet::probe(const Vecd &point, Real &phi, Vecd &normal, Stencil *stencil) const
{
    Vecd gradient;
    interpolate(point, &phi, &gradient, stencil);
    const Real norm = gradient.norm();
    normal = norm > 0.0 ? Vecd(gradient / norm) : Vecd(Vecd::Zero());
}

Real LevelSet::distanceToOppositeSurface(const Vecd &point, const Vecd &normal, Real max_distance) const
{
    const Real step = 0.5 * spacing_;
    // phi lies within [-far, far] and falls by at least half a step at every step the walk goes on,
    // so it stops within 4 far / step + 1 steps; the bound holds whatever max_distance or phi is.
    const long step_limit = static_cast<long>(std::min(4.0 * far_value_ / step, 1.0e6)) + 2;
    Real previous = probeSignedDistance(point);
    long steps = 0;
    for (Real s = step; s <= max_distance && steps < step_limit; s += step, ++steps)
    {
        const Real phi = probeSignedDistance(point - s * normal);
        // Past the middle, or along it (phi falls by less than half the step: the normal runs
        // along a ridge of depth): the far surface is as far beyond it as its depth.
        if (phi > previous - 0.5 * step)
        {
            const Real middle = s - 0.5 * step;
            return std::min(max_distance, middle - std::min(previous, phi));
        }
        previous = phi;
    }
    return max_distance;
}

Eigen::Array<double, Dimensions, 1> LevelSet::blocksPerAxis(const BoundingBox &box, Real spacing, Real band_width)
{
    const Eigen::Array<double, Dimensions, 1> extent = box.size().array() + 2.0 * margin(spacing, band_width);
    return (extent / (block_size * spacing)).ceil() + 1.0;
}

double LevelSet::estimatedBandBlocks(const BoundingBox &box, Real surface_area, Real spacing, Real band_width)
{
    // A block is in the band when its centre lies within the band plus its half-diagonal of the
    // surface: as many blocks as centres fit in a shell that thick on either side.
    const double block_length = block_size * spacing;
    const double half_diagonal = 0.5 * block_length * std::sqrt(double(Dimensions));
    const double shell_thickness = 2.0 * (band_width + half_diagonal);
    return std::min(blocksPerAxis(box, spacing, band_width).prod(),
                    surface_area * shell_thickness / std::pow(block_length, Dimensions));
}

double LevelSet::estimatedMemoryBytes(const BoundingBox &box, Real surface_area, Real spacing, Real band_width)
{
    const double bytes = blocksPerAxis(box, spacing, band_width).prod() * index_bytes_per_block +
                         estimatedBandBlocks(box, surface_area, spacing, band_width) *
                             (nodes_per_block * bytes_per_node + sizeof(std::size_t));
    return std::isfinite(bytes) ? bytes : std::numeric_limits<double>::infinity();
}

std::size_t LevelSet::memoryBytes() const
{
    return block_state_.capacity() * sizeof(int) + stored_blocks_.capacity() * sizeof(std::size_t) +
           phi_.capacity() * sizeof(StoredReal) +
           gradient_.capacity() * sizeof(StoredVector) + beside_middle_.capacity();
}
} // namespace bodyfit
