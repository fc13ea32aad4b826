// The four terms of a CAD-BPG relaxation step, one local-dynamics class each:
//   RelaxationAcceleration  a_i = -2 p0/rho sum_j V_j grad_i W_ij          (paper Eq. 4),
//                           with a close-range repulsion below 0.85 dx
//   RelaxationTimeStep      dt: the lattice's stable step, once
//   PositionUpdate          r_i += a_i dt_i^2 / 2, velocity zeroed each step (Eq. 5),
//                           dt_i = min(dt, 0.25 sqrt(h / |a_i|)), |a| that moves (Eq. 6)
//   SurfaceBounding         r_i -= (phi_i + dx/2) N_i where phi_i >= -dx/2  (Eq. 9),
//                           and a surface-layer particle that sank below -dx/2 drawn back
#pragma once

#include "contact_relation.h"
#include "inner_relation.h"
#include "particle_dynamics.h"
#include "close_range_repulsion.h"
#include "missing_neighbour_integral.h"
#include "verlet_list.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

namespace bodyfit
{
/** Kernel-gradient sum S_i = sum_j V_j grad_i W_ij ("KernelGradientSum"), phi at the particle
 *  ("Phi") and a_i = -2 (S_i + C_i - R_i) ("Acceleration"). With level-set correction, C_i stands
 *  for the missing neighbours beyond the surface: the integral of grad W over the outside,
 *  F(phi_i) N_i for a flat wall, with F the kernel's integral over the plane (see
 *  MissingNeighbourIntegral). Without it C_i = 0, as in Eq. 4. R_i is the close-range repulsion
 *  of the pairs closer than its radius (see close_range_repulsion.h); zero when it is off. */
class RelaxationAcceleration : public LocalDynamics
{
  public:
    /** Without a repulsion given, Eq. 4 and the level-set term alone; RelaxationStep passes
     *  CloseRangeRepulsion::standard(dx) unless RelaxationOptions turns it off. */
    RelaxationAcceleration(InnerRelation &inner, bool level_set_correction,
                           CloseRangeRepulsion repulsion = CloseRangeRepulsion::off());

    void interaction(std::size_t i, Real /*dt*/)
    {
        Vecd sum = Vecd::Zero(), repulsion = Vecd::Zero();
        if (pairs_)
        {
            // The Verlet list's loop written out, so that the sums stay in registers.
            const Vecd *positions = positions_.data();
            const Real *volumes = volumes_.data();
            const Vecd point = positions[i];
            // In chunks: first the candidates within the cut-off, gathered without a branch (a third
            // of them lie beyond it, in no order a branch predicts), then their sums, in order.
            constexpr std::ptrdiff_t chunk = 64;
            std::uint32_t within[chunk];
            for (const std::uint32_t *k = pairs_->firstCandidate(i), *last = pairs_->lastCandidate(i); k != last;)
            {
                const std::uint32_t *end = last - k > chunk ? k + chunk : last;
                std::size_t count = 0;
                for (; k != end; ++k)
                {
                    const Real distance_squared = (point - positions[*k]).squaredNorm();
                    within[count] = *k;
                    count += (distance_squared < cutoff_squared_) & (distance_squared > 0.0);
                }
                for (std::size_t n = 0; n < count; ++n)
                {
                    const Vecd displacement = point - positions[within[n]];
                    const Real distance = std::sqrt(displacement.squaredNorm()), volume = volumes[within[n]];
                    sum += (volume * kernel_.dWOverR(distance)) * displacement;
                    if (repulsion_.acts(distance))
                        repulsion += (volume * repulsion_.magnitude(distance) / distance) * displacement;
                }
            }
        }
        else
            inner_.forEachNeighbor(i, [&](std::size_t j, const Vecd &displacement, Real distance) {
                if (distance > 0.0)
                {
                    sum += (volumes_[j] * kernel_.dWOverR(distance)) * displacement;
                    if (repulsion_.acts(distance))
                        repulsion += (volumes_[j] * repulsion_.magnitude(distance) / distance) * displacement;
                }
            });
        for (std::size_t k = 0; k < contact_volumes_.size(); ++k)
        {
            const ParticleVariable<Real> &contact_volumes = *contact_volumes_[k];
            contact_->forEachNeighbor(k, i, [&](std::size_t j, const Vecd &displacement, Real distance) {
                if (distance > 0.0)
                {
                    sum += (contact_volumes[j] * kernel_.dWOverR(distance)) * displacement;
                    if (repulsion_.acts(distance))
                        repulsion += (contact_volumes[j] * repulsion_.magnitude(distance) / distance) * displacement;
                }
            });
        }
        kernel_gradient_sum_[i] = sum;
        sum -= repulsion;
        if (!probed_phi_.empty())
        {
            const Real bound = probed_phi_[i] + 3.0 * (positions_[i] - probed_at_[i]).norm();
            if (near_surface_only_ && bound < -cutoff_)
            {
                phi_[i] = bound; // no level-set term this deep
                acceleration_[i] = -2.0 * sum;
                return;
            }
        }
        Real phi;
        Vecd normal;
        LevelSet::Stencil stencil;
        level_set_.probe(positions_[i], phi, normal, &stencil);
        phi_[i] = phi;
        normal_[i] = normal;
        if (!probed_phi_.empty())
        {
            probed_phi_[i] = phi;
            probed_at_[i] = positions_[i];
        }
        if (level_set_correction_ && phi > -cutoff_ && !beyondSurfaceIsFilled(positions_[i], phi, normal))
            sum += missing_neighbours_->at(stencil, phi, normal);
        acceleration_[i] = -2.0 * sum;
    }

