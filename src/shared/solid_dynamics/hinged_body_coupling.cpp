#include "hinged_body_coupling.h"

#include <chrono>
#include <cmath>

namespace bodyfit
{
HingedBodyCoupling::HingedBodyCoupling(SPHBody &solid, SPHBody &fluid, const HingedBodyProperties &properties,
                                       Real load_scale)
    : solid_(solid), hinge_(properties), motion_(solid, properties.hinge), load_(solid, fluid), load_scale_(load_scale)
{
    if (!(load_scale > 0.0) || !std::isfinite(load_scale))
        throw InputError("hinged body '" + solid.name() + "': the load scale must be positive and finite");
}

void HingedBodyCoupling::release(Real time)
{
    hinge_.setState(time, 0.0, 0.0);
    released_ = true;
}

FluidLoad HingedBodyCoupling::load()
{
    FluidLoad load = load_.measure(hinge_.properties().hinge);
    load.pressure_force *= load_scale_, load.viscous_force *= load_scale_, load.torque *= load_scale_;
    return load;
}

void HingedBodyCoupling::acousticStep(Real dt)
{
    if (!released_)
        return;
    const FluidLoad now = load();
    const auto start = std::chrono::steady_clock::now();
    hinge_.setLoad(now.force(), now.torque);
    hinge_.advance(dt);
    simbody_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    motion_.setState({hinge_.angle(), hinge_.angularVelocity(), hinge_.angularAcceleration()});
    motion_.exec();
    solid_.updateCellLinkedList();
}

void HingedBodyCoupling::save(RestartState &state, const std::string &prefix) const
{
    state.counters.emplace_back(prefix + "released", released_ ? 1 : 0);
    state.values.emplace_back(prefix + "time", hinge_.time());
    state.values.emplace_back(prefix + "angle", hinge_.angle());
    state.values.emplace_back(prefix + "angular_velocity", hinge_.angularVelocity());
    state.values.emplace_back(prefix + "previous_step", hinge_.previousStep());
    state.values.emplace_back(prefix + "angular_acceleration", motion_.state().angular_acceleration);
    state.values.emplace_back(prefix + "simbody_seconds", simbody_seconds_);
}

void HingedBodyCoupling::restore(const RestartState &state, const std::string &prefix)
{
    released_ = state.counter(prefix + "released") != 0;
    simbody_seconds_ = state.value(prefix + "simbody_seconds");
    if (!released_)
        return;
    hinge_.setState(state.value(prefix + "time"), state.value(prefix + "angle"), state.value(prefix + "angular_velocity"),
                    state.value(prefix + "previous_step"));
    motion_.setState({hinge_.angle(), hinge_.angularVelocity(), state.value(prefix + "angular_acceleration")});
}
} // namespace bodyfit
