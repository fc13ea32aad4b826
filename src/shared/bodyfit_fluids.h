// Everything a weakly-compressible fluid case composes its scheme from, beside bodyfit.h: the
// fluid's and its walls' state, the time steps, the terms of the dual-criteria scheme (each a
// local dynamics on an inner relation and any contact relations), the checks, the probes, the
// options and the estimate shared by fluid cases, and the stepper that runs the usual scheme in
// one call. It lives beside bodyfit.h, not in fluid_dynamics/, because it also includes the
// observers, which include fluid_dynamics/.
#pragma once

#include "bodyfit.h"
#include "box_tank_shape.h"
#include "damping_zone.h"
#include "density_relaxation.h"
#include "density_summation.h"
#include "fluid_case_options.h"
#include "fluid_health_check.h"
#include "fluid_input_checks.h"
#include "fluid_particles.h"
#include "fluid_probe.h"
#include "fluid_run_estimate.h"
#include "fluid_time_step.h"
#include "fluid_time_stepper.h"
#include "gravity_acceleration.h"
#include "pressure_relaxation.h"
#include "rigid_solid.h"
#include "stop_request.h"
#include "surge_front.h"
#include "time_series_csv.h"
#include "transport_velocity_correction.h"
#include "viscous_acceleration.h"
#include "weakly_compressible_fluid.h"
