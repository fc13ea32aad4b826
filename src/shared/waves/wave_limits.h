// What linear theory says of regular waves at a depth, beyond the wave number: how fast their
// energy travels (the group velocity) and how high they can be before they break (Miche's
// steepness limit H = 0.142 L tanh(kh), and the depth limit H = 0.78 h).
#pragma once

#include "base_data_type.h"

namespace bodyfit
{
/** Linear group velocity at depth h: (omega / k) (1 + 2kh / sinh 2kh) / 2. */
Real groupVelocity(Real omega, Real depth, Real g);

/** The highest regular wave of angular frequency omega at that depth: the lower of Miche's limit
 *  and 0.78 h. */
Real breakingWaveHeight(Real omega, Real depth, Real g);
} // namespace bodyfit
