// How much of a linear field's gradient the SPH pressure term -(p_i + p_j) dW_ij/r_ij r_ij V_j
// recovers on a full lattice: the second moment sum_j V_j (-dW_ij/r_ij) x_ij^2, 1 in the
// continuum but below it on a lattice (about 0.97 at h = 1.3 dx). A fluid at rest settles where
// the discrete pressure gradient balances gravity, so at a pressure gradient rho g over this
// figure; dividing the pressure term (and, as its adjoint, the velocity divergence) by it makes
// the hydrostatic state exact on lattice-like particles, and keeps both conservative, as the
// density summation's division by the lattice kernel sum does for the density.
#pragma once

#include "wendland_c2_kernel.h"

namespace bodyfit
{
Real latticeGradientConsistency(const WendlandC2Kernel &kernel, Real dx);
} // namespace bodyfit
