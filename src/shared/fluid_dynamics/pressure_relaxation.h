// The first half of the Riemann-based integration (momentum): density and position advance half
// a step, the pressure follows from the equation of state, and the interface pressures of the
// acoustic Riemann solver give the acceleration: between the fluid's own particles, against its
// walls (wall_pair_force.h) and against the particles of another fluid (TwoPhaseRiemannSolver).
// The velocity then completes the step. The pressure jump's dissipation goes to the density
// change rate, which the second half completes. gradient_scale multiplies the pressure term (1,
// or 1 over a gradient consistency, the lattice's or the arrangement's, to make a fluid at rest
// exact; PressureGradientNormalisation); the second half must take the same for its velocity
// divergence. Built with a KernelGradientCorrection, the pressure term is instead
// -sum_j (p_i B_i + p_j B_j) grad W_ij V_j, exact for a linear pressure on any arrangement; B_j is
// another fluid's own where it carries one (a mirror image's is its source's, mirrored), and
// against walls and other fluids without one B_i stands for both.
#pragma once

#include "fluid_interaction.h"
#include "kernel_gradient_correction.h"
#include "riemann_solver.h"
#include "wall_pair_force.h"

namespace bodyfit
{
class PressureRelaxationRiemann : public FluidInteraction
{
  public:
    /** correction: the fluid's KernelGradientCorrection, or none for the plain pressure term. */
    PressureRelaxationRiemann(InnerRelation &inner, ContactRelation &contact,
                              Real gradient_scale = 1.0, const KernelGradientCorrection *correction = nullptr)
        : FluidInteraction(inner, contact, "PressureRelaxationRiemann"), riemann_(fluid_),
          gradient_scale_(gradient_scale),
          rho_(particles_.getVariable<Real>("Density", "PressureRelaxationRiemann")),
          p_(particles_.getVariable<Real>("Pressure", "PressureRelaxationRiemann")),
          drho_dt_(particles_.getVariable<Real>("DensityChangeRate", "PressureRelaxationRiemann")),
          mass_(particles_.getVariable<Real>("Mass", "PressureRelaxationRiemann")), volume_(particles_.volumes()),
          pos_(particles_.positions()), vel_(particles_.getVariable<Vecd>("Velocity", "PressureRelaxationRiemann")),
          acc_(particles_.getVariable<Vecd>("Acceleration", "PressureRelaxationRiemann")),
          acc_prior_(particles_.getVariable<Vecd>("PriorAcceleration", "PressureRelaxationRiemann")),
          correction_(correction ? &correction->matrices() : nullptr)
    {
        if (correction && &correction->body() != &body_)
            throw InputError("the pressure term of '" + body_.name() + "' was given the kernel gradient correction of '" +
                             correction->body().name() + "'");
        for (const FluidContact &other : fluids_)
            two_phase_.emplace_back(fluid_, other.material);
    }
    explicit PressureRelaxationRiemann(ComplexRelation &complex, Real gradient_scale = 1.0,
                                       const KernelGradientCorrection *correction = nullptr)
        : PressureRelaxationRiemann(complex.inner(), complex.contact(), gradient_scale, correction) {}

    void initialization(std::size_t i, Real dt)
    {
        rho_[i] += drho_dt_[i] * dt * 0.5;
        volume_[i] = mass_[i] / rho_[i];
        p_[i] = fluid_.pressure(rho_[i]);
        pos_[i] += vel_[i] * dt * 0.5;
    }

