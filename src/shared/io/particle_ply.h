// Particles as a PLY point cloud (Stanford polygon format), which MeshLab, CloudCompare, Blender
// and ParaView open. Written through AtomicFileWriter: the file is whole or absent.
#pragma once

#include "base_particles.h"

#include <string>

namespace bodyfit
{
/** Binary little-endian PLY 1.0 with one element "vertex" per particle and only float64
 *  ("double") properties, in this order:
 *    x y z          the position (z = 0 in a 2-D build)
 *    volume         the Volume variable
 *    <name> ...     every other registered Real variable, in registration order
 *  Property names are the variable names with any character other than [A-Za-z0-9_] replaced by
 *  '_' (and a numeric suffix where two names would clash), since PLY names cannot hold spaces.
 *  The header is ASCII lines ending in '\n', the last "end_header"; the body is exactly
 *  N * (4 + other Real variables) * 8 bytes. Throws InputError if the file cannot be written. */
void writeParticlesPly(const std::string &path, const BaseParticles &particles);
} // namespace bodyfit
