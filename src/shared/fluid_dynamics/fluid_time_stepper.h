// The dual-criteria time stepping of a weakly-compressible fluid with walls, written once: each
// advection step sets gravity as the prior acceleration, sums the density, adds viscosity and the
// transport correction, then fills itself with acoustic steps (pressure relaxation, density
// relaxation). Neighbours: with no skin on the fluid's cell-linked list, the lists are rebuilt
// once per advection step, so the pairs are the advection step's, held over its acoustic steps as
// in SPHinXsys's dual-criteria scheme, while every distance is the current one (pairs that close
// in within the step are missed until the next); with a skin, they are rebuilt whenever Verlet's
// criterion says a pair within the cut-off could be missed before the next acoustic step ends, so
// no pair is ever missed.
#pragma once

#include "arrangement_gradient_consistency.h"
#include "density_relaxation.h"
#include "density_summation.h"
#include "fluid_health_check.h"
#include "fluid_mirror.h"
#include "fluid_time_step.h"
#include "gravity_acceleration.h"
#include "kernel_gradient_correction.h"
#include "pressure_relaxation.h"
#include "transport_velocity_correction.h"
#include "viscous_acceleration.h"

#include <functional>
#include <memory>
#include <vector>

namespace bodyfit
{
/** What the pressure term and the velocity divergence are divided by: nothing; the lattice's
 *  gradient consistency (exact at rest on lattice-like particles); or the arrangement's own,
 *  measured every advection step (ArrangementGradientConsistency), which a fluid at rest on
 *  relaxed or rearranged particles needs to settle at rho g H. */
enum class PressureGradientNormalisation
{
    none,
    lattice,
    arrangement
};

struct FluidTimeStepperOptions
{
    Vecd gravity = Vecd::Zero();
    Real reference_speed = 0.0; // the fastest flow expected; c0 must be 10 times it
    Real advection_cfl = 0.25;
    Real acoustic_cfl = 0.6;
    bool viscosity = true;
    bool transport_velocity_correction = false; // for confined flows
    PressureGradientNormalisation gradient_normalisation = PressureGradientNormalisation::none;
    // The pressure term corrected by each particle's kernel gradient correction matrix
    // (KernelGradientCorrection), computed every advection step: waves keep their height. Exclusive
    // with a gradient normalisation, which corrects the same error by a single number.
    bool kernel_gradient_correction = false;
    // The Riemann solver's limiter on the velocity jump's dissipation, as SPHinXsys's fluid cases
    // have it; false dissipates linearly in the jump, which a fluid settling to rest needs (the
    // limited form leaves its particle noise undamped, and for some arrangements it grows).
    bool riemann_limiter = true;
    int sort_every = 100;                       // advection steps between sorting particles by cell (0: never)
    // The fluid's own pairs from a pair list built with its cell list (SPHBody::keepPairList)
    // rather than from its cells; false searches the cells in every loop.
    bool pair_list = true;
};

/** Wall time inside advanceTo by part of the scheme, s. */
struct FluidStepShares
{
    double neighbour_lists = 0.0;     // cell lists, pair lists and the sorting
    double time_steps = 0.0;          // the advection and acoustic step sizes, and the health check
    double density_summation = 0.0;   // with gravity
    double pressure_relaxation = 0.0; // the momentum equation's acoustic half step
    double density_relaxation = 0.0;  // the continuity equation's
    double other_terms = 0.0;         // viscosity, transport-velocity correction, consistency
    double actions = 0.0;             // the case's: damping zones, moving walls, hinged bodies
};

struct FluidStepStatistics
{
    std::size_t advection_steps = 0, acoustic_steps = 0, list_builds = 0;
    double particle_acoustic_steps = 0.0; // fluid particles times acoustic steps
    double seconds = 0.0;                 // wall time inside advanceTo
    FluidStepShares shares;
};

class FluidTimeStepper
{
  public:
    /** Checks the set-up first (requireWeakCompressibility, requireFluidInsideWalls, the CFL
     *  numbers); InputError for each problem. */
    FluidTimeStepper(ComplexRelation &fluid_walls, const FluidTimeStepperOptions &options);

    /** Called at the start of every advection step, after the prior acceleration is set
     *  (time, advection step): damping zones, forcing. */
    void addAdvectionStepAction(std::function<void(Real, Real)> action) { advection_actions_.push_back(std::move(action)); }
    /** Called before every acoustic step with the time it ends at and its size: moving walls go
     *  there (and rebuild their own cell-linked lists). */
    void addAcousticStepAction(std::function<void(Real, Real)> action) { acoustic_actions_.push_back(std::move(action)); }

    /** A mirror image of the fluid in a symmetry plane, whose images body is among the fluid's
     *  contact bodies: its images are chosen again at every rebuild of the fluid's lists and take
     *  their sources' state before every sweep that reads them, and at the end of advanceTo.
     *  InputError for the mirror of another body, or one whose images the fluid does not see. */
    void addMirror(FluidMirror &mirror);

    /** Advances to end_time; throws std::runtime_error naming step, time and particle when the
     *  fluid breaks down. */
    void advanceTo(Real end_time);

    /** Continues a run from a restart: its time and its counts so far (the sorting schedule
     *  follows the advection steps). */
    void resume(Real time, const FluidStepStatistics &statistics)
    {
        time_ = time;
        statistics_ = statistics;
    }

    Real time() const { return time_; }
    const FluidStepStatistics &statistics() const { return statistics_; }
    const FluidTimeStepperOptions &options() const { return options_; }
    /** What the pressure term is multiplied by now (1 over the normalisation's consistency; it
     *  changes every advection step with the arrangement's): give it to a FluidForceOnSolid
     *  before each measure, so that the wall feels what the fluid feels. */
    Real pressureGradientScale() const { return gradient_scale_; }
    /** The reference kernel sum the density summation scales by. */
    Real referenceKernelSum() const { return density_summation_.referenceKernelSum(); }

  private:
    void rebuildNeighbourLists();
    void updateMirrors();
    void setGradientScale(Real scale);

    ComplexRelation &complex_;
    SPHBody &fluid_;
    FluidTimeStepperOptions options_;
    Real gradient_scale_;
    SimpleDynamics<GravityAcceleration> gravity_;
    InteractionWithUpdate<DensitySummation> density_summation_;
    std::unique_ptr<InteractionWithUpdate<KernelGradientCorrection>> kernel_correction_; // before the pressure term, which reads it
    Dynamics1Level<PressureRelaxationRiemann> pressure_relaxation_;
    Dynamics1Level<DensityRelaxationRiemann> density_relaxation_;
    ReduceDynamics<AdvectionTimeStep> advection_step_;
    ReduceDynamics<AcousticTimeStep> acoustic_step_;
    ReduceDynamics<FluidHealthCheck> health_check_;
    std::unique_ptr<ReduceDynamics<ArrangementGradientConsistency>> arrangement_consistency_;
    std::unique_ptr<InteractionDynamics<ViscousAcceleration>> viscous_;
    std::unique_ptr<InteractionWithUpdate<TransportVelocityCorrection>> transport_;
    std::vector<std::function<void(Real, Real)>> advection_actions_, acoustic_actions_;
    std::vector<FluidMirror *> mirrors_;
    Real time_ = 0.0;
    FluidStepStatistics statistics_;
};
} // namespace bodyfit
