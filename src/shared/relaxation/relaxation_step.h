// One relaxation step of the method: rebuild neighbours, repulsive acceleration, time step,
// position update, surface bounding. Repeat until the configuration is in equilibrium.
#pragma once

#include "relaxation_dynamics.h"
#include "verlet_list.h"

#include <optional>

namespace bodyfit
{
struct RelaxationOptions
{
    /** Add the missing outside neighbours from the level set (see RelaxationAcceleration). */
    bool level_set_correction = true;
    /** Push apart pairs closer than 0.85 dx harder than the kernel does (close_range_repulsion.h);
     *  false: the paper's Eq. 4 alone. */
    bool close_range_repulsion = true;
    /** Every this many steps, remove one particle of each pair closer than
     *  close_pair_fraction * dx (see close_pair_removal.h); 0: never. */
    int close_pair_interval = 10;
    Real close_pair_fraction = 0.3;
    /** The skin of the inner neighbours' Verlet list, in dx (verlet_list.h): rebuilt once some
     *  particle has moved half of it. 0: the cell list, rebuilt at every step. */
    Real neighbour_skin = 0.3;
    /** Bounding draws a particle that sank below -dx/2, down to this many dx deep, back up (see
     *  SurfaceBounding); 0.5: the paper's bounding, from above only. */
    Real surface_layer_depth = SurfaceBounding::default_surface_layer_depth;
};

/** Wall-clock seconds a RelaxationStep spent in each of its parts, summed over its steps. */
struct RelaxationStepTimes
{
    double neighbours = 0;       // the displacement check, and the cell and Verlet list builds
    double acceleration = 0;     // kernel sums, close-range repulsion, level set, missing neighbours
    double position_update = 0;
    double surface_bounding = 0;
    double close_pairs = 0;
    double total() const { return neighbours + acceleration + position_update + surface_bounding + close_pairs; }
};

class RelaxationStep
{
  public:
    explicit RelaxationStep(InnerRelation &inner, const RelaxationOptions &options = RelaxationOptions());

    /** Advances one step and returns the pseudo-time step it took: the three phases below. */
    Real exec();
    /** Rebuilds the body's neighbours. */
    void updateConfiguration();
    /** The relaxation acceleration of every particle, from where all particles are now. */
    void computeAcceleration();
    /** Moves the particles, bounds them by the surface and now and then removes close pairs. */
    void moveAndBound();
    /** The particles were reordered (sorted): the neighbour list is rebuilt by the next step. */
    void particlesReordered()
    {
        if (pairs_)
            pairs_->invalidate();
        phi_before_move_ = false;
    }
    /** See RelaxationAcceleration::probeNearSurfaceOnly: for the steps between measurements. */
    void probeNearSurfaceOnly(bool on) { acceleration_.probeNearSurfaceOnly(on); }
    /** See RelaxationAcceleration::setContact. */
    void setContact(ContactRelation &contact) { acceleration_.setContact(contact); }
    /** Mean interior consistency residual of the configuration the last step started from. */
    Real interiorResidual() { return interior_residual_.exec(); }
    Real lastTimeStep() const { return time_step_; }
    const RelaxationAcceleration &acceleration() const { return acceleration_; }
    /** Particles removed so far as too close to another. */
    std::size_t removedParticles() const { return removed_particles_; }
    /** Rebuild the body's cell list at every step even while the Verlet list holds: other bodies
     *  find their contact neighbours in it (MultiBodyRelaxation). */
    void keepCellListCurrent() { keep_cell_list_current_ = true; }
    /** The inner neighbours' Verlet list; null with RelaxationOptions::neighbour_skin 0. */
    const VerletList *neighbourList() const { return pairs_ ? &*pairs_ : nullptr; }
    const RelaxationStepTimes &times() const { return times_; }

  private:
    /** The body's cell list, and the Verlet list if there is one, for the current positions. */
    void rebuildNeighbours();

    InnerRelation &inner_;
    RelaxationOptions options_;
    std::optional<VerletList> pairs_;
    bool keep_cell_list_current_ = false;
    bool phi_before_move_ = false; // the acceleration's Phi is that of the current positions
    RelaxationStepTimes times_;
    int steps_ = 0;
    std::size_t removed_particles_ = 0;
    InteractionDynamics<RelaxationAcceleration> acceleration_;
    Real time_step_; // RelaxationTimeStep::stableTimeStep: the same at every step
    SimpleDynamics<PositionUpdate> position_update_;
    SimpleDynamics<SurfaceBounding> surface_bounding_;
    ReduceDynamics<InteriorResidual> interior_residual_;
};
} // namespace bodyfit
