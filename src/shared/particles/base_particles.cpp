#include "base_particles.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bodyfit
{
BaseParticles::BaseParticles()
{
    positions_ = &registerVariable<Vecd>("Position", Vecd::Zero());
    volumes_ = &registerVariable<Real>("Volume", 0.0);
}

void BaseParticles::resize(std::size_t number_of_particles)
{
    number_of_particles_ = number_of_particles;
    forEachRegistry([&](auto &reg) {
        for (auto &[name, variable] : reg.variables)
            variable->resize(number_of_particles, reg.initial_values[name]);
    });
    ++ordering_;
}

bool BaseParticles::isRegistered(const std::string &name) const
{
    return ints_.variables.count(name) || reals_.variables.count(name) || vectors_.variables.count(name) ||
           matrices_.variables.count(name);
}

void BaseParticles::addOutputVariable(const std::string &name)
{
    if (!isRegistered(name))
        throw InputError("cannot write particle variable '" + name + "' of " + owner_name_ + ": it is not registered");
    if (!isOutput(name) || output_variables_.empty())
        output_variables_.push_back(name);
}

bool BaseParticles::isOutput(const std::string &name) const
{
    return output_variables_.empty() ||
           std::find(output_variables_.begin(), output_variables_.end(), name) != output_variables_.end();
}

template <typename DataType>
void BaseParticles::reorderVariables(Registry<DataType> &reg, const std::vector<std::size_t> &new_to_old)
{
    ParticleVariable<DataType> permuted;
    for (auto &entry : reg.variables)
    {
        ParticleVariable<DataType> &variable = *entry.second;
        permuted.resize(new_to_old.size());
        for (std::size_t k = 0; k < new_to_old.size(); ++k)
            permuted[k] = variable[new_to_old[k]];
        variable.swap(permuted); // the variable keeps its address; the old values become scratch
    }
}

void BaseParticles::reorder(const std::vector<std::size_t> &new_to_old)
{
    if (new_to_old.size() > number_of_particles_)
        throw std::logic_error("reorder: more new particles than old ones");
    forEachRegistry([&](auto &reg) { reorderVariables(reg, new_to_old); });
    number_of_particles_ = new_to_old.size();
    ++ordering_;
}

void BaseParticles::appendCopies(const std::vector<std::size_t> &sources)
{
    std::vector<std::size_t> new_to_old(number_of_particles_ + sources.size());
    for (std::size_t k = 0; k < number_of_particles_; ++k)
        new_to_old[k] = k;
    for (std::size_t k = 0; k < sources.size(); ++k)
    {
        if (sources[k] >= number_of_particles_)
            throw std::logic_error("appendCopies: no particle " + std::to_string(sources[k]));
        new_to_old[number_of_particles_ + k] = sources[k];
    }
    forEachRegistry([&](auto &reg) { reorderVariables(reg, new_to_old); });
    number_of_particles_ = new_to_old.size();
    ++ordering_;
}
} // namespace bodyfit
