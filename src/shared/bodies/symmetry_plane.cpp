#include "symmetry_plane.h"
#include "number_text.h"

#include <cmath>

namespace bodyfit
{
void SymmetryPlane::check() const
{
    if (axis < 0 || axis >= Dimensions)
        throw InputError("symmetry plane: axis " + std::to_string(axis) + " is not one of the " + std::to_string(Dimensions) + " axes");
    if (!std::isfinite(at))
        throw InputError("symmetry plane: its position must be finite");
    if (side != 1.0 && side != -1.0)
        throw InputError("symmetry plane: the side kept must be +1 or -1");
}

std::string SymmetryPlane::text() const
{
    const char *names[] = {"x", "y", "z"};
    return std::string(names[axis]) + " = " + shortNumber(at);
}

void mirrorSolidAcross(SPHBody &solid, const SymmetryPlane &plane, Real reach)
{
    plane.check();
    BaseParticles &particles = solid.particles();
    std::vector<std::size_t> kept, images;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const Real d = plane.distance(particles.positions()[i]);
        if (d >= 0.0)
            kept.push_back(i);
        if (d >= 0.0 && d < reach)
            images.push_back(i);
    }
    if (images.empty())
        throw InputError("body '" + solid.name() + "' has no particle within " + shortNumber(reach) +
                         " in front of the symmetry plane " + plane.text() + " to mirror");
    // Indices of the kept particles after the thinning: the images' sources are among them.
    std::vector<std::size_t> new_index(particles.size(), 0);
    for (std::size_t k = 0; k < kept.size(); ++k)
        new_index[kept[k]] = k;
    for (std::size_t &source : images)
        source = new_index[source];
    const std::size_t first_image = kept.size();
    particles.reorder(kept);
    particles.appendCopies(images);
    for (const std::string &name : particles.vectorVariableNames())
    {
        std::vector<Vecd> &values = particles.getVariable<Vecd>(name);
        const bool is_position = &values == &particles.positions();
        for (std::size_t i = first_image; i < particles.size(); ++i)
            values[i] = is_position ? plane.mirrorPoint(values[i]) : plane.mirrorVector(values[i]);
    }
    for (const std::string &name : particles.variableNames<Matd>())
    {
        std::vector<Matd> &values = particles.getVariable<Matd>(name);
        for (std::size_t i = first_image; i < particles.size(); ++i)
            values[i] = plane.mirrorTensor(values[i]);
    }
    solid.updateCellLinkedList();
}
} // namespace bodyfit
