// The mirror image of a fluid in a symmetry plane: a second fluid body of ghost particles, the
// images of the fluid's particles within the kernel's reach of the plane, each with its source's
// mass, density, pressure and volume and its mirrored position and velocity. In the fluid's
// contact relation it is another fluid of the same material, for which every fluid term's
// two-phase form is the single-phase one, so a particle near the plane sees what it would see in
// the whole set-up: half the particles compute the flow of all of them. The images are chosen
// again whenever the fluid's neighbour lists are rebuilt and take their sources' state before
// every sweep that reads it (FluidTimeStepper::addMirror). The images carry a kernel gradient
// correction matrix, the identity unless the fluid has one, whose image they then take: the
// corrected pressure term is exact across the plane only with the image's own matrix.
#pragma once

#include "symmetry_plane.h"

#include <vector>

namespace bodyfit
{
class FluidMirror
{
  public:
    /** images: a body of the same system and smoothing length, with no particles of its own; it
     *  gets the fluid's material. Throws InputError for a fluid particle beyond the plane, an
     *  images body with particles or another smoothing length, or a domain that does not reach
     *  the kernel's reach beyond the plane. */
    FluidMirror(SPHBody &fluid, SPHBody &images, const SymmetryPlane &plane);

    /** The images of the particles now within the cut-off (plus the fluid's neighbour skin) of
     *  the plane, with their state: after the fluid's lists were rebuilt or its particles
     *  reordered. */
    void selectImages();
    /** Every image takes its source's state now, and the images' cell-linked list is rebuilt;
     *  the images are chosen again first if the fluid's particles were reordered or removed. */
    void update();

    SPHBody &fluid() { return fluid_; }
    SPHBody &images() { return images_; }
    const SymmetryPlane &plane() const { return plane_; }

  private:
    SPHBody &fluid_, &images_;
    SymmetryPlane plane_;
    std::vector<std::size_t> sources_;
    std::size_t sources_ordering_ = 0; // the fluid's particle ordering the sources index
    const std::vector<Real> &mass_, &rho_, &p_;
    const std::vector<Vecd> &vel_;
    std::vector<Real> &image_mass_, &image_rho_, &image_p_;
    std::vector<Vecd> &image_vel_;
    std::vector<Matd> &image_correction_;
    const std::vector<Matd> *correction_ = nullptr; // the fluid's, once it has one
};
} // namespace bodyfit
