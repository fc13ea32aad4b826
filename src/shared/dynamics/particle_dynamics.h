// Local dynamics and the executors that run them. A local-dynamics class says what happens to one
// particle (update, interaction, initialization or reduce); the executor wrapped around it runs
// that over all particles of its body, or of a body part only, with TBB. The per-particle call is
// a non-virtual member resolved at compile time, so the hot loops stay free of virtual calls.
//   SimpleDynamics<D>          D::update(i, dt)
//   InteractionDynamics<D>     D::interaction(i, dt)
//   InteractionWithUpdate<D>   D::interaction(i, dt) for all, then D::update(i, dt) for all
//   Dynamics1Level<D>          D::initialization, then interaction, then update, each for all
//   ReduceDynamics<D>          D::reduce(i, dt) combined with D::Operation, then D::outputResult
#pragma once

#include "body_part.h"
#include "sph_body.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace bodyfit
{
/** Base of local dynamics: the body, its particles, and the body part it runs on (none: all of
 *  the body). setupDynamics runs once before each sweep. */
class LocalDynamics
{
  public:
    explicit LocalDynamics(SPHBody &body) : body_(body), particles_(body.particles()) {}
    explicit LocalDynamics(BodyPart &part) : body_(part.body()), particles_(part.body().particles()), part_(&part) {}
    void setupDynamics(Real /*dt*/) {}
    SPHBody &body() { return body_; }
    const SPHBody &body() const { return body_; }
    BodyPart *bodyPart() { return part_; }
    std::size_t numberOfParticles() const { return particles_.size(); }

  protected:
    SPHBody &body_;
    BaseParticles &particles_;
    BodyPart *part_ = nullptr;
};

constexpr std::size_t particle_grain_size = 256;

/** Calls f(i) for every particle the dynamics runs on, in parallel. */
template <class Function>
void forEachParticleOf(LocalDynamics &dynamics, const Function &f)
{
    if (BodyPart *part = dynamics.bodyPart())
    {
        const std::vector<std::size_t> &indices = part->particleIndices();
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, indices.size(), particle_grain_size),
                          [&](const tbb::blocked_range<std::size_t> &range) {
                              for (std::size_t k = range.begin(); k != range.end(); ++k)
                                  f(indices[k]);
                          });
        return;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, dynamics.numberOfParticles(), particle_grain_size),
                      [&](const tbb::blocked_range<std::size_t> &range) {
                          for (std::size_t i = range.begin(); i != range.end(); ++i)
                              f(i);
                      });
}

/** Runs LocalDynamicsType::update(i, dt) for every particle. */
template <class LocalDynamicsType>
class SimpleDynamics : public LocalDynamicsType
{
  public:
    template <typename... Args>
    explicit SimpleDynamics(Args &&...args) : LocalDynamicsType(std::forward<Args>(args)...) {}

    void exec(Real dt = 0.0)
    {
        this->setupDynamics(dt);
        forEachParticleOf(*this, [&](std::size_t i) { this->update(i, dt); });
    }
};

/** Runs LocalDynamicsType::interaction(i, dt) for every particle; it reads neighbours and writes
 *  only to particle i, so no two threads write to the same place. */
template <class LocalDynamicsType>
class InteractionDynamics : public LocalDynamicsType
{
  public:
    template <typename... Args>
    explicit InteractionDynamics(Args &&...args) : LocalDynamicsType(std::forward<Args>(args)...) {}

    void exec(Real dt = 0.0)
    {
        this->setupDynamics(dt);
        forEachParticleOf(*this, [&](std::size_t i) { this->interaction(i, dt); });
    }
};

/** Interaction for every particle, then update for every particle: the update may overwrite what
 *  the interaction of a neighbour read (density summation writes the density it summed). */
template <class LocalDynamicsType>
class InteractionWithUpdate : public LocalDynamicsType
{
  public:
    template <typename... Args>
    explicit InteractionWithUpdate(Args &&...args) : LocalDynamicsType(std::forward<Args>(args)...) {}

    void exec(Real dt = 0.0)
    {
        this->setupDynamics(dt);
        forEachParticleOf(*this, [&](std::size_t i) { this->interaction(i, dt); });
        forEachParticleOf(*this, [&](std::size_t i) { this->update(i, dt); });
    }
};

/** Initialization, interaction and update, each a sweep over every particle: the half steps of
 *  the Riemann integration (advance the state half a step, interact, complete the step). */
template <class LocalDynamicsType>
class Dynamics1Level : public LocalDynamicsType
{
  public:
    template <typename... Args>
    explicit Dynamics1Level(Args &&...args) : LocalDynamicsType(std::forward<Args>(args)...) {}

    void exec(Real dt = 0.0)
    {
        exec(dt, [] {});
    }
    /** The same with before_interaction() between the initialization and the interaction: what
     *  the neighbours derived from these particles take from them there (a fluid's mirror image
     *  in a symmetry plane). */
    template <class Function>
    void exec(Real dt, const Function &before_interaction)
    {
        this->setupDynamics(dt);
        forEachParticleOf(*this, [&](std::size_t i) { this->initialization(i, dt); });
        before_interaction();
        forEachParticleOf(*this, [&](std::size_t i) { this->interaction(i, dt); });
        forEachParticleOf(*this, [&](std::size_t i) { this->update(i, dt); });
    }
};

/** Combines LocalDynamicsType::reduce(i, dt) over all particles with its Operation. The split is
 *  deterministic, so sums come out the same on every run. */
template <class LocalDynamicsType>
class ReduceDynamics : public LocalDynamicsType
{
  public:
    using Operation = typename LocalDynamicsType::Operation;
    using ReturnType = typename Operation::ValueType;

    template <typename... Args>
    explicit ReduceDynamics(Args &&...args) : LocalDynamicsType(std::forward<Args>(args)...) {}

    auto exec(Real dt = 0.0)
    {
        this->setupDynamics(dt);
        const std::vector<std::size_t> *indices = this->bodyPart() ? &this->bodyPart()->particleIndices() : nullptr;
        const std::size_t n = indices ? indices->size() : this->numberOfParticles();
        const ReturnType result = tbb::parallel_deterministic_reduce(
            tbb::blocked_range<std::size_t>(0, n, 4 * particle_grain_size), Operation::reference(),
            [&](const tbb::blocked_range<std::size_t> &range, ReturnType value) {
                for (std::size_t k = range.begin(); k != range.end(); ++k)
                    value = Operation::combine(value, this->reduce(indices ? (*indices)[k] : k, dt));
                return value;
            },
            [](const ReturnType &a, const ReturnType &b) { return Operation::combine(a, b); });
        return this->outputResult(result);
    }
};

struct ReduceMax
{
    using ValueType = Real;
    static Real reference() { return std::numeric_limits<Real>::lowest(); }
    static Real combine(Real a, Real b) { return std::max(a, b); }
};

struct ReduceMin
{
    using ValueType = Real;
    static Real reference() { return std::numeric_limits<Real>::max(); }
    static Real combine(Real a, Real b) { return std::min(a, b); }
};

struct ReduceSum
{
    using ValueType = Real;
    static Real reference() { return 0.0; }
    static Real combine(Real a, Real b) { return a + b; }
};

struct ReduceVectorSum
{
    using ValueType = Vecd;
    static Vecd reference() { return Vecd::Zero(); }
    static Vecd combine(const Vecd &a, const Vecd &b) { return a + b; }
};
} // namespace bodyfit