    /** Relax against the particles of the bodies this one touches as well (multi-body relaxation:
     *  a water block against its tank's walls). Where another body fills the space beyond this
     *  body's surface, its particles stand in for the missing neighbours and the level-set term
     *  is left out there. */
    void setContact(ContactRelation &contact)
    {
        if (&contact.body() != &inner_.body())
            throw InputError("the contact relation of body '" + contact.body().name() +
                             "' cannot relax body '" + inner_.body().name() + "'");
        contact_ = &contact;
        contact_volumes_.clear();
        contact_level_sets_.clear();
        for (SPHBody *other : contact.contactBodies())
        {
            contact_volumes_.push_back(&other->particles().volumes());
            contact_level_sets_.push_back(other->hasShape() ? &other->shape().levelSet() : nullptr);
        }
    }

    /** From the next sweep on, probe the level set only for the particles that may have come
     *  within the kernel's reach of the surface since their last probe: the level set changes by
     *  at most 3 times the distance moved, as SurfaceBounding::skipDeepParticles takes it. A
     *  deeper particle's Phi is then an upper bound of its phi, below -2h, and its Normal that of
     *  its last probe; what a step reads of them (the level-set term beyond -2h, the held
     *  particles at -dx/2, bounding's deep particles, the interior residual's phi < -2h) is the
     *  same for both, so the particles move exactly as with every particle probed. The bound
     *  holds between any two points, so particles reordered or removed since keep it valid. Off
     *  (the default): every particle is probed, and Phi and Normal are exact, as a measurement
     *  needs. */
    void probeNearSurfaceOnly(bool on) { near_surface_only_ = on; }
    void setupDynamics(Real)
    {
        if (near_surface_only_ && probed_phi_.size() != particles_.size()) // a first sweep, or particles removed
        {
            probed_phi_.assign(particles_.size(), std::numeric_limits<Real>::infinity());
            probed_at_.assign(particles_.size(), Vecd::Zero());
        }
    }

    /** Take the inner neighbours from a Verlet list of the body's particles, which the caller
     *  keeps current (RelaxationStep does); null: from the inner relation's cell list. */
    void setNeighbourList(const VerletList *pairs) { pairs_ = pairs; }

    /** The missing neighbours' integral on the level set; null without the level-set correction. */
    const MissingNeighbourIntegral *missingNeighbours() const
    {
        return missing_neighbours_ ? &*missing_neighbours_ : nullptr;
    }

  private:
    /** True when the point half a spacing beyond the surface lies inside a body in contact. */
    bool beyondSurfaceIsFilled(const Vecd &position, Real phi, const Vecd &normal) const
    {
        if (contact_level_sets_.empty())
            return false;
        const Vecd beyond = position + (0.5 * dx_ - phi) * normal;
        for (const LevelSet *level_set : contact_level_sets_)
            if (level_set && level_set->probeSignedDistance(beyond) < 0.0)
                return true;
        return false;
    }

