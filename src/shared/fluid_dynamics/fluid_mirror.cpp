#include "fluid_mirror.h"
#include "number_text.h"
#include "weakly_compressible_fluid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <sstream>

namespace bodyfit
{
namespace
{
/** The fluid's particles, checked to lie in front of the plane, and the images body checked. */
SPHBody &checkedImages(SPHBody &fluid, SPHBody &images, const SymmetryPlane &plane)
{
    plane.check();
    fluid.material<WeaklyCompressibleFluid>();
    if (&images.system() != &fluid.system() || images.particles().size() != 0 ||
        images.kernel().smoothingLength() != fluid.kernel().smoothingLength())
        throw InputError("mirror of fluid '" + fluid.name() + "': body '" + images.name() +
                         "' must be of the same system and smoothing length, with no particles of its own");
    const Real reach = fluid.kernel().cutoffRadius() + fluid.cellLinkedList().skin();
    const BoundingBox &domain = fluid.system().domain();
    const Real beyond = plane.side > 0.0 ? plane.at - domain.lower[plane.axis] : domain.upper[plane.axis] - plane.at;
    if (!(beyond >= reach))
        throw InputError("mirror of fluid '" + fluid.name() + "': the domain reaches " + shortNumber(beyond) +
                         " beyond the symmetry plane " + plane.text() + ", less than the kernel's reach " + shortNumber(reach) +
                         " that the fluid's image needs");
    const auto &positions = fluid.particles().positions();
    for (std::size_t i = 0; i < positions.size(); ++i)
        if (!(plane.distance(positions[i]) >= 0.0))
        {
            std::ostringstream message;
            message << "fluid '" << fluid.name() << "': particle " << i << " at (" << positions[i].transpose()
                    << ") lies beyond the symmetry plane " << plane.text() << ": the set-up must keep one side of it";
            throw InputError(message.str());
        }
    images.setMaterial(fluid.sharedMaterial());
    return images;
}
} // namespace

FluidMirror::FluidMirror(SPHBody &fluid, SPHBody &images, const SymmetryPlane &plane)
    : fluid_(fluid), images_(checkedImages(fluid, images, plane)), plane_(plane),
      mass_(fluid.particles().getVariable<Real>("Mass", "FluidMirror")),
      rho_(fluid.particles().getVariable<Real>("Density", "FluidMirror")),
      p_(fluid.particles().getVariable<Real>("Pressure", "FluidMirror")),
      vel_(fluid.particles().getVariable<Vecd>("Velocity", "FluidMirror")),
      image_mass_(images.particles().registerVariable<Real>("Mass", 0.0)),
      image_rho_(images.particles().registerVariable<Real>("Density", 0.0)),
      image_p_(images.particles().registerVariable<Real>("Pressure", 0.0)),
      image_vel_(images.particles().registerVariable<Vecd>("Velocity", Vecd::Zero())),
      image_correction_(images.particles().registerVariable<Matd>("KernelGradientCorrection", Matd::Identity()))
{
    selectImages();
}

void FluidMirror::selectImages()
{
    const auto &positions = fluid_.particles().positions();
    const Real reach = fluid_.kernel().cutoffRadius() + fluid_.cellLinkedList().skin();
    sources_.clear();
    for (std::size_t i = 0; i < positions.size(); ++i)
        if (plane_.distance(positions[i]) < reach)
            sources_.push_back(i);
    sources_ordering_ = fluid_.particles().ordering();
    images_.particles().resize(sources_.size());
    update();
}

void FluidMirror::update()
{
    if (fluid_.particles().ordering() != sources_ordering_)
        return selectImages();
    // The fluid's correction is registered by its stepper, after this mirror was made.
    if (!correction_ && fluid_.particles().hasVariable<Matd>("KernelGradientCorrection"))
        correction_ = &fluid_.particles().getVariable<Matd>("KernelGradientCorrection", "FluidMirror");
    const auto &positions = fluid_.particles().positions();
    const auto &volume = fluid_.particles().volumes();
    auto &image_positions = images_.particles().positions();
    auto &image_volume = images_.particles().volumes();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sources_.size(), 1024), [&](const tbb::blocked_range<std::size_t> &range) {
        for (std::size_t k = range.begin(); k != range.end(); ++k)
        {
            const std::size_t i = sources_[k];
            image_positions[k] = plane_.mirrorPoint(positions[i]);
            image_vel_[k] = plane_.mirrorVector(vel_[i]);
            image_mass_[k] = mass_[i], image_rho_[k] = rho_[i], image_p_[k] = p_[i], image_volume[k] = volume[i];
            if (correction_)
                image_correction_[k] = plane_.mirrorTensor((*correction_)[i]);
        }
    });
    // Images of particles that have left the domain fall in its boundary cells; the fluid drops
    // their sources at its next rebuild, when the images are chosen again.
    images_.cellLinkedList().build(image_positions);
}
} // namespace bodyfit
