// Body-fitted particles for several bodies at once: each body's lattice, perturbed, then all
// relaxed together (MultiBodyRelaxation) without removing a particle. The case programs' cached
// start (fitted_start.h) and `bodyfit generate` with several bodies both call fitTogether, so
// the same bodies and settings give the same particles bit for bit.
#pragma once

#include "sph_body.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace bodyfit
{
struct FittingSettings
{
    int relax_steps = 500;
    Real perturbation = 0.25; // of dx, before relaxing
    std::uint64_t seed = 1;   // of the first body's perturbation; each next body's is one more
    bool regenerate = false;  // relax again even if the folder's files are whole and of this set-up
};

/** Throws InputError for relax_steps < 0 or a perturbation outside [0, 0.5] dx. */
void requireFittingSettings(const FittingSettings &fitting);

/** placeLattices, then relaxTogether: the body-fitted particles of a set-up. */
void fitTogether(const std::vector<SPHBody *> &bodies, const FittingSettings &fitting,
                 const std::function<void(int)> &after_step = {});

/** Fills every body (two or more, each with a shape, in one system) with its lattice particles
 *  and perturbs the k-th body's with seed fitting.seed + k. */
void placeLattices(const std::vector<SPHBody *> &bodies, const FittingSettings &fitting);

/** Relaxes the bodies' particles together for `steps` steps. Particles are neither removed nor
 *  given other volumes: a fluid's mass stays rho0 times its volume. after_step(step) is called
 *  after every step (1, 2, ...); an exception thrown there ends the relaxation. Returns each
 *  body's time step (the same at every step), for the diagnostics of the last one. The level set
 *  is probed near the surfaces only (RelaxationAcceleration::probeNearSurfaceOnly): Phi and
 *  Normal are left as the steps need them, which measureRelaxation sweeps anew. */
std::vector<Real> relaxTogether(const std::vector<SPHBody *> &bodies, int steps,
                                const std::function<void(int)> &after_step = {});
} // namespace bodyfit
