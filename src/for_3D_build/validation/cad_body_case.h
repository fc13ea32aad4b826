// The story every CAD-geometry case tells, written once: read the mesh (repaired, thin parts
// reported), build its level set, fill it with perturbed lattice particles, relax them, write the
// particles, the history and a slice picture, and with --check assert the quality bounds.
// A case program only describes its geometry (see tests/3d_examples/test_3d_propeller/propeller.cpp).
#pragma once

#include "bodyfit.h"

#include <string>

namespace bodyfit
{
/** What --check asserts; a case sets its own D_avg bound from what the method reaches there. */
struct QualityBounds
{
    Real count_tolerance = 0.05;      // particles within this fraction of volume / dx^3
    Real max_surface_distance = 0.02; // D_avg / dx against the mesh itself (D_avg_exact)
    Real max_spacing_deviation = 0.08;
    Real min_spacing = 0.7;           // in dx
};

struct CadBodyCase
{
    std::string name;                 // output files are <name>_particles.vtp and so on
    std::string description;          // the first line of --help
    std::string mesh_file;            // in assets/
    Real characteristic_length = 1;   // dx = characteristic_length / resolution
    int resolution = 100;             // a few hundred thousand particles
    int coarse_resolution = 30;       // --coarse: the regression test's
    int level_set_refinement = 2;     // level-set spacing dx / refinement, to resolve thin parts
    SlicePlane slice;                 // the picture: plane position in model units
    QualityBounds bounds;             // --check at the case resolution
    QualityBounds coarse_bounds;      // --check --coarse
};

/** Runs the case with the command line; returns the exit status (2 for bad input). */
int runCadBodyCase(const CadBodyCase &description, int argc, char *argv[]);
} // namespace bodyfit
