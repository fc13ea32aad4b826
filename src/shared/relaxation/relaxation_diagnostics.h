// How good a particle distribution is, in the measures of the CAD-BPG paper: how well the
// surface layer sits on phi = -dx/2, how close the kernel sums are to zero-order consistency,
// and how even the nearest-neighbour spacing is. All lengths are in units of dx.
// The surface layer's depth is measured twice: on the level set the particles were relaxed with,
// and on the exact shape the level set samples (a mesh's point-triangle distance signed by its
// inside test, a primitive's own distance): the level set's figure cannot show the level set's
// own error, which puts the layer too deep or too shallow wherever it misjudges the distance.
#pragma once

#include "inner_relation.h"
#include "verlet_list.h"

#include <string>
#include <vector>

namespace bodyfit
{
struct RelaxationDiagnostics
{
    int step = 0;
    std::size_t particles = 0;
    std::size_t surface_particles = 0;  // within dx of the surface (phi >= -dx)
    std::size_t interior_particles = 0; // phi < -2h
    double surface_distance = 0;        // D_avg: mean |phi + dx/2| of the surface layer; in a
                                        // part thinner than dx, which has no phi = -dx/2, the
                                        // distance from its middle, where bounding puts them
    double kinetic_energy = 0;          // sum m |v|^2 / 2 with v = a dt / 2 of the last step
    double max_acceleration = 0;
    double residual_interior = 0;       // mean |sum_j V_j grad W_ij| dx
    double residual_surface = 0;
    double spacing_mean = 0;            // nearest-neighbour distance
    double spacing_relative_std = 0;
    double spacing_min = 0;
    std::size_t particles_outside = 0;  // phi > 0
    // Against the exact shape (d its signed distance): the layer d >= -dx, its mean |d + depth|
    // with the depth bounding aims at (as for D_avg), and the particles it does not contain.
    std::size_t surface_particles_exact = 0;
    double surface_distance_exact = 0;  // D_avg_exact
    std::size_t particles_outside_exact = 0;
    std::size_t surface_misplaced_exact = 0; // of the exact layer, more than dx/20 from that depth

    static std::string csvHeader();
    std::string csvRow() const;
    static std::string tableHeader();
    std::string tableRow() const;
};

/** How the last step moved the particles, from the Acceleration they hold: max |a| and the
 *  kinetic energy sum m |v|^2 / 2 with v = a dt / 2. Taken before a sweep overwrites it. */
struct LastStepMotion
{
    double max_acceleration = 0;
    double kinetic_energy = 0;
};
LastStepMotion measureLastStepMotion(const BaseParticles &particles, Real last_time_step);

/** Measures the configuration a relaxation sweep has just seen (RelaxationStep's
 *  updateConfiguration and computeAcceleration at the current positions): its KernelGradientSum,
 *  Phi and Normal, and the neighbours of `pairs` (null: of inner's cell list, which must be
 *  current). The relaxation loop measures so, and its next step uses the same sweep. */
RelaxationDiagnostics measureSweptConfiguration(InnerRelation &inner, const VerletList *pairs, int step,
                                                const LastStepMotion &motion);

/** Measures the body's current configuration on its own: rebuilds the relation's cell list and
 *  sweeps the kernel sums (overwriting the particles' KernelGradientSum, Phi and Normal, which
 *  it leaves at the current positions for output); max |a| and the kinetic energy are the last
 *  step's. */
RelaxationDiagnostics measureRelaxation(InnerRelation &inner, int step, Real last_time_step);

/** Diagnostics rows collected during a run, written as one CSV file. */
class DiagnosticsHistory
{
  public:
    void add(const RelaxationDiagnostics &row) { rows_.push_back(row); }
    const std::vector<RelaxationDiagnostics> &rows() const { return rows_; }
    void writeCsv(const std::string &path) const;

  private:
    std::vector<RelaxationDiagnostics> rows_;
};
} // namespace bodyfit
