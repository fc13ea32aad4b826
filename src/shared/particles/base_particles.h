// Structure-of-arrays particle container. Every per-particle quantity is a contiguous
// std::vector registered under a name and one of four types (int, Real, Vecd, Matd), so that
// dynamics, sorting, output and restart can find it without the container knowing the physics.
#pragma once

#include "base_data_type.h"
#include "bodyfit_error.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bodyfit
{
template <typename DataType>
using ParticleVariable = std::vector<DataType>;

/** The name a type goes by in messages and file headers. */
template <typename DataType>
const char *particleVariableTypeName();
template <>
inline const char *particleVariableTypeName<int>() { return "int"; }
template <>
inline const char *particleVariableTypeName<Real>() { return "Real"; }
template <>
inline const char *particleVariableTypeName<Vecd>() { return "Vecd"; }
template <>
inline const char *particleVariableTypeName<Matd>() { return "Matd"; }

class BaseParticles
{
  public:
    BaseParticles();

    std::size_t size() const { return number_of_particles_; }
    /** Sets the number of particles; every registered variable follows. */
    void resize(std::size_t number_of_particles);

    /** Registers a variable (or returns the existing one of that name). References stay valid
     *  for the life of the container. */
    template <typename DataType>
    ParticleVariable<DataType> &registerVariable(const std::string &name,
                                                 const DataType &initial_value = DataType{});
    /** The variable a dynamics class needs; throws InputError naming it and `needed_by` when it is
     *  not registered, so a missing variable fails at construction, not in the loop. */
    template <typename DataType>
    ParticleVariable<DataType> &getVariable(const std::string &name, const std::string &needed_by = "");
    template <typename DataType>
    const ParticleVariable<DataType> &getVariable(const std::string &name, const std::string &needed_by = "") const;
    template <typename DataType>
    bool hasVariable(const std::string &name) const;

    /** Names of the registered variables of one type, in registration order. */
    template <typename DataType>
    const std::vector<std::string> &variableNames() const;
    const std::vector<std::string> &realVariableNames() const { return variableNames<Real>(); }
    const std::vector<std::string> &vectorVariableNames() const { return variableNames<Vecd>(); }

    /** Variables written to snapshots, by name; empty means all of them. Throws InputError for a
     *  name that is not registered. */
    void addOutputVariable(const std::string &name);
    const std::vector<std::string> &outputVariables() const { return output_variables_; }
    bool isOutput(const std::string &name) const;
    /** The body's name, for messages. */
    void setOwnerName(const std::string &name) { owner_name_ = name; }
    const std::string &ownerName() const { return owner_name_; }

    /** Permutes or thins out every variable: particle k takes the values of old particle
     *  new_to_old[k]; old particles not listed are removed. Counts as a new ordering. */
    void reorder(const std::vector<std::size_t> &new_to_old);
    /** Appends a copy of each listed particle (every variable), in the order listed. Counts as a
     *  new ordering. */
    void appendCopies(const std::vector<std::size_t> &sources);
    /** Increases whenever the particles are reordered, removed or resized, so that lists of
     *  particle indices (body parts) know when to look again. */
    std::size_t ordering() const { return ordering_; }

    ParticleVariable<Vecd> &positions() { return *positions_; }
    const ParticleVariable<Vecd> &positions() const { return *positions_; }
    ParticleVariable<Real> &volumes() { return *volumes_; }
    const ParticleVariable<Real> &volumes() const { return *volumes_; }

  private:
    template <typename DataType>
    struct Registry
    {
        std::map<std::string, std::unique_ptr<ParticleVariable<DataType>>> variables;
        std::map<std::string, DataType> initial_values;
        std::vector<std::string> names; // in registration order
    };
    template <typename DataType>
    Registry<DataType> &registry();
    template <typename DataType>
    const Registry<DataType> &registry() const { return const_cast<BaseParticles *>(this)->registry<DataType>(); }
    /** Calls f(registry) for the registry of each type. */
    template <typename Function>
    void forEachRegistry(const Function &f)
    {
        f(ints_);
        f(reals_);
        f(vectors_);
        f(matrices_);
    }
    bool isRegistered(const std::string &name) const;
    template <typename DataType>
    static void reorderVariables(Registry<DataType> &reg, const std::vector<std::size_t> &new_to_old);

    std::size_t number_of_particles_ = 0;
    std::size_t ordering_ = 0;
    Registry<int> ints_;
    Registry<Real> reals_;
    Registry<Vecd> vectors_;
    Registry<Matd> matrices_;
    std::vector<std::string> output_variables_;
    std::string owner_name_ = "particles";
    ParticleVariable<Vecd> *positions_ = nullptr;
    ParticleVariable<Real> *volumes_ = nullptr;
};

template <>
inline BaseParticles::Registry<int> &BaseParticles::registry<int>() { return ints_; }
template <>
inline BaseParticles::Registry<Real> &BaseParticles::registry<Real>() { return reals_; }
template <>
inline BaseParticles::Registry<Vecd> &BaseParticles::registry<Vecd>() { return vectors_; }
template <>
inline BaseParticles::Registry<Matd> &BaseParticles::registry<Matd>() { return matrices_; }

template <typename DataType>
ParticleVariable<DataType> &BaseParticles::registerVariable(const std::string &name, const DataType &initial_value)
{
    auto &reg = registry<DataType>();
    auto found = reg.variables.find(name);
    if (found != reg.variables.end())
        return *found->second;
    if (isRegistered(name))
        throw InputError("particle variable '" + name + "' of " + owner_name_ + " is registered with another type than " +
                         particleVariableTypeName<DataType>());
    auto variable = std::make_unique<ParticleVariable<DataType>>(number_of_particles_, initial_value);
    ParticleVariable<DataType> &result = *variable;
    reg.variables.emplace(name, std::move(variable));
    reg.initial_values.emplace(name, initial_value);
    reg.names.push_back(name);
    return result;
}

template <typename DataType>
ParticleVariable<DataType> &BaseParticles::getVariable(const std::string &name, const std::string &needed_by)
{
    auto &reg = registry<DataType>();
    auto found = reg.variables.find(name);
    if (found == reg.variables.end())
        throw InputError((needed_by.empty() ? std::string("a dynamics class") : needed_by) + " needs the " +
                         particleVariableTypeName<DataType>() + " particle variable '" + name + "' of " + owner_name_ +
                         ", which is not registered");
    return *found->second;
}

template <typename DataType>
const ParticleVariable<DataType> &BaseParticles::getVariable(const std::string &name,
                                                             const std::string &needed_by) const
{
    return const_cast<BaseParticles *>(this)->getVariable<DataType>(name, needed_by);
}

template <typename DataType>
bool BaseParticles::hasVariable(const std::string &name) const
{
    return registry<DataType>().variables.count(name) != 0;
}

template <typename DataType>
const std::vector<std::string> &BaseParticles::variableNames() const
{
    return registry<DataType>().names;
}
} // namespace bodyfit
