// Structure-of-arrays particle container. Every per-particle quantity is a contiguous
// std::vector registered under a name, so that dynamics, sorting and output can find it
// without the container knowing what the physics is.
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
    template <typename DataType>
    ParticleVariable<DataType> &getVariable(const std::string &name);
    template <typename DataType>
    const ParticleVariable<DataType> &getVariable(const std::string &name) const;
    template <typename DataType>
    bool hasVariable(const std::string &name) const;

    /** Names of the registered scalar and vector variables, in registration order. */
    const std::vector<std::string> &realVariableNames() const { return real_names_; }
    const std::vector<std::string> &vectorVariableNames() const { return vector_names_; }

    /** Permutes or thins out every variable: particle k takes the values of old particle
     *  new_to_old[k]; old particles not listed are removed. */
    void reorder(const std::vector<std::size_t> &new_to_old);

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
    };
    template <typename DataType>
    Registry<DataType> &registry();
    template <typename DataType>
    const Registry<DataType> &registry() const;
    template <typename DataType>
    std::vector<std::string> &names();

    std::size_t number_of_particles_ = 0;
    Registry<Real> reals_;
    Registry<Vecd> vectors_;
    std::vector<std::string> real_names_;
    std::vector<std::string> vector_names_;
    ParticleVariable<Vecd> *positions_ = nullptr;
    ParticleVariable<Real> *volumes_ = nullptr;
};

template <>
inline BaseParticles::Registry<Real> &BaseParticles::registry<Real>() { return reals_; }
template <>
inline BaseParticles::Registry<Vecd> &BaseParticles::registry<Vecd>() { return vectors_; }
template <>
inline const BaseParticles::Registry<Real> &BaseParticles::registry<Real>() const { return reals_; }
template <>
inline const BaseParticles::Registry<Vecd> &BaseParticles::registry<Vecd>() const { return vectors_; }
template <>
inline std::vector<std::string> &BaseParticles::names<Real>() { return real_names_; }
template <>
inline std::vector<std::string> &BaseParticles::names<Vecd>() { return vector_names_; }

template <typename DataType>
ParticleVariable<DataType> &BaseParticles::registerVariable(const std::string &name,
                                                            const DataType &initial_value)
{
    auto &reg = registry<DataType>();
    auto found = reg.variables.find(name);
    if (found != reg.variables.end())
        return *found->second;
    auto variable = std::make_unique<ParticleVariable<DataType>>(number_of_particles_, initial_value);
    ParticleVariable<DataType> &result = *variable;
    reg.variables.emplace(name, std::move(variable));
    reg.initial_values.emplace(name, initial_value);
    names<DataType>().push_back(name);
    return result;
}

template <typename DataType>
ParticleVariable<DataType> &BaseParticles::getVariable(const std::string &name)
{
    auto &reg = registry<DataType>();
    auto found = reg.variables.find(name);
    if (found == reg.variables.end())
        throw std::logic_error("particle variable '" + name + "' is not registered");
    return *found->second;
}

template <typename DataType>
const ParticleVariable<DataType> &BaseParticles::getVariable(const std::string &name) const
{
    return const_cast<BaseParticles *>(this)->getVariable<DataType>(name);
}

template <typename DataType>
bool BaseParticles::hasVariable(const std::string &name) const
{
    return registry<DataType>().variables.count(name) != 0;
}
} // namespace bodyfit