    InnerRelation &inner_;
    const VerletList *pairs_ = nullptr;                          // the inner neighbours, if set
    const ContactRelation *contact_ = nullptr;                   // the bodies this one touches, if any
    std::vector<const ParticleVariable<Real> *> contact_volumes_; // per contact body
    std::vector<const LevelSet *> contact_level_sets_;
    const WendlandC2Kernel &kernel_;
    const LevelSet &level_set_;
    bool level_set_correction_;
    Real cutoff_, cutoff_squared_, dx_;
    CloseRangeRepulsion repulsion_;
    std::optional<MissingNeighbourIntegral> missing_neighbours_; // with the level-set correction only
    const ParticleVariable<Vecd> &positions_;
    const ParticleVariable<Real> &volumes_;
    ParticleVariable<Vecd> &kernel_gradient_sum_;
    ParticleVariable<Vecd> &acceleration_;
    ParticleVariable<Real> &phi_;
    ParticleVariable<Vecd> &normal_;
    bool near_surface_only_ = false;
    std::vector<Real> probed_phi_; // each particle's phi at its last probe, where probeNearSurfaceOnly tracks them
    std::vector<Vecd> probed_at_;  // and where it was then
};

/** A particle that surface bounding holds (on phi = -dx/2, or in the middle of a part thinner
 *  than dx) and that is pushed outwards moves only along the surface: bounding takes the outward
 *  part of its step back. That part is the surface layer's pressure against the wall. */
struct HeldBySurface
{
    Real phi_limit; // held at or above this phi: -dx/2, less the 5 % that bounding's full step may miss by

    explicit HeldBySurface(Real dx) : phi_limit(-0.53 * dx) {}
    /** The outward component of a along the normal, if the particle is held; else 0. */
    Real outward(const Vecd &a, Real phi, const Vecd &normal) const
    {
        return phi >= phi_limit ? std::max(a.dot(normal), Real(0)) : 0.0;
    }
};

/** The pseudo-time step, the same at every step: the stable step of an evenly spaced lattice,
 *  which PositionUpdate shortens per particle by Eq. 6, dt_i = 0.25 sqrt(h / |a_i|), so that no
 *  particle moves more than h/32. One global Eq. 6 step, set by max|a|, moved the rest far less:
 *  in the Palmaz-Schatz stent dt stayed at 0.35 to 0.85 of the stable step for 180 of 200 steps,
 *  set by a few particles in its thin struts. */
struct RelaxationTimeStep
{
    /** The step beyond which relaxation would overshoot: a fraction of sqrt(2 / K), K being the
     *  stiffness a_i = -K delta of a particle displaced by delta in an evenly spaced lattice. */
    static Real stableTimeStep(const WendlandC2Kernel &kernel, Real dx);
};

/** r += a dt_i^2 / 2 (Eq. 5) with dt_i = min(dt, 0.25 sqrt(h / |a_i|)) (Eq. 6 per particle):
 *  no step longer than h/32. |a| is the acceleration that moves a particle: the outward push on
 *  a particle that bounding holds, the largest acceleration there is and one that bounding takes
 *  back, is capped apart from the rest of its step. */
class PositionUpdate : public LocalDynamics
{
  public:
    explicit PositionUpdate(SPHBody &body)
        : LocalDynamics(body), positions_(body.particles().positions()),
          acceleration_(body.particles().getVariable<Vecd>("Acceleration")),
          phi_(body.particles().getVariable<Real>("Phi")), normal_(body.particles().getVariable<Vecd>("Normal")),
          held_(body.dx()), longest_step_(body.kernel().smoothingLength() / 32.0) {}

    void update(std::size_t i, Real dt)
    {
        const Real outward = held_.outward(acceleration_[i], phi_[i], normal_[i]);
        const Vecd moving = acceleration_[i] - outward * normal_[i];
        Vecd step = 0.5 * dt * dt * moving;
        const Real length = step.norm();
        if (length > longest_step_)
            step *= longest_step_ / length;
        positions_[i] += step + std::min(0.5 * dt * dt * outward, longest_step_) * normal_[i];
    }
    /** The farthest update() moves a particle: its capped step and the capped outward push. */
    Real longestMove() const { return 2.0 * longest_step_; }

