#include "fluid_force_on_solid.h"
#include "wall_pair_force.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace bodyfit
{
namespace
{
Eigen::Vector3d asVector3(const Vecd &v)
{
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int d = 0; d < Dimensions; ++d)
        out[d] = v[d];
    return out;
}
} // namespace

FluidForceOnSolid::FluidForceOnSolid(SPHBody &solid, SPHBody &fluid)
    : solid_(solid), fluid_(fluid), contact_(solid, {&fluid}),
      mu_(fluid.material<WeaklyCompressibleFluid>().viscosity()),
      pressure_force_(solid.particles().registerVariable<Vecd>("PressureForceFromFluid", Vecd::Zero())),
      viscous_force_(solid.particles().registerVariable<Vecd>("ViscousForceFromFluid", Vecd::Zero()))
{
    const std::string who = "FluidForceOnSolid";
    fluid.particles().getVariable<Real>("Pressure", who);
    fluid.particles().getVariable<Real>("Density", who);
    fluid.particles().getVariable<Vecd>("Velocity", who);
    fluid.particles().getVariable<Vecd>("PriorAcceleration", who);
}

FluidForceOnSolid::FluidForceOnSolid(BodyPart &solid_part, SPHBody &fluid)
    : FluidForceOnSolid(solid_part.body(), fluid)
{
    part_ = &solid_part;
}

FluidLoad FluidForceOnSolid::measure(const Vecd &torque_point)
{
    const BaseParticles &fp = fluid_.particles();
    const auto &p = fp.getVariable<Real>("Pressure");
    const auto &rho = fp.getVariable<Real>("Density");
    const auto &volume = fp.volumes();
    const auto &v = fp.getVariable<Vecd>("Velocity");
    const auto &prior = fp.getVariable<Vecd>("PriorAcceleration");
    BaseParticles &sp = solid_.particles();
    const auto &solid_positions = sp.positions();
    const auto &solid_volumes = sp.volumes();
    const ParticleVariable<Vecd> *wall_velocity = sp.hasVariable<Vecd>("Velocity") ? &sp.getVariable<Vecd>("Velocity") : nullptr;
    const ParticleVariable<Vecd> *wall_acceleration =
        sp.hasVariable<Vecd>("Acceleration") ? &sp.getVariable<Vecd>("Acceleration") : nullptr;
    const WendlandC2Kernel &kernel = fluid_.kernel();
    const Real h = kernel.smoothingLength();

    auto forceOn = [&](std::size_t j) {
        const Vecd a_w = wall_acceleration ? (*wall_acceleration)[j] : Vecd::Zero();
        const Vecd v_w = wall_velocity ? (*wall_velocity)[j] : Vecd::Zero();
        const Real V_j = solid_volumes[j];
        Vecd pressure = Vecd::Zero(), viscous = Vecd::Zero();
        contact_.forEachNeighbor(0, j, [&](std::size_t i, const Vecd &r_ji, Real distance) {
            // The pair seen from the wall: e_ij points from the wall particle j to the fluid's i.
            const Vecd e_ij = -r_ji / distance;
            const Real dW = kernel.dW(distance);
            const Real p_wall = wallPressure(p[i], rho[i], prior[i], a_w, e_ij, distance);
            pressure -= wallPressurePairForce(p[i], p_wall, volume[i], V_j, dW, e_ij);
            if (mu_ > 0.0)
                viscous -= wallViscousPairForce(mu_, v[i], v_w, distance, h, volume[i], V_j, dW);
        });
        pressure_force_[j] = pressure * pressure_scale_;
        viscous_force_[j] = viscous;
    };
    if (part_)
    {
        const auto &indices = part_->particleIndices();
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, indices.size()), [&](const auto &range) {
            for (std::size_t k = range.begin(); k != range.end(); ++k)
                forceOn(indices[k]);
        });
    }
    else
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sp.size()), [&](const auto &range) {
            for (std::size_t j = range.begin(); j != range.end(); ++j)
                forceOn(j);
        });

    // Summed in index order, so the result does not depend on the thread count.
    FluidLoad load;
    auto add = [&](std::size_t j) {
        load.pressure_force += pressure_force_[j];
        load.viscous_force += viscous_force_[j];
        load.torque += asVector3(solid_positions[j] - torque_point).cross(asVector3(pressure_force_[j] + viscous_force_[j]));
    };
    if (part_)
        for (std::size_t j : part_->particleIndices())
            add(j);
    else
        for (std::size_t j = 0; j < sp.size(); ++j)
            add(j);
    return load;
}
} // namespace bodyfit