    void interaction(std::size_t i, Real)
    {
        const Real p_i = p_[i], rho_i = rho_[i];
        Vecd acceleration = Vecd::Zero();
        Real rho_dissipation = 0.0;
        if (correction_)
        {
            // p_i B_i is the same for every pair: it multiplies the plain sum of grad W V_j once.
            const ParticleVariable<Matd> &B = *correction_;
            Vecd gradient_sum = Vecd::Zero(), neighbour_term = Vecd::Zero();
            inner_.forEachNeighbor(i, [&](std::size_t j, const Vecd &r_ij, Real r) {
                const Real dW_V_over_r = kernel_.dWOverR(r) * volume_[j];
                const Vecd gradient = dW_V_over_r * r_ij;
                gradient_sum += gradient;
                neighbour_term += p_[j] * (B[j] * gradient);
                rho_dissipation += riemann_.dissipativeVelocityJump(p_i - p_[j]) * dW_V_over_r * r;
            });
            acceleration -= p_i * (B[i] * gradient_sum) + neighbour_term;
        }
        else
            inner_.forEachNeighbor(i, [&](std::size_t j, const Vecd &r_ij, Real r) {
                const Real dW_V_over_r = kernel_.dWOverR(r) * volume_[j]; // no division per pair
                acceleration -= (p_i + p_[j]) * dW_V_over_r * r_ij;
                rho_dissipation += riemann_.dissipativeVelocityJump(p_i - p_[j]) * dW_V_over_r * r;
            });
        // Against walls the correction is the particle's own.
        const Matd B_i = correction_ ? Matd((*correction_)[i]) : Matd::Identity();
        const Vecd &prior_i = acc_prior_[i];
        for (const WallContact &wall : walls_)
            wall.forEachNeighbor(positions_[i], [&](std::size_t j, const Vecd &r_ij, Real r) {
                const Vecd e_ij = r_ij / r;
                const Real dW_V = kernel_.dW(r) * wall.state.volume[j];
                const Real p_wall = wallPressure(p_i, rho_i, prior_i, wall.state.acceleration[j], e_ij, r);
                acceleration -= (p_i + p_wall) * dW_V * (correction_ ? Vecd(B_i * e_ij) : e_ij);
                rho_dissipation += riemann_.dissipativeVelocityJump(p_i - p_wall) * dW_V;
            });
        for (std::size_t k = 0; k < fluids_.size(); ++k)
        {
            const FluidContact &other = fluids_[k];
            const TwoPhaseRiemannSolver &riemann = two_phase_[k];
            if (correction_ && other.correction)
                other.forEachNeighbor(positions_[i], [&](std::size_t j, const Vecd &r_ij, Real r) {
                    const Real dW_V_over_r = kernel_.dWOverR(r) * other.volume[j];
                    const Vecd gradient = dW_V_over_r * r_ij;
                    acceleration -= riemann.pressureSum(p_i, Vecd(B_i * gradient), other.pressure[j],
                                                        Vecd((*other.correction)[j] * gradient));
                    rho_dissipation += riemann.dissipativeVelocityJump(p_i - other.pressure[j]) * dW_V_over_r * r;
                });
            else
                other.forEachNeighbor(positions_[i], [&](std::size_t j, const Vecd &r_ij, Real r) {
                    const Real dW_V_over_r = kernel_.dWOverR(r) * other.volume[j];
                    acceleration -= riemann.pressureSum(p_i, other.pressure[j]) * dW_V_over_r * (correction_ ? Vecd(B_i * r_ij) : r_ij);
                    rho_dissipation += riemann.dissipativeVelocityJump(p_i - other.pressure[j]) * dW_V_over_r * r;
                });
        }
        acc_[i] += acceleration * gradient_scale_ / rho_i;
        drho_dt_[i] = rho_dissipation * rho_i;
    }

    void update(std::size_t i, Real dt) { vel_[i] += (acc_[i] + acc_prior_[i]) * dt; }

    void setGradientScale(Real scale) { gradient_scale_ = scale; }

  private:
    AcousticRiemannSolver riemann_;
    std::vector<TwoPhaseRiemannSolver> two_phase_;
    Real gradient_scale_;
    ParticleVariable<Real> &rho_, &p_, &drho_dt_, &mass_, &volume_;
    ParticleVariable<Vecd> &pos_, &vel_, &acc_, &acc_prior_;
    const ParticleVariable<Matd> *correction_;
};
} // namespace bodyfit
