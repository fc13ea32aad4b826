// The neighbours of each particle of a body in the other bodies it sees (a fluid's walls, a
// wall's fluid), from their cell-linked lists. A contact body's list is built when the relation is
// made; a body that moves (a flap, a wave maker) rebuilds its own after moving. With
// keepPairLists, update() also lists each particle's candidates in every contact body, and loops
// read a list while neither body's cell list has been rebuilt since it was made: a tank's walls
// through their list until the next update, a moving body through its cells from its first move.
#pragma once

#include "contact_pair_list.h"
#include "inner_relation.h"
#include "sph_body.h"

#include <vector>

namespace bodyfit
{
class ContactRelation
{
  public:
    /** Throws InputError for a contact body that is the body itself or whose smoothing length
     *  differs (pairs are found within the contact body's cut-off). */
    ContactRelation(SPHBody &body, const std::vector<SPHBody *> &contact_bodies);

    std::size_t numberOfContacts() const { return contacts_.size(); }
    SPHBody &contactBody(std::size_t k) const { return *contacts_[k]; }
    const std::vector<SPHBody *> &contactBodies() const { return contacts_; }

    /** f(j, r_i - r_j, |r_i - r_j|) for every particle j of contact body k near particle i. */
    template <typename Function>
    void forEachNeighbor(std::size_t k, std::size_t i, const Function &f) const
    {
        const Vecd &point = body_.particles().positions()[i];
        const CellLinkedList &cells = contacts_[k]->cellLinkedList();
        if (readsPairList(k))
            pair_lists_[k].forEachNeighbor(i, point, contacts_[k]->particles().positions(), f);
        else
            cells.forEachNeighbor(point, std::size_t(-1), f);
    }

    /** True when loops over contact body k read its pair list now (kept, and neither body's cell
     *  list rebuilt since the list was made), false when they search its cells. */
    bool readsPairList(std::size_t k) const
    {
        return !pair_lists_.empty() && pair_lists_[k].matches(body_.cellLinkedList(), contacts_[k]->cellLinkedList());
    }

    /** Keeps a pair list per contact body from the next update() on, of the pairs within the
     *  cut-off plus `skin`: they hold every pair within the cut-off until the body's particles have
     *  moved `skin` from where they were at the update. */
    void keepPairLists(Real skin);
    Real pairListSkin() const { return pair_list_skin_; }
    /** Rebuilds the pair lists, if kept; call it after the body's own cell list was rebuilt. */
    void update();
    /** The same, around any point (an observer's, a probe's). */
    template <typename Function>
    void forEachNeighborOfPoint(std::size_t k, const Vecd &point, const Function &f) const
    {
        contacts_[k]->cellLinkedList().forEachNeighbor(point, std::size_t(-1), f);
    }

    SPHBody &body() const { return body_; }

  private:
    SPHBody &body_;
    std::vector<SPHBody *> contacts_;
    std::vector<ContactPairList> pair_lists_; // one per contact body, if kept
    Real pair_list_skin_ = 0.0;
};

/** Inner and contact neighbours together, as most fluid dynamics need. */
class ComplexRelation
{
  public:
    ComplexRelation(InnerRelation &inner, ContactRelation &contact);
    InnerRelation &inner() const { return inner_; }
    ContactRelation &contact() const { return contact_; }
    SPHBody &body() const { return inner_.body(); }
    /** Rebuilds the body's own lists, then the contact pair lists if kept; contact bodies update
     *  their own cell lists. */
    void update()
    {
        inner_.update();
        contact_.update();
    }

  private:
    InnerRelation &inner_;
    ContactRelation &contact_;
};
} // namespace bodyfit
