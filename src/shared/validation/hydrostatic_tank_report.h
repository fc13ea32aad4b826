// What the hydrostatic tank records and asserts: a CSV row per sample (energies, the bottom's
// pressure, the RMS speed), and at the end the settled state against rho0 g H and a flat surface,
// with --check's bounds.
#pragma once

#include "atomic_file.h"
#include "contact_relation.h"
#include "fluid_energy.h"
#include "fluid_probe.h"
#include "hydrostatic_tank.h"
#include "inner_relation.h"
#include "particle_dynamics.h"

#include <vector>

namespace bodyfit
{
class HydrostaticTankRecord
{
  public:
    /** Opens `<name>_series.csv` in the output folder (written whole by report()); the probes read
     *  the water through `probes_water`. */
    HydrostaticTankRecord(HydrostaticTank &tank, ContactRelation &probes_water, const HydrostaticTankOptions &options);
    /** One row at time t. A probe's bottom pressure is its Shepard-interpolated pressure plus
     *  rho0 g times its interpolated height: what the hydrostatic gradient gives at the bottom.
     *  From 1 s after the settling on, each probe's pressure is summed and the energy's growth
     *  watched (a single sample carries the acoustic noise, rho0 c0 times the noise speed). */
    void sample(Real t);
    /** Writes the CSV and the water's VTP, prints the settled state; with --check returns 1 if a
     *  bound fails, else 0. */
    int report(const FluidTimeStepper &stepper, ComplexRelation &water_complex);

  private:
    HydrostaticTank &tank_;
    const HydrostaticTankOptions options_;
    InteractionDynamics<PressureProbe> pressure_;
    InteractionDynamics<FluidProbe<Vecd>> height_;
    ReduceDynamics<FluidMechanicalEnergy> energy_;
    AtomicFileWriter series_;
    std::vector<Real> p_now_, p_sums_;
    Real energy_after_settling_ = 0.0, largest_energy_growth_ = 0.0, rms_ = 0.0;
    int watched_ = 0;
};
} // namespace bodyfit
