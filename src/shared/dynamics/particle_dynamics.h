// Local dynamics and the executors that run them. A local-dynamics class says what happens to one
// particle (update, interaction or reduce); the executor wrapped around it runs that over all
// particles with TBB. The per-particle call is a non-virtual member resolved at compile time, so
// the hot loops stay free of virtual calls.
#pragma once

#include "sph_body.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace bodyfit
{
/** Base of local dynamics: the body and its particles. setupDynamics runs once before each sweep. */
class LocalDynamics
{
  public:
    explicit LocalDynamics(SPHBody &body) : body_(body), particles_(body.particles()) {}
    void setupDynamics(Real /*dt*/) {}
    SPHBody &body() { return body_; }
    std::size_t numberOfParticles() const { return particles_.size(); }

  protected:
    SPHBody &body_;
    BaseParticles &particles_;
};

constexpr std::size_t particle_grain_size = 256;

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
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, this->numberOfParticles(), particle_grain_size),
                          [&](const tbb::blocked_range<std::size_t> &range) {
                              for (std::size_t i = range.begin(); i != range.end(); ++i)
                                  this->update(i, dt);
                          });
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
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, this->numberOfParticles(), particle_grain_size),
                          [&](const tbb::blocked_range<std::size_t> &range) {
                              for (std::size_t i = range.begin(); i != range.end(); ++i)
                                  this->interaction(i, dt);
                          });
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
        const ReturnType result = tbb::parallel_deterministic_reduce(
            tbb::blocked_range<std::size_t>(0, this->numberOfParticles(), 4 * particle_grain_size),
            Operation::reference(),
            [&](const tbb::blocked_range<std::size_t> &range, ReturnType value) {
                for (std::size_t i = range.begin(); i != range.end(); ++i)
                    value = Operation::combine(value, this->reduce(i, dt));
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

struct ReduceSum
{
    using ValueType = Real;
    static Real reference() { return 0.0; }
    static Real combine(Real a, Real b) { return a + b; }
};
} // namespace bodyfit
