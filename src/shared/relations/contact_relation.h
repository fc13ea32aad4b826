// The neighbours of each particle of a body in the other bodies it sees (a fluid's walls, a
// wall's fluid), from their cell-linked lists. A contact body's list is built when the relation is
// made; a body that moves (a flap, a wave maker) rebuilds its own after moving.
#pragma once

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
        contacts_[k]->cellLinkedList().forEachNeighbor(body_.particles().positions()[i], std::size_t(-1), f);
    }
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
};

/** Inner and contact neighbours together, as most fluid dynamics need. */
class ComplexRelation
{
  public:
    ComplexRelation(InnerRelation &inner, ContactRelation &contact);
    InnerRelation &inner() const { return inner_; }
    ContactRelation &contact() const { return contact_; }
    SPHBody &body() const { return inner_.body(); }
    /** Rebuilds the body's own list; contact bodies update their own. */
    void update() { inner_.update(); }

  private:
    InnerRelation &inner_;
    ContactRelation &contact_;
};
} // namespace bodyfit
