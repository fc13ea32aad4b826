// The files a relaxation case leaves in the output folder, all named after a prefix:
//   <prefix>_particles.vtp     ParaView: points with Volume, Phi, Normal and the other variables
//   <prefix>_particles.csv     x,y,z,volume,... one row per particle
//   <prefix>_particles.reload  binary positions and volumes, read back bit for bit by --reload
//   <prefix>_history.csv       the diagnostics history
#pragma once

#include "particle_output.h"
#include "relaxation_diagnostics.h"
#include "sph_body.h"

#include <string>
#include <vector>

namespace bodyfit
{
/** What a reload file of the body records about it: its name, dx and its system's domain. */
ReloadIdentity reloadIdentityOf(const SPHBody &body);

/** Writes the four files; returns their paths, in the order listed above (history first). */
std::vector<std::string> writeRelaxationOutput(const SPHBody &body, const DiagnosticsHistory &history,
                                               const std::string &prefix);
} // namespace bodyfit
