#include "base_particles.h"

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
    for (auto &[name, variable] : reals_.variables)
        variable->resize(number_of_particles, reals_.initial_values[name]);
    for (auto &[name, variable] : vectors_.variables)
        variable->resize(number_of_particles, vectors_.initial_values[name]);
}

namespace
{
template <typename DataType>
void permute(ParticleVariable<DataType> &variable, const std::vector<std::size_t> &new_to_old)
{
    ParticleVariable<DataType> permuted(new_to_old.size());
    for (std::size_t k = 0; k < new_to_old.size(); ++k)
        permuted[k] = variable[new_to_old[k]];
    variable.swap(permuted);
}
} // namespace

void BaseParticles::reorder(const std::vector<std::size_t> &new_to_old)
{
    if (new_to_old.size() > number_of_particles_)
        throw std::logic_error("reorder: more new particles than old ones");
    for (auto &entry : reals_.variables)
        permute(*entry.second, new_to_old);
    for (auto &entry : vectors_.variables)
        permute(*entry.second, new_to_old);
    number_of_particles_ = new_to_old.size();
}
} // namespace bodyfit
