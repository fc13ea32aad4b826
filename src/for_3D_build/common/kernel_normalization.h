// Normalisation factor of the Wendland C2 kernel in 3-D: 21 / (16 pi h^3).
#pragma once

#include "base_data_type.h"
#include <cmath>

namespace bodyfit
{
inline Real wendlandC2Normalization(Real h) { return 21.0 / (16.0 * M_PI * h * h * h); }
} // namespace bodyfit
