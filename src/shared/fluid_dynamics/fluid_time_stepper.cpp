#include "fluid_time_stepper.h"
#include "stop_request.h"
#include "fluid_input_checks.h"
#include "lattice_gradient_consistency.h"

#include <algorithm>
#include <chrono>

namespace bodyfit
{
namespace
{
const FluidTimeStepperOptions &checked(ComplexRelation &complex, const FluidTimeStepperOptions &options)
{
    requireCourantNumber(options.advection_cfl, "advection");
    requireCourantNumber(options.acoustic_cfl, "acoustic");
    requireWeakCompressibility(complex.body().material<WeaklyCompressibleFluid>(), options.reference_speed);
    requireFluidInsideWalls(complex);
    if (options.kernel_gradient_correction && options.gradient_normalisation != PressureGradientNormalisation::none)
        throw InputError("fluid '" + complex.body().name() +
                         "': the kernel gradient correction and a pressure gradient normalisation correct the same "
                         "error; take one");
    return options;
}
} // namespace

FluidTimeStepper::FluidTimeStepper(ComplexRelation &fluid_walls, const FluidTimeStepperOptions &options)
    : complex_(fluid_walls), fluid_(fluid_walls.body()), options_(checked(fluid_walls, options)),
      gradient_scale_(options.gradient_normalisation == PressureGradientNormalisation::none
                          ? 1.0
                          : 1.0 / latticeGradientConsistency(fluid_.kernel(), fluid_.dx())),
      gravity_(fluid_, options.gravity), density_summation_(fluid_walls),
      kernel_correction_(options.kernel_gradient_correction
                             ? std::make_unique<InteractionWithUpdate<KernelGradientCorrection>>(fluid_walls)
                             : nullptr),
      pressure_relaxation_(fluid_walls, gradient_scale_, kernel_correction_.get()), density_relaxation_(fluid_walls, gradient_scale_, options.riemann_limiter),
      advection_step_(fluid_, options.reference_speed, options.advection_cfl),
      acoustic_step_(fluid_, options.acoustic_cfl), health_check_(fluid_)
{
    if (options.pair_list)
        fluid_.keepPairList();
    if (options.viscosity)
        viscous_ = std::make_unique<InteractionDynamics<ViscousAcceleration>>(fluid_walls);
    if (options.transport_velocity_correction)
        transport_ = std::make_unique<InteractionWithUpdate<TransportVelocityCorrection>>(fluid_walls);
    if (options.gradient_normalisation == PressureGradientNormalisation::arrangement)
        arrangement_consistency_ = std::make_unique<ReduceDynamics<ArrangementGradientConsistency>>(fluid_walls);
}

void FluidTimeStepper::setGradientScale(Real scale)
{
    gradient_scale_ = scale;
    pressure_relaxation_.setGradientScale(scale);
    density_relaxation_.setGradientScale(scale);
}

void FluidTimeStepper::addMirror(FluidMirror &mirror)
{
    if (&mirror.fluid() != &fluid_)
        throw InputError("the stepper of fluid '" + fluid_.name() + "' was given the mirror of '" + mirror.fluid().name() + "'");
    const auto &contacts = complex_.contact().contactBodies();
    if (std::find(contacts.begin(), contacts.end(), &mirror.images()) == contacts.end())
        throw InputError("fluid '" + fluid_.name() + "': its mirror image '" + mirror.images().name() +
                         "' is not among the bodies of its contact relation, so no term would see it");
    mirrors_.push_back(&mirror);
    mirror.selectImages();
}

void FluidTimeStepper::rebuildNeighbourLists()
{
    complex_.update();
    for (FluidMirror *mirror : mirrors_)
        mirror->selectImages();
    ++statistics_.list_builds;
}

void FluidTimeStepper::updateMirrors()
{
    for (FluidMirror *mirror : mirrors_)
        mirror->update();
}

void FluidTimeStepper::advanceTo(Real end_time)
{
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto lap = start;
    FluidStepShares &shares = statistics_.shares;
    const auto charge = [&lap](double &seconds) { // the time since the last charge, to one part
        const auto now = Clock::now();
        seconds += std::chrono::duration<double>(now - lap).count();
        lap = now;
    };
    const Real skin = fluid_.cellLinkedList().skin();
    while (time_ < end_time * (1.0 - 1e-12))
    {
        if (stopRequested())
            throwIfStopRequested("at t = " + std::to_string(time_) + " s, between two steps");
        health_check_.setStep(statistics_.advection_steps, time_);
        health_check_.exec();
        charge(shares.time_steps);
        if (skin <= 0.0 || fluid_.neighboursNeedRebuild())
            rebuildNeighbourLists();
        else
            updateMirrors();
        charge(shares.neighbour_lists);
        const Real advection_dt = std::min(advection_step_.exec(), end_time - time_);
        charge(shares.time_steps);
        gravity_.exec();
        density_summation_.exec();
        updateMirrors(); // the images' volumes, for the viscous and transport terms
        if (kernel_correction_)
            kernel_correction_->exec();
        charge(shares.density_summation);
        if (arrangement_consistency_)
            setGradientScale(1.0 / arrangement_consistency_->exec());
        if (viscous_)
            viscous_->exec();
        if (transport_)
            transport_->exec();
        charge(shares.other_terms);
        for (auto &action : advection_actions_)
            action(time_, advection_dt);
        charge(shares.actions);

        Real relaxation_time = 0.0;
        while (relaxation_time < advection_dt * (1.0 - 1e-12))
        {
            const Real dt = std::min(acoustic_step_.exec(), advection_dt - relaxation_time);
            charge(shares.time_steps);
            for (auto &action : acoustic_actions_)
                action(time_ + dt, dt);
            charge(shares.actions);
            // Within this step no particle moves more than about (largest speed) dt; rebuild
            // before that could carry a pair across the skin.
            if (skin > 0.0 && 2.0 * acoustic_step_.largestSpeed() * dt > fluid_.neighbourMoveAllowance())
                rebuildNeighbourLists();
            charge(shares.neighbour_lists);
            const auto update_mirrors = [this] { updateMirrors(); };
            pressure_relaxation_.exec(dt, update_mirrors);
            charge(shares.pressure_relaxation);
            density_relaxation_.exec(dt, update_mirrors);
            charge(shares.density_relaxation);
            relaxation_time += dt;
            time_ += dt;
            ++statistics_.acoustic_steps;
            statistics_.particle_acoustic_steps += double(fluid_.particles().size());
        }
        ++statistics_.advection_steps;
        if (options_.sort_every > 0 && statistics_.advection_steps % options_.sort_every == 0)
        {
            fluid_.sortParticlesByCell();
            for (FluidMirror *mirror : mirrors_)
                mirror->selectImages();
            ++statistics_.list_builds;
        }
        charge(shares.neighbour_lists);
    }
    updateMirrors(); // what observers read of the images is the fluid's state now
    statistics_.seconds += std::chrono::duration<double>(Clock::now() - start).count();
}
} // namespace bodyfit
