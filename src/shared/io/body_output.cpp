#include "body_output.h"
#include "particle_output.h"

namespace bodyfit
{
void writeRelaxationOutput(const SPHBody &body, const DiagnosticsHistory &history, const std::string &prefix)
{
    const SPHSystem &system = body.system();
    history.writeCsv(system.outputPath(prefix + "_history.csv"));
    writeParticlesVtp(system.outputPath(prefix + "_particles.vtp"), body.particles());
    writeParticlesCsv(system.outputPath(prefix + "_particles.csv"), body.particles());
    writeReloadFile(system.outputPath(prefix + "_particles.reload"), body.particles());
}
} // namespace bodyfit
