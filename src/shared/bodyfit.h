// Everything a case program needs, in the order the method uses it.
#pragma once

#include "asset_path.h"
#include "bodyfit_error.h"
#include "command_line.h"
#include "sph_system.h"
#include "timer.h"

#include "composite_shape.h"
#include "level_set_shape.h"
#include "triangle_mesh_shape.h"

#include "lattice_generator.h"
#include "sph_body.h"

#include "inner_relation.h"
#include "relaxation_loop.h"
#include "relaxation_step.h"

#include "relaxation_diagnostics.h"
#include "run_summary.h"

#include "body_output.h"
#include "particle_output.h"
#include "particle_ply.h"
#include "slice_picture.h"
