// The hydrostatic tank, in any dimension: water H = 1 m deep at rest in a closed tank (walls 4 dx
// thick, a box less a box), g = 9.81 m/s^2 along the last axis, c0 = 10 sqrt(gH) by default,
// h = 1.3 dx. The particles start body-fitted: water and walls relaxed together with the fluid's
// own kernel (a square lattice under compression is not a stable arrangement and keeps
// rearranging), then the water compressed along the vertical as the hydrostatic density asks,
// since density summation recomputes rho from the arrangement. What settling remains is damped
// over the whole fluid for the first `settle` seconds. The 2-D and 3-D mains give the tank's size.
#pragma once

#include "fitted_start.h"
#include "fluid_case_options.h"
#include "fluid_run_estimate.h"
#include "fluid_time_stepper.h"
#include "sph_body.h"

#include <string>
#include <vector>

namespace bodyfit
{
/** What a case main fixes: the tank, and the defaults and bound of its CI run. */
struct HydrostaticTankSetup
{
    std::string name;   // the case's name (default output folder output/<name>)
    Vecd tank_size;     // inside of the tank; water fills it to depth 1 m along the last axis
    int resolution;     // cells across the water depth, CI default
    double end_time;    // physical seconds, CI default
    // --check's bound on the RMS speed over sqrt(gH) with the unlimited dissipation: the
    // aim of 1e-3 where the case's default resolution meets it, more where it does not.
    double rms_bound;
    // --check's bound on the bottom pressure's error (fraction of rho0 g H), likewise.
    double pressure_bound;
};

struct HydrostaticTankOptions
{
    RunOptions run;
    FluidCaseOptions fluid;
    double settle = 0.0, skin = 0.0, c0_factor = 10.0;
    FittingSettings fitting;
    std::string normalisation = "arrangement";
    bool riemann_limiter = false;
};

class HydrostaticTankCommandLine : public FluidCaseCommandLine
{
  public:
    explicit HydrostaticTankCommandLine(const HydrostaticTankSetup &setup);
    const HydrostaticTankOptions &options() const { return options_; }

  protected:
    void checkCaseOptions() override;

  private:
    HydrostaticTankOptions options_;
};

/** The water, the walls and the bottom's pressure probes (above its centre first, then a grid of
 *  spacing dx a kernel's reach from the side walls, each a kernel's reach above the bottom), with
 *  lattice particles. */
class HydrostaticTank
{
  public:
    static constexpr Real depth = 1.0, g = 9.81, rho0 = 1000.0, viscosity = 1.0e-3, smoothing_ratio = 1.3;

    HydrostaticTank(const HydrostaticTankSetup &setup, const HydrostaticTankOptions &options);
    /** Particles, steps, memory and time of the run, printed; InputError if it does not fit in memory. */
    void printEstimate(const HydrostaticTankOptions &options) const;
    /** The output folder made; the water and walls body-fitted (fitOrReload, kept in the output
     *  folder) unless --relax-steps is 0, then the water compressed hydrostatically, fluid and
     *  walls at rest. */
    void startAtRest(const HydrostaticTankOptions &options);
    /** The stepper's options for the tank: gravity, sqrt(gH) as the reference speed, and the
     *  pressure term's normalisation and Riemann limiter as the options give them. */
    FluidTimeStepperOptions stepperOptions(const HydrostaticTankOptions &options) const;

    Real speedScale() const { return std::sqrt(g * depth); }
    Vecd gravity() const { return -g * Vecd::Unit(Dimensions - 1); }

    const HydrostaticTankSetup setup;
    const Real dx;
    const Vecd water_top; // the water's upper corner: the tank's size, but 1 m high
    SPHSystem system;
    FluidBody water;
    SolidBody walls;
    ObserverBody probes;
};
} // namespace bodyfit
