// Where a part is thinner than about two dx, the lattice holds more layers of particles than can
// sit on its phi = -dx/2 surfaces, and surface bounding presses them together, down to particles
// on top of each other that no kernel gradient can push apart (the Wendland gradient vanishes at
// r = 0). Removing one particle of every such pair lets the others spread into the room.
#pragma once

#include "inner_relation.h"
#include "verlet_list.h"

namespace bodyfit
{
/** Removes every particle that has a neighbour of lower index closer than fraction * dx, then
 *  rebuilds the relation; returns how many were removed. Deterministic for any thread count. */
std::size_t removeCloseParticles(InnerRelation &inner, Real fraction);
/** The same with the neighbours from a Verlet list that is current for the body's particles
 *  (not needsRebuild); the relation is rebuilt only if particles were removed. */
std::size_t removeCloseParticles(InnerRelation &inner, const VerletList &pairs, Real fraction);
} // namespace bodyfit
