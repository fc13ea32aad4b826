// Particle files: VTP for ParaView, CSV for scripts, and a binary reload file that restores
// positions and volumes exactly. Every writer goes through AtomicFileWriter, so a failed write
// never leaves a half-written file behind.
#pragma once

#include "base_particles.h"
#include "bounding_box.h"

#include <string>

namespace bodyfit
{
/** VTK XML PolyData (.vtp) that ParaView opens: points, one vertex cell per particle, and every
 *  registered Real and Vecd variable (except Position) that particles.isOutput names, as point
 *  data. Binary appended raw data (header_type="UInt64", Float64) so 2 M particles stay fast and
 *  compact. Points and vector
 *  variables always have 3 components (padded with 0 in 2-D), as VTK expects. */
void writeParticlesVtp(const std::string &path, const BaseParticles &particles);

/** CSV with header "x,y,z,volume" followed by the other Real variables and then the other Vecd
 *  variables (as name_x,name_y,name_z), in registration order; z components are 0 in 2-D, as in
 *  the VTP file. Values with 17 significant digits so they round-trip. */
void writeParticlesCsv(const std::string &path, const BaseParticles &particles);

/** The body a reload file's particles belong to: its name, spacing and its system's domain.
 *  Files of format version 1 carry none (known = false). */
struct ReloadIdentity
{
    bool known = false;
    std::string body_name;
    Real dx = 0.0;
    BoundingBox domain;
};

/** Binary reload file, all integers and reals little-endian:
 *    14 bytes  magic "BODYFIT-RELOAD"
 *    uint32    format version (2, or 1 when written without an identity)
 *    uint32    dimension
 *    uint64    particle count N
 *  version 2 only, the identity:
 *    uint32    length L of the body's name (at most 4096), then L bytes of the name
 *    float64   dx, then the domain's lower and upper corners (dimension values each)
 *  both versions:
 *    float64   N * dimension position components (particle-major)
 *    float64   N volumes
 *  Reading gives positions and volumes back bit for bit. */
void writeReloadFile(const std::string &path, const BaseParticles &particles, const ReloadIdentity &identity = {});

/** Resizes particles and fills Position and Volume, and *identity if given (known = false for a
 *  version-1 file); throws InputError for a missing file, wrong magic, unknown version, other
 *  dimension, truncated or oversized data (saying expected vs actual bytes) and NaN/Inf values.
 *  On error the particles are left unchanged. */
void readReloadFile(const std::string &path, BaseParticles &particles, ReloadIdentity *identity = nullptr);
} // namespace bodyfit
