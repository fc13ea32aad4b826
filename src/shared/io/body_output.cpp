#include "body_output.h"
#include "particle_output.h"

namespace bodyfit
{
ReloadIdentity reloadIdentityOf(const SPHBody &body)
{
    ReloadIdentity identity;
    identity.known = true;
    identity.body_name = body.name();
    identity.dx = body.dx();
    identity.domain = body.system().domain();
    return identity;
}

std::vector<std::string> writeRelaxationOutput(const SPHBody &body, const DiagnosticsHistory &history,
                                               const std::string &prefix)
{
    const SPHSystem &system = body.system();
    const std::vector<std::string> files = {system.outputPath(prefix + "_history.csv"),
                                            system.outputPath(prefix + "_particles.vtp"),
                                            system.outputPath(prefix + "_particles.csv"),
                                            system.outputPath(prefix + "_particles.reload")};
    history.writeCsv(files[0]);
    writeParticlesVtp(files[1], body.particles());
    writeParticlesCsv(files[2], body.particles());
    writeReloadFile(files[3], body.particles(), reloadIdentityOf(body));
    return files;
}
} // namespace bodyfit
