// Particles of a body from a reload file written by an earlier run, checked against the body:
// a file whose identity (format version 2: body name, dx, domain) is not the body's, or a
// particle outside the system's domain or farther than a spacing outside the body's shape box,
// belongs to another body or another domain, and the file is refused. Version-1 files carry no
// identity and are checked by their particles' positions only.
#pragma once

#include "sph_body.h"

#include <string>

namespace bodyfit
{
/** Fills the body's particles (positions and volumes) from the file. Throws InputError naming
 *  the file and the first particle out of place; the body's particles are then left unchanged. */
void reloadParticles(SPHBody &body, const std::string &path);
} // namespace bodyfit
