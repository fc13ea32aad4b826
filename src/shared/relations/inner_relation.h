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

    /** sum + f(j, r_i - r_j, |r_i - r_j|) over every neighbour j of particle i, for loops that
     *  only add up (see VerletList::sumOverNeighbors). */
    template <typename Sum, typename Function>
    Sum sumOverNeighbors(std::size_t i, Sum sum, const Function &f) const
    {
        if (const VerletList *pairs = body_.pairList())
            return pairs->sumOverNeighbors(i, sum, f);
        return body_.cellLinkedList().sumOverNeighbors(body_.particles().positions()[i], i, sum, f);
    }

    SPHBody &body() const { return body_; }
    const CellLinkedList &cellLinkedList() const { return body_.cellLinkedList(); }

  private:
    SPHBody &body_;
};
} // namespace bodyfit
