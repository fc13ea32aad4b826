#include "fluid_contact.h"

namespace bodyfit
{
FluidContact::FluidContact(SPHBody &fluid, const std::string &needed_by)
    : body(fluid), material(fluid.material<WeaklyCompressibleFluid>()),
      mass(fluid.particles().getVariable<Real>("Mass", needed_by)), pressure(fluid.particles().getVariable<Real>("Pressure", needed_by)), volume(fluid.particles().volumes()),
      velocity(fluid.particles().getVariable<Vecd>("Velocity", needed_by)),
      correction(fluid.particles().hasVariable<Matd>("KernelGradientCorrection")
                     ? &fluid.particles().getVariable<Matd>("KernelGradientCorrection", needed_by)
                     : nullptr)
{
}

FluidContacts::FluidContacts(const std::vector<ContactRelation *> &relations, const std::string &needed_by)
{
    for (ContactRelation *relation : relations)
        for (SPHBody *contact : relation->contactBodies())
        {
            if (contact->role() == BodyRole::Observer)
                throw InputError(needed_by + ": contact body '" + contact->name() +
                                 "' is an observer, neither a wall nor a fluid");
            if (contact->role() == BodyRole::Fluid)
                fluids.emplace_back(*contact, needed_by);
            else
                walls.emplace_back(*contact, needed_by);
        }
}
} // namespace bodyfit
