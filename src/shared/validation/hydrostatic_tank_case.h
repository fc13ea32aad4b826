// The hydrostatic tank, in any dimension: water H = 1 m deep at rest in a closed tank (walls 4 dx
// thick, a box less a box), g = 9.81 m/s^2 along the last axis, c0 = 10 sqrt(gH), h = 1.3 dx. The
// particles start body-fitted: water and walls relaxed together with the fluid's own kernel (a
// square lattice under compression is not a stable arrangement and keeps rearranging), then the
// water compressed along the vertical as the hydrostatic density asks, since density summation
// recomputes rho from the arrangement. What settling remains is damped over the whole fluid for
// the first `settle` seconds. The 2-D and 3-D case mains give the tank's size and defaults.
#pragma once

#include "base_data_type.h"

#include <string>

namespace bodyfit
{
struct HydrostaticTankSetup
{
    std::string name;   // the case's name (default output folder output/<name>)
    Vecd tank_size;     // inside of the tank; water fills it to depth 1 m along the last axis
    int resolution;     // cells across the water depth, CI default
    double end_time;    // physical seconds, CI default
    // --check's bound on the RMS speed over sqrt(gH) with the unlimited dissipation: the
    // aim of 1e-3 where the case's default resolution meets it, more where it does not.
    double rms_bound;
};

/** Runs the case with the command line; returns the exit status (2 bad input, 1 a --check bound
 *  failed). */
int runHydrostaticTankCase(int argc, char *argv[], const HydrostaticTankSetup &setup);
} // namespace bodyfit
