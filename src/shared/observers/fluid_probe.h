// Probes: a fluid variable interpolated at an observer body's points by kernel sums over the
// fluid, Shepard-normalised (sum W V_j f_j / sum W V_j), so a probe near a wall or the free
// surface, where the fluid's support is cut, still reads the value of the fluid around it rather
// than a fraction of it. The result is the observer's variable of the same name (zero where no
// fluid particle is within the cut-off), but for "Position" and "Volume", the observer's own,
// whose interpolations are kept in "ProbedPosition" and "ProbedVolume" so that the probe's
// points and volumes stay as they are; "ProbeWeight" holds
// sum W V_j, the support the fluid gives the point (1 inside the fluid).
#pragma once

#include "contact_relation.h"
#include "particle_dynamics.h"

#include <string>
#include <vector>

namespace bodyfit
{
template <typename DataType>
class FluidProbe : public LocalDynamics
{
  public:
    /** observer_to_fluid: the observer body's contact relation; its contact bodies are the fluid
     *  read from (and its mirror image in a symmetry plane, if any), each of which must have the
     *  variable. */
    FluidProbe(ContactRelation &observer_to_fluid, const std::string &variable_name)
        : LocalDynamics(observer_to_fluid.body()), contact_(observer_to_fluid),
          kernel_(requireFluid(observer_to_fluid).kernel()),
          value_(particles_.template registerVariable<DataType>(resultName(variable_name), zero())),
          weight_(particles_.template registerVariable<Real>("ProbeWeight", 0.0))
    {
        for (SPHBody *fluid : observer_to_fluid.contactBodies())
        {
            fluid_volume_.push_back(&fluid->particles().volumes());
            fluid_value_.push_back(&fluid->particles().template getVariable<DataType>(variable_name, "FluidProbe"));
        }
    }

    void interaction(std::size_t i, Real)
    {
        DataType sum = zero();
        Real weight = 0.0;
        for (std::size_t k = 0; k < fluid_value_.size(); ++k)
        {
            const ParticleVariable<Real> &volume = *fluid_volume_[k];
            const ParticleVariable<DataType> &value = *fluid_value_[k];
            contact_.forEachNeighbor(k, i, [&](std::size_t j, const Vecd &, Real r) {
                const Real w = kernel_.W(r) * volume[j];
                sum += w * value[j];
                weight += w;
            });
        }
        value_[i] = weight > 0.0 ? DataType(sum / weight) : zero();
        weight_[i] = weight;
    }
    /** The probed value at observer point i after exec. */
    const DataType &value(std::size_t i) const { return value_[i]; }
    const std::vector<DataType> &values() const { return value_; }
    Real weight(std::size_t i) const { return weight_[i]; }

    /** The observer's variable that holds the probed values of `variable_name`. */
    static std::string resultName(const std::string &variable_name)
    {
        return variable_name == "Position" || variable_name == "Volume" ? "Probed" + variable_name : variable_name;
    }

  private:
    static DataType zero()
    {
        if constexpr (std::is_arithmetic_v<DataType>)
            return DataType(0);
        else
            return DataType::Zero();
    }
    static SPHBody &requireFluid(ContactRelation &contact)
    {
        if (contact.numberOfContacts() == 0)
            throw InputError("probe on '" + contact.body().name() + "' needs a contact relation to the fluid");
        return contact.contactBody(0);
    }

    ContactRelation &contact_;
    const WendlandC2Kernel kernel_;
    std::vector<const ParticleVariable<Real> *> fluid_volume_;
    std::vector<const ParticleVariable<DataType> *> fluid_value_;
    ParticleVariable<DataType> &value_;
    ParticleVariable<Real> &weight_;
};

using PressureProbe = FluidProbe<Real>;
using VelocityProbe = FluidProbe<Vecd>;
} // namespace bodyfit
