// `bodyfit generate`: mesh -> level set -> lattice particles -> relaxation -> files and summary.
#pragma once

#include "cli_options.h"

#include "bounding_box.h"

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bodyfit_cli
{
/** What the tool reports about the mesh it read (after --scale and --translate). */
struct MeshFacts
{
    std::string path;
    std::size_t triangles = 0;
    bodyfit::BoundingBox box;
    double enclosed_volume = 0.0;
    double surface_area = 0.0;      // exact, or from the bounding box when the shape hides its triangles
    std::vector<std::string> warnings; // what the mesh repair found, if the library reports it
};

/** Memory and particle estimates made before anything large is allocated. */
struct RunEstimate
{
    double expected_particles = 0.0; // enclosed volume / dx^3
    double lattice_cells = 0.0;      // cells in the mesh's bounding box: the most particles there can be
    double particle_bytes = 0.0;     // expected particles * estimated_bytes_per_particle
    double level_set_bytes = 0.0;
    double peakBytes() const { return particle_bytes + level_set_bytes; }
};

RunEstimate estimateRun(const MeshFacts &mesh, double dx, int refinement);

/** Thrown when SIGINT or SIGTERM arrived while files were being written; after it no temporary
 *  file is left and every file written is whole. */
class Interrupted : public std::runtime_error
{
  public:
    explicit Interrupted(int signal_number)
        : std::runtime_error("interrupted by signal " + std::to_string(signal_number)), signal_(signal_number)
    {
    }
    int signalNumber() const { return signal_; }

  private:
    int signal_;
};

/** SIGINT/SIGTERM end the program at once (status 128 + signal) except while output files are
 *  written, when the signal is held until the current file is whole. */
void installInterruptHandlers();

/** Runs the command; summary on out, progress on err. Throws bodyfit::InputError for bad input. */
int runGenerate(const GenerateOptions &options, std::ostream &out, std::ostream &err);
} // namespace bodyfit_cli
