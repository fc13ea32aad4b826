// The pipeline of `bodyfit generate` for a set-up of several bodies, without its files: every
// body's shape (shape_expression.h) from meshes read once each -> checks of the set-up -> lattices
// -> the checks of their particles -> relaxed together (fitTogether's two halves, so that a case
// program's fitted start and the command give the same particles) -> each body measured against
// its own shape, and every interface against the shape across it. The command and the Python
// module both call fitBodySet.
#pragma once

#include "body_generation.h"
#include "cli_options.h"

#include "bodyfit.h"

#include <memory>
#include <string>
#include <vector>

namespace bodyfit_cli
{
/** One body as planned: its shape read and what filling it will take. */
struct PlannedBody
{
    BodySpec spec;
    std::shared_ptr<const bodyfit::Shape> shape; // exact: meshes, boxes and their combinations
    bodyfit::BoundingBox box;
    std::vector<std::string> meshes;   // the mesh files its shape reads
    double expected_particles = 0.0;   // a mesh's volume / dx^3, or sampled for a combination
    double surface_area = 0.0;         // a mesh's, or sampled
    double level_set_bytes = 0.0;
    int refinement = 1;                // level-set nodes at dx / refinement
};

struct BodySetPlan
{
    GenerateOptions options;
    std::vector<MeshFacts> meshes; // every file read, once each, in the order first named
    std::vector<PlannedBody> bodies;
    bodyfit::BoundingBox domain; // --domain, or the bodies' box grown by 4 dx
    double read_seconds = 0.0;
    double mesh_bytes = 0.0; // measured: the process's peak after reading the meshes
    double particleBytes() const;
    double levelSetBytes() const;
    double runBytes() const { return particleBytes() + levelSetBytes(); }
    double peakBytes() const { return mesh_bytes + runBytes(); }
    double expectedParticles() const;
    /** Particle-steps per second the relaxation reaches on `threads` cores of a machine like the
     *  development one: set-ups of several bodies relax more slowly as h grows. */
    double relaxationRate(int threads) const;
    /** Seconds the relaxation's steps take at that rate. */
    double relaxationSeconds(int threads) const { return expectedParticles() * options.steps / relaxationRate(threads); }
};

/** Reads every mesh once and builds every body's shape; throws bodyfit::InputError naming the body
 *  and the problem: a mesh that is not closed, a shape naming itself, a body apart from all others
 *  (often meshes in other units), a domain that does not hold the bodies. */
BodySetPlan planBodySet(const GenerateOptions &options);
/** Throws bodyfit::InputError when the planned run would not fit in the memory available. */
void requireBodySetMemory(const BodySetPlan &plan);

/** The particles of one body across another's surface. Offsets are in dx, from where an
 *  interface wants them: dx/2 outside the other body. */
struct InterfaceFigures
{
    std::string body, other;
    std::size_t particles = 0;    // of body, within dx of other's surface (outside it or in)
    std::size_t inside_other = 0; // of those, inside other
    double mean_offset = 0.0;     // mean (d_other - dx/2): > 0 a gap, < 0 an overlap
    double mean_abs_offset = 0.0;
    double min_distance = 0.0;    // to the nearest particle of other
};

/** The part of a fluid's surface with no wall or solid beside it (none within dx), measured on
 *  its lattice before relaxing: a free surface, or a gap in the walls. */
struct OpenSurface
{
    std::string body;
    double area = 0.0;                // its surface-layer particles there, each dx^2 of surface
    bodyfit::Vecd mean_normal = bodyfit::Vecd::Zero(); // outward, unit (zero when there is none)
    double area_off_mean = 0.0;       // of area, facing more than 30 degrees from mean_normal
    double area_not_up = 0.0;         // of area, facing more than 60 degrees from --up (0 without it)
    bodyfit::Vecd first_off = bodyfit::Vecd::Zero(); // a particle facing off the mean (or not up, with --up)
};

/** A set-up filled: every body's relaxed particles, measured at the end. */
struct FittedBodySet
{
    BodySetPlan plan;
    int threads = 0;
    std::unique_ptr<bodyfit::SPHSystem> system;
    std::vector<std::unique_ptr<bodyfit::SPHBody>> bodies; // in the plan's order, after system: destroyed first
    std::vector<bodyfit::RelaxationDiagnostics> diagnostics; // each body against its own shape, at the end
    std::vector<InterfaceFigures> interfaces;
    std::vector<OpenSurface> open_surfaces; // of every fluid, when the set-up has walls or solids
    std::vector<std::string> warnings; // solids thinner than the fluid's kernel reach, ...
    double level_set_seconds = 0, generation_seconds = 0, relaxation_seconds = 0, measure_seconds = 0;
    double level_set_bytes = 0;
};

/** Runs the pipeline; the relaxation's steps reach observer.step (d_avg and residual NaN: the bodies
 *  are measured at the end only). Throws bodyfit::InputError for bad input, before relaxing where
 *  the particles show it: bodies overlapping by more than dx, a wall thinner than the kernel's
 *  reach beside a fluid, with --up a fluid whose surface beside no wall faces sideways or down. */
FittedBodySet fitBodySet(const GenerateOptions &options, GenerationObserver &observer);

/** The particles as another code starts from them: positions, volumes and, for walls and solids,
 *  the outward unit normals of the nearest surface point (Normal). */
bodyfit::BaseParticles startingParticles(const bodyfit::SPHBody &body, Role role);
} // namespace bodyfit_cli
