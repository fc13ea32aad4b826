// The neighbours of each particle within its own body, from the body's pair list or cell-linked list.
// update() rebuilds the list after particles move (every relaxation step, every fluid
// configuration update).
#pragma once

#include "sph_body.h"

namespace bodyfit
{
class InnerRelation
{
  public:
    explicit InnerRelation(SPHBody &body) : body_(body) { update(); }

    void update() { body_.updateNeighbourLists(); }
    /** See SPHBody::sortParticlesByCell. */
    void sortParticlesByCell() { body_.sortParticlesByCell(); }

    /** f(j, r_i - r_j, |r_i - r_j|) for every neighbour j of particle i, from the body's pair
     *  list if it keeps one, else from its cells. */
    template <typename Function>
    void forEachNeighbor(std::size_t i, const Function &f) const
    {
        if (const VerletList *pairs = body_.pairList())
            pairs->forEachNeighbor(i, f);
        else
            body_.cellLinkedList().forEachNeighbor(body_.particles().positions()[i], i, f);
    }

    SPHBody &body() const { return body_; }
    const CellLinkedList &cellLinkedList() const { return body_.cellLinkedList(); }

  private:
    SPHBody &body_;
};
} // namespace bodyfit