  private:
    ParticleVariable<Vecd> &positions_;
    const ParticleVariable<Vecd> &acceleration_;
    const ParticleVariable<Real> &phi_;
    const ParticleVariable<Vecd> &normal_;
    HeldBySurface held_;
    Real longest_step_;
};

/** Puts every particle that strays beyond phi = -dx/2 back onto that surface along the normal
 *  (Eq. 9). A part thinner than dx has no phi = -dx/2: there the particle goes to the middle of
 *  the part instead, and stays there. Stepping towards -dx/2 regardless would push it, at every
 *  step, along the tilted normal of a tapering part (a trailing edge) into the thicker part,
 *  which then holds more particles than it has room for.
 *  An outside particle goes the whole way at once; one already inside goes at most dx/20 deeper
 *  a step, a little more than the position update moves it (h/32), so that the surface layer
 *  still follows. Taken at once, a deep step dropped a particle onto the one beneath: where a
 *  particle slides along a tapering part its target changes within a step from the middle of a
 *  thin part to dx/2, 0.2 to 0.5 dx deeper, and the propeller's minimum spacing dipped to 0.5 dx
 *  for a few steps every 10 to 20 steps.
 *  The paper's bounding is one-sided, so a surface-layer particle that the interior pulls inward
 *  sinks below -dx/2 and stays there: under a face whose part is not a whole number of spacings
 *  thick the interior holds fewer particles than its volume at dx^3 each, and under a convex
 *  surface the layers below have less area. A particle shallower than `surface_layer_depth` dx,
 *  in a part reaching at least 1.5 dx beyond it, is therefore drawn back up to -dx/2, at most
 *  dx/20 a step as on the way down; the next layer, about 1.4 dx deep, is left alone. */
class SurfaceBounding : public LocalDynamics
{
  public:
    /** The depth, in dx, down to which a sunk particle counts as the surface layer's. */
    static constexpr Real default_surface_layer_depth = 0.9;

    /** `surface_layer_depth` 0.5: the paper's bounding, from above only. */
    explicit SurfaceBounding(SPHBody &body, Real surface_layer_depth = default_surface_layer_depth)
        : LocalDynamics(body), positions_(body.particles().positions()),
          level_set_(body.shape().levelSet()), exact_shape_(body.shape().exactShape()), dx_(body.dx()),
          half_dx_(0.5 * body.dx()), layer_depth_(std::max(surface_layer_depth, Real(0.5)) * body.dx()),
          longest_inward_step_(0.05 * body.dx())
    {
    }

    /** Leave alone, without probing the level set, the particles whose phi before they moved
     *  (by at most `moved` since) was too deep for them to have reached the surface layer: the
     *  level set changes by at most sqrt(3) times the distance (trilinear over nodes of a
     *  distance), taken as 3. Most particles of a body are that deep. Null: probe every particle. */
    void skipDeepParticles(const ParticleVariable<Real> *phi_before, Real moved)
    {
        phi_before_ = phi_before;
        deep_phi_ = -layer_depth_ - 3.0 * moved;
    }

    void update(std::size_t i, Real)
    {
        if (phi_before_ && (*phi_before_)[i] < deep_phi_)
            return;
        Real phi;
        Vecd normal;
        level_set_.probe(positions_[i], phi, normal);
        if (phi < -half_dx_)
        {
            if (phi >= -layer_depth_)
                drawBackUp(positions_[i], phi, normal);
            return;
        }
        // Where the full step lands on phi = -dx/2 the part is thick enough, and that is all.
        const Vecd full_step_target = positions_[i] - (phi + half_dx_) * normal;
        Real target_phi;
        Vecd target_normal;
        level_set_.probe(full_step_target, target_phi, target_normal);
        if (std::abs(target_phi + half_dx_) < 0.05 * half_dx_ && target_normal.dot(normal) > -0.5)
        {
            positions_[i] -= inwardStep(phi, phi + half_dx_) * normal;
            return;
        }
        const Real depth = targetDepth(level_set_, positions_[i], phi, normal, dx_);
        if (phi + depth <= 0.0)
            return;
        // Never past the middle of the part, where the nearest surface and so the normal turn
        // round (by more than 120 degrees; at an edge of the part they turn less): take the
        // longest of step, step/2, step/4 that goes deeper without crossing it.
        Real step = inwardStep(phi, phi + depth);
        for (int attempt = 0; attempt < 3; ++attempt, step *= 0.5)
        {
            const Vecd target = positions_[i] - step * normal;
            level_set_.probe(target, target_phi, target_normal);
            if (target_phi < phi && target_normal.dot(normal) > -0.5)
            {
                positions_[i] = target;
                // Barely inside by the level set: a part too thin for it to resolve, whose
                // middle by the level set need not be inside the exact shape.
                if (target_phi > -0.1 * half_dx_ && !exact_shape_.contains(target))
                    moveInsideByTheExactShape(positions_[i]);
                return;
            }
        }
        // At an edge too sharp for any of those, an outside particle still goes just inside.
        if (phi > 0.0)
        {
            const Vecd target = positions_[i] - (phi + 0.1 * half_dx_) * normal;
            if (level_set_.probeSignedDistance(target) < 0.0)
                positions_[i] = target;
            else
                moveInsideByTheExactShape(positions_[i]);
        }
        else if (phi > -0.1 * half_dx_ && !exact_shape_.contains(positions_[i]))
            moveInsideByTheExactShape(positions_[i]);
    }

