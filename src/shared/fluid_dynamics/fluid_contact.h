// The two kinds of body a fluid particle meets beyond its own: a wall (a layer of solid particles,
// fixed or moving) or another fluid (a second phase). Which one a contact body is follows from the
// body itself: a FluidBody is a fluid, every other body with particles is a wall and must carry
// the wall state (initializeWallParticles). Each kind holds what the fluid terms read from it,
// looked up once by name, and finds the neighbours of a point in that body's cell-linked list.
#pragma once

#include "contact_relation.h"
#include "fluid_particles.h"
#include "weakly_compressible_fluid.h"

#include <vector>

namespace bodyfit
{
/** A wall body seen from a fluid: its particles' volume, velocity, acceleration and normal. */
class WallContact
{
  public:
    WallContact(SPHBody &wall, const std::string &needed_by) : body(wall), state(wall, needed_by) {}

    /** f(j, point - r_j, |point - r_j|) for every wall particle j near point. */
    template <typename Function>
    void forEachNeighbor(const Vecd &point, const Function &f) const
    {
        body.cellLinkedList().forEachNeighbor(point, std::size_t(-1), f);
    }

    SPHBody &body;
    WallVariables state;
};

/** Another fluid seen from a fluid (a second phase, or a fluid's mirror image): its material
 *  (rho0, c0) and the state the two-phase Riemann solver and the density sum read; its kernel
 *  gradient correction matrices where it carries them ("KernelGradientCorrection"), else none. */
class FluidContact
{
  public:
    FluidContact(SPHBody &fluid, const std::string &needed_by);

    template <typename Function>
    void forEachNeighbor(const Vecd &point, const Function &f) const
    {
        body.cellLinkedList().forEachNeighbor(point, std::size_t(-1), f);
    }

    SPHBody &body;
    const WeaklyCompressibleFluid &material;
    const std::vector<Real> &mass, &pressure, &volume;
    const std::vector<Vecd> &velocity;
    const std::vector<Matd> *correction;
};

/** The contact bodies of one or more relations, sorted into walls and fluids in the order given.
 *  Throws InputError for an observer among them, or for a wall without the wall state. */
struct FluidContacts
{
    FluidContacts(const std::vector<ContactRelation *> &relations, const std::string &needed_by);
    std::vector<WallContact> walls;
    std::vector<FluidContact> fluids;
};
} // namespace bodyfit
