#include "particle_reload.h"
#include "number_text.h"
#include "body_output.h"
#include "particle_output.h"

#include <cmath>
#include <sstream>

namespace bodyfit
{
void reloadParticles(SPHBody &body, const std::string &path)
{
    BaseParticles read;
    ReloadIdentity file;
    readReloadFile(path, read, &file);
    if (file.known)
    {
        const ReloadIdentity body_identity = reloadIdentityOf(body);
        // dx and the domain come from the same options and mesh in both runs, so they agree to
        // rounding; a translated body or another spacing differs by far more than this.
        const Real tolerance = 1e-9 * body.dx();
        std::string mismatch;
        if (file.body_name != body_identity.body_name)
            mismatch = "the file holds body '" + file.body_name + "'";
        else if (!(std::abs(file.dx - body_identity.dx) <= tolerance))
            mismatch = "the file's dx is " + shortNumber(file.dx) + ", the body's " + shortNumber(body_identity.dx);
        else if (!((file.domain.lower - body_identity.domain.lower).cwiseAbs().maxCoeff() <= tolerance &&
                   (file.domain.upper - body_identity.domain.upper).cwiseAbs().maxCoeff() <= tolerance))
        {
            std::ostringstream text;
            text.precision(6);
            text << "the file's domain is (" << file.domain.lower.transpose() << ") to (" << file.domain.upper.transpose()
                 << "), the body's (" << body_identity.domain.lower.transpose() << ") to ("
                 << body_identity.domain.upper.transpose() << ")";
            mismatch = text.str();
        }
        if (!mismatch.empty())
            throw InputError(path + ": a reload file of another body, spacing or domain: " + mismatch +
                             " (this is body '" + body.name() + "' at dx = " + shortNumber(body.dx()) + ")");
    }
    BoundingBox allowed = body.system().domain();
    if (body.hasShape())
    {
        const BoundingBox box = body.shape().boundingBox().expanded(body.dx());
        allowed = BoundingBox(allowed.lower.cwiseMax(box.lower), allowed.upper.cwiseMin(box.upper));
    }
    const auto &positions = read.positions();
    for (std::size_t i = 0; i < positions.size(); ++i)
        if (!allowed.contains(positions[i]))
        {
            std::ostringstream message;
            message.precision(6);
            message << path << ": particle " << i << " at (" << positions[i].transpose() << ") lies outside body '"
                    << body.name() << "' (" << allowed.lower.transpose() << " to " << allowed.upper.transpose()
                    << "): a reload file of another body or domain?";
            throw InputError(message.str());
        }
    // A particle's volume is about dx^d: relaxation keeps the lattice's, and other generators give
    // a few per cent either way; zero, negative, huge or non-finite volumes are no particles.
    if (read.size() == 0)
        throw InputError(path + ": the reload file holds no particles for body '" + body.name() + "'");
    const Real cell_volume = std::pow(body.dx(), Dimensions);
    const auto &volumes = read.volumes();
    for (std::size_t i = 0; i < volumes.size(); ++i)
        if (!(volumes[i] > 0.01 * cell_volume && volumes[i] < 100.0 * cell_volume))
            throw InputError(path + ": particle " + std::to_string(i) + " has the volume " + shortNumber(volumes[i]) +
                             ", not within a factor of 100 of dx^" + std::to_string(Dimensions) + " = " +
                             shortNumber(cell_volume) + " of body '" + body.name() + "': a corrupt file or another spacing");
    BaseParticles &particles = body.particles();
    particles.resize(read.size());
    particles.positions() = read.positions();
    particles.volumes() = read.volumes();
}
} // namespace bodyfit
