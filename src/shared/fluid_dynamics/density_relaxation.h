// The second half of the Riemann-based integration (continuity): the position completes its step,
// the interface velocities of the acoustic Riemann solver give the density change rate (a wall
// particle's velocity mirrors the fluid's about its own; another fluid's particle meets it at the
// two-phase interface velocity, TwoPhaseRiemannSolver), and the velocity jump's dissipation
// becomes the acceleration the next first half starts from. The density then completes the step.
// gradient_scale multiplies the velocity divergence: the first half's pressure-term scale, so
// that the pressure forces' work stays what the elastic energy loses. limited_dissipation: the
// Riemann solver's limiter on the velocity jump's dissipation (AcousticRiemannSolver).
#pragma once

#include "fluid_interaction.h"
#include "riemann_solver.h"

namespace bodyfit
{
class DensityRelaxationRiemann : public FluidInteraction
{
  public:
    DensityRelaxationRiemann(InnerRelation &inner, ContactRelation &contact,
                             Real gradient_scale = 1.0, bool limited_dissipation = true)
        : FluidInteraction(inner, contact, "DensityRelaxationRiemann"), riemann_(fluid_, limited_dissipation),
          gradient_scale_(gradient_scale),
          rho_(particles_.getVariable<Real>("Density", "DensityRelaxationRiemann")),
          drho_dt_(particles_.getVariable<Real>("DensityChangeRate", "DensityRelaxationRiemann")),
          mass_(particles_.getVariable<Real>("Mass", "DensityRelaxationRiemann")), volume_(particles_.volumes()),
          pos_(particles_.positions()), vel_(particles_.getVariable<Vecd>("Velocity", "DensityRelaxationRiemann")),
          acc_(particles_.getVariable<Vecd>("Acceleration", "DensityRelaxationRiemann"))
    {
        for (const FluidContact &other : fluids_)
            two_phase_.emplace_back(fluid_, other.material, limited_dissipation);
    }
    explicit DensityRelaxationRiemann(ComplexRelation &complex, Real gradient_scale = 1.0,
                                      bool limited_dissipation = true)
        : DensityRelaxationRiemann(complex.inner(), complex.contact(), gradient_scale, limited_dissipation) {}

    void initialization(std::size_t i, Real dt) { pos_[i] += vel_[i] * dt * 0.5; }

    void interaction(std::size_t i, Real)
    {
        const Vecd v_i = vel_[i];
        const Rates inner = inner_.sumOverNeighbors(i, Rates{}, [&](std::size_t j, const Vecd &r_ij, Real r) {
            const Real dW_V_over_r = kernel_.dWOverR(r) * volume_[j]; // dW/dr V_j / r: no unit vector
            const Real u_jump_r = (v_i - vel_[j]).dot(r_ij);         // the velocity jump times r
            return Rates{u_jump_r * dW_V_over_r, riemann_.dissipativePressureJump(u_jump_r / r) * dW_V_over_r * r_ij};
        });
        Real density_change_rate = inner.density;
        Vecd p_dissipation = inner.dissipation;
        for (const WallContact &wall : walls_)
            wall.forEachNeighbor(positions_[i], [&](std::size_t j, const Vecd &r_ij, Real r) {
                const Real dW_V = kernel_.dW(r) * wall.state.volume[j];
                const Vecd jump = 2.0 * (v_i - wall.state.velocity[j]);
                density_change_rate += jump.dot(r_ij) / r * dW_V;
                const Vecd &n_j = wall.state.normal[j];
                p_dissipation += riemann_.dissipativePressureJump(jump.dot(n_j)) * dW_V * n_j;
            });
        for (std::size_t k = 0; k < fluids_.size(); ++k)
        {
            const FluidContact &other = fluids_[k];
            const TwoPhaseRiemannSolver &riemann = two_phase_[k];
            other.forEachNeighbor(positions_[i], [&](std::size_t j, const Vecd &r_ij, Real r) {
                const Vecd e_ij = r_ij * (1.0 / r);
                const Real dW_V = kernel_.dW(r) * other.volume[j];
                const Real u_jump = (v_i - other.velocity[j]).dot(e_ij);
                density_change_rate += riemann.velocityJump(u_jump) * dW_V;
                p_dissipation += riemann.dissipativePressureJump(u_jump) * dW_V * e_ij;
            });
        }
        drho_dt_[i] += density_change_rate * gradient_scale_ * rho_[i];
        acc_[i] = p_dissipation / rho_[i];
    }

    void update(std::size_t i, Real dt)
    {
        rho_[i] += drho_dt_[i] * dt * 0.5;
        volume_[i] = mass_[i] / rho_[i];
    }

    void setGradientScale(Real scale) { gradient_scale_ = scale; }

  private:
    struct Rates // one neighbour's share of the density change rate and of the dissipation
    {
        Real density = 0.0;
        Vecd dissipation = Vecd::Zero();
        Rates &operator+=(const Rates &other)
        {
            density += other.density;
            dissipation += other.dissipation;
            return *this;
        }
    };

    AcousticRiemannSolver riemann_;
    std::vector<TwoPhaseRiemannSolver> two_phase_;
    Real gradient_scale_;
    ParticleVariable<Real> &rho_, &drho_dt_, &mass_, &volume_;
    ParticleVariable<Vecd> &pos_, &vel_, &acc_;
};
} // namespace bodyfit