    /** How deep below the surface bounding puts a particle at `point` (with its phi and normal):
     *  dx/2, or half the thickness of a part thinner than dx. */
    static Real targetDepth(const LevelSet &level_set, const Vecd &point, Real phi, const Vecd &normal, Real dx)
    {
        const Real opposite = level_set.distanceToOppositeSurface(point, normal, dx + std::max(phi, Real(0)));
        const Real thickness = opposite - phi;
        return thickness < dx ? 0.5 * thickness : 0.5 * dx;
    }

    /** The depth, in units of length, down to which a sunk particle is drawn back up. */
    Real surfaceLayerDepth() const { return layer_depth_; }

  private:
    /** A particle sunk below -dx/2 within the surface layer's depth: up towards -dx/2 by at most
     *  dx/20, where the part reaches 1.5 dx beyond it, so that the far face's layer lies a spacing
     *  or more away (in a thinner part the particle belongs to both faces' layers), and where the
     *  step neither passes -dx/2 nor turns into another face's layer. */
    void drawBackUp(Vecd &position, Real phi, const Vecd &normal) const
    {
        if (level_set_.distanceToOppositeSurface(position, normal, 1.5 * dx_) < 1.5 * dx_)
            return;
        const Vecd target = position + std::min(-half_dx_ - phi, longest_inward_step_) * normal;
        Real target_phi;
        Vecd target_normal;
        level_set_.probe(target, target_phi, target_normal);
        if (target_phi > phi && target_phi <= -0.45 * dx_ && target_normal.dot(normal) > 0.5)
            position = target;
    }

    /** The whole step for an outside particle, which must be inside after bounding; at most
     *  longest_inward_step_ for one already inside. */
    Real inwardStep(Real phi, Real step) const { return phi < 0.0 ? std::min(step, longest_inward_step_) : step; }

    /** Where the level set cannot see the part (a trailing edge thinner than its cells, where
     *  phi stays near or above zero and the normal runs along the part): just inside the nearest
     *  point of the exact surface, by as little as keeps it inside. Rare, so the exact query's
     *  cost does not matter. */
    void moveInsideByTheExactShape(Vecd &position) const
    {
        Vecd outward;
        const Real distance = exact_shape_.signedDistanceAndNormalWithin(position, dx_, outward);
        if (distance <= 0.0 || outward.squaredNorm() == 0.0)
            return;
        for (Real depth = 0.1 * half_dx_; depth > 1e-4 * half_dx_; depth *= 0.25)
        {
            const Vecd target = position - (distance + depth) * outward;
            if (exact_shape_.contains(target))
            {
                position = target;
                return;
            }
        }
    }

    ParticleVariable<Vecd> &positions_;
    const LevelSet &level_set_;
    const Shape &exact_shape_;
    Real dx_, half_dx_;
    Real layer_depth_;         // see default_surface_layer_depth
    Real longest_inward_step_; // of a particle already inside, and of one drawn back up: dx/20
    const ParticleVariable<Real> *phi_before_ = nullptr; // see skipDeepParticles
    Real deep_phi_ = 0.0;
};

/** Mean |S_i| dx over interior particles (phi < -2h): the zero-order consistency residual that
 *  decides convergence. Uses the Phi and KernelGradientSum of the last acceleration sweep. */
class InteriorResidual : public LocalDynamics
{
  public:
    struct Operation
    {
        using ValueType = std::pair<Real, Real>; // sum of residuals, count
        static ValueType reference() { return {0.0, 0.0}; }
        static ValueType combine(const ValueType &a, const ValueType &b) { return {a.first + b.first, a.second + b.second}; }
    };
    explicit InteriorResidual(SPHBody &body);

    Operation::ValueType reduce(std::size_t i, Real) const
    {
        if (phi_[i] >= interior_phi_)
            return {0.0, 0.0};
        return {kernel_gradient_sum_[i].norm() * dx_, 1.0};
    }
    Real outputResult(const Operation::ValueType &sum) const { return sum.second > 0 ? sum.first / sum.second : 0.0; }

  private:
    const ParticleVariable<Real> &phi_;
    const ParticleVariable<Vecd> &kernel_gradient_sum_;
    Real interior_phi_, dx_;
};
} // namespace bodyfit
