// The neighbours of each particle within its own body, from a cell-linked list over the body's
// bounding box. update() rebuilds it after particles move (every relaxation step).
#pragma once

#include "cell_linked_list.h"
#include "sph_body.h"

namespace bodyfit
{
class InnerRelation
{
  public:
    explicit InnerRelation(SPHBody &body)
        : body_(body), cell_list_(body.shape().boundingBox().expanded(2.0 * body.kernel().cutoffRadius()),
                                  body.kernel().cutoffRadius())
    {
        update();
    }

    void update() { cell_list_.build(body_.particles().positions()); }

    /** Reorders every particle variable into cell order, so that particles close in space are close
     *  in memory, and rebuilds the list. Particle indices change; the configuration does not. */
    void sortParticlesByCell()
    {
        update();
        const auto &order = cell_list_.particlesInCellOrder();
        body_.particles().reorder(std::vector<std::size_t>(order.begin(), order.end()));
        update();
    }

    /** f(j, r_i - r_j, |r_i - r_j|) for every neighbour j of particle i. */
    template <typename Function>
    void forEachNeighbor(std::size_t i, const Function &f) const
    {
        cell_list_.forEachNeighbor(body_.particles().positions()[i], i, f);
    }

    SPHBody &body() const { return body_; }
    const CellLinkedList &cellLinkedList() const { return cell_list_; }

  private:
    SPHBody &body_;
    CellLinkedList cell_list_;
};
} // namespace bodyfit
