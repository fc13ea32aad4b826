#include "fitted_start.h"
#include "atomic_file.h"
#include "body_output.h"
#include "particle_output.h"
#include "particle_reload.h"

#include <cmath>
#include <filesystem>
#include <system_error>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <memory>
#include <sstream>

namespace bodyfit
{
namespace
{
std::string fittingKey(const std::vector<SPHBody *> &bodies, const FittingSettings &fitting, const std::string &set_up)
{
    std::ostringstream key;
    key << std::setprecision(17) << set_up << (set_up.empty() || set_up.back() == '\n' ? "" : "\n") << "dx "
        << bodies.front()->dx() << "\n";
    for (const SPHBody *body : bodies)
        key << "body " << body->name() << " smoothing_ratio " << body->smoothingRatio() << "\n";
    key << "relax_steps " << fitting.relax_steps << "\nperturbation " << fitting.perturbation << "\nseed " << fitting.seed
        << "\n";
    return key.str();
}

std::string fileText(const std::string &path)
{
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string reloadPath(const std::string &folder, const SPHBody &body) { return folder + "/" + body.name() + ".reload"; }

void relaxAndWrite(const std::vector<SPHBody *> &bodies, const std::string &folder, const FittingSettings &fitting)
{
    const SPHSystem &system = bodies.front()->system();
    SPHSystem scratch(system.domain(), system.referenceSpacing());
    std::vector<std::unique_ptr<SPHBody>> copies;
    std::vector<SPHBody *> relaxed;
    for (const SPHBody *body : bodies)
    {
        copies.push_back(std::make_unique<SPHBody>(scratch, body->name(), body->sharedShape(), body->smoothingRatio()));
        relaxed.push_back(copies.back().get());
    }
    fitTogether(relaxed, fitting);
    for (SPHBody *body : relaxed)
        writeReloadFile(reloadPath(folder, *body), body->particles(), reloadIdentityOf(*body));
}
} // namespace

bool fitOrReload(const std::vector<SPHBody *> &bodies, const std::string &folder, const FittingSettings &fitting,
                 const std::string &set_up)
{
    if (bodies.empty())
        return false;
    requireFittingSettings(fitting);
    for (const SPHBody *body : bodies)
        if (!body->hasShape())
            throw InputError("body '" + body->name() + "' has no shape to fit particles to");
    const std::string key_path = folder + "/fitting.txt", key = fittingKey(bodies, fitting, set_up);
    bool whole = !fitting.regenerate && fileText(key_path) == key;
    std::error_code error; // a file that cannot be looked up is not there
    for (const SPHBody *body : bodies)
        whole = whole && std::filesystem::exists(reloadPath(folder, *body), error);
    if (!whole)
    {
        createDirectories(folder);
        std::filesystem::remove(key_path); // the folder is not whole again until the key is rewritten
        relaxAndWrite(bodies, folder, fitting);
        AtomicFileWriter key_file(key_path);
        key_file.stream() << key;
        key_file.commit();
    }
    const Real cell_volume = std::pow(bodies.front()->dx(), Dimensions);
    for (SPHBody *body : bodies)
    {
        const std::size_t lattice_count = body->particles().size();
        const std::string path = reloadPath(folder, *body);
        reloadParticles(*body, path);
        const std::string problem = "'" + path + "' (body-fitted particles of " + body->name() + ") ";
        if (body->particles().size() != lattice_count)
            throw InputError(problem + "holds " + std::to_string(body->particles().size()) + " particles, the body's lattice " +
                             std::to_string(lattice_count) + ": it was changed or made otherwise; run with --regenerate");
        for (const Real volume : body->particles().volumes())
            if (!(std::abs(volume / cell_volume - 1.0) <= 1e-9))
                throw InputError(problem + "holds a particle volume of " + std::to_string(volume) + ", not the lattice's " +
                                 std::to_string(cell_volume) + ": it was changed or made otherwise; run with --regenerate");
    }
    return !whole;
}
} // namespace bodyfit
