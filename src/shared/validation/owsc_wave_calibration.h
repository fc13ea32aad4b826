// The piston's stroke calibrated in the empty tank, as a flume is calibrated before the model goes
// in: lattice runs without flap or base, at the case's spacing, kernel and sound speed, until WP04
// sees the target height (calibrateWaveHeight). Biesel's stroke makes the target at the piston, but
// the waves lose height on the way to WP04. The gain is kept in <output>/wave_calibration_dx<dx>.txt
// with the wave, spacing and kernel it belongs to, and reused while they match and it is sound.
#pragma once

#include "owsc_run.h"

#include <string>

namespace bodyfit::owsc
{
/** The stroke gain that makes settings.wave_height at WP04 in the empty tank, within 3 %. */
Real calibratedStrokeGain(const RunSettings &settings, Real dx, Real c0, int threads, const std::string &output,
                          bool regenerate);
} // namespace bodyfit::owsc
