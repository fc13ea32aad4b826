#include "contact_relation.h"

#include <cmath>

namespace bodyfit
{
ContactRelation::ContactRelation(SPHBody &body, const std::vector<SPHBody *> &contact_bodies)
    : body_(body), contacts_(contact_bodies)
{
    for (SPHBody *contact : contacts_)
    {
        if (contact == nullptr || contact == &body)
            throw InputError("body '" + body.name() + "' cannot be in contact with itself (use its inner relation)");
        const Real h = body.kernel().smoothingLength(), h_contact = contact->kernel().smoothingLength();
        if (std::abs(h - h_contact) > 1e-12 * h)
            throw InputError("bodies '" + body.name() + "' and '" + contact->name() +
                             "' have different smoothing lengths; contact needs the same");
        if (contact->cellLinkedList().builds() == 0)
            contact->updateCellLinkedList();
    }
}

ComplexRelation::ComplexRelation(InnerRelation &inner, ContactRelation &contact) : inner_(inner), contact_(contact)
{
    if (&inner.body() != &contact.body())
        throw InputError("a complex relation joins the inner and contact relations of one body, not of '" +
                         inner.body().name() + "' and '" + contact.body().name() + "'");
}
} // namespace bodyfit
