#include "multi_body_fitting.h"
#include "lattice_generator.h"
#include "multi_body_relaxation.h"

namespace bodyfit
{
void requireFittingSettings(const FittingSettings &fitting)
{
    if (fitting.relax_steps < 0 || !(fitting.perturbation >= 0.0 && fitting.perturbation <= 0.5))
        throw InputError("body-fitted particles need relaxation steps >= 0 and a perturbation in [0, 0.5] dx");
}

void placeLattices(const std::vector<SPHBody *> &bodies, const FittingSettings &fitting)
{
    requireFittingSettings(fitting);
    if (bodies.size() < 2)
        throw InputError("fitting bodies together needs at least two bodies (one body alone is relaxed by relaxToEquilibrium)");
    for (const SPHBody *body : bodies)
    {
        if (!body->hasShape())
            throw InputError("body '" + body->name() + "' has no shape to fit particles to");
        if (&body->system() != &bodies.front()->system())
            throw InputError("bodies fitted together must belong to one system: '" + body->name() + "' does not");
    }
    std::uint64_t seed = fitting.seed;
    for (SPHBody *body : bodies)
    {
        generateLatticeParticles(*body);
        perturbPositions(body->particles(), fitting.perturbation * body->dx(), seed++);
    }
}

std::vector<Real> relaxTogether(const std::vector<SPHBody *> &bodies, int steps, const std::function<void(int)> &after_step)
{
    RelaxationOptions no_removal;
    no_removal.close_pair_interval = 0;
    MultiBodyRelaxation relaxation(bodies, no_removal);
    for (std::size_t k = 0; k < bodies.size(); ++k)
        relaxation.step(k).probeNearSurfaceOnly(true);
    for (int step = 1; step <= steps; ++step)
    {
        relaxation.exec();
        if (after_step)
            after_step(step);
    }
    std::vector<Real> time_steps;
    for (std::size_t k = 0; k < bodies.size(); ++k)
        time_steps.push_back(relaxation.step(k).lastTimeStep());
    return time_steps;
}

void fitTogether(const std::vector<SPHBody *> &bodies, const FittingSettings &fitting,
                 const std::function<void(int)> &after_step)
{
    placeLattices(bodies, fitting);
    relaxTogether(bodies, fitting.relax_steps, after_step);
}
} // namespace bodyfit
