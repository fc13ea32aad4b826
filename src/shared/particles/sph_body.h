// A body: a shape seen through its level set, the particles that fill it and the kernel they
// interact with (h = 1.05 dx unless the case says otherwise).
#pragma once

#include "base_particles.h"
#include "level_set_shape.h"
#include "sph_system.h"
#include "wendland_c2_kernel.h"

#include <memory>

namespace bodyfit
{
class SPHBody
{
  public:
    /** Throws InputError when the shape does not fit in the system's domain. */
    SPHBody(const SPHSystem &system, const std::string &name, std::shared_ptr<const LevelSetShape> shape,
            Real h_ratio = WendlandC2Kernel::default_h_ratio);

    const std::string &name() const { return name_; }
    const SPHSystem &system() const { return system_; }
    const LevelSetShape &shape() const { return *shape_; }
    Real dx() const { return system_.referenceSpacing(); }
    const WendlandC2Kernel &kernel() const { return kernel_; }
    BaseParticles &particles() { return particles_; }
    const BaseParticles &particles() const { return particles_; }

  private:
    const SPHSystem &system_;
    std::string name_;
    std::shared_ptr<const LevelSetShape> shape_;
    WendlandC2Kernel kernel_;
    BaseParticles particles_;
};
} // namespace bodyfit
