// What the two stent generators share: the grid options, the header text that carries no date
// or path (so the bytes can be checked by regenerating them), and the report of what was written.
// Each make_stent_*_stl.cpp only names its design and its meshing function.
#pragma once

#include "cylindrical_pattern_mesher.h"
#include "generator_arguments.h"
#include "stl_file.h"

#include <iostream>
#include <sstream>
#include <string>

namespace bodyfit::generators
{
struct StentGenerator
{
    std::string program;     // make_stent_..._stl
    std::string design;      // in the STL header, e.g. "Palmaz-Schatz-like"
    std::string description; // the second line of --help
    int cells_along = 1000;  // the default grid along the axis (720 around)
};

/** Runs a stent generator: make(cells_around, cells_along, stats) meshes the design's default
 *  parameters `stent`. */
template <class Parameters, class Make>
int runStentGenerator(const StentGenerator &g, const Parameters &stent, Make make, int argc, char **argv)
{
    int cells_around = 720, cells_along = g.cells_along;
    const std::string usage = "usage: " + g.program + " OUTPUT [--cells-around 720] [--cells-along " +
                              std::to_string(g.cells_along) + "]\n" + g.description +
                              "\nas binary STL, meshed on a grid of cells-around x cells-along cells.\n";
    GeneratorArguments arguments(g.program, usage);
    arguments.option("--cells-around", cells_around);
    arguments.option("--cells-along", cells_along);
    return runGenerator(arguments, argc, argv, [&](const std::string &output_path) {
        CylindricalPatternStats stats;
        const SurfaceMesh mesh = make(stent, cells_around, cells_along, &stats);
        std::ostringstream header;
        header << "bodyfit " << g.program << " " << g.design << " mm grid " << cells_around << "x" << cells_along;
        writeBinaryStlFile(output_path, mesh, header.str());
        std::cout << "wrote " << output_path << ": " << mesh.triangles.size() << " triangles, "
                  << mesh.vertices.size() << " vertices; length " << stent.totalLength() << " mm, outer radius "
                  << stent.outer_radius << " mm, wall " << stent.wall_thickness << " mm; "
                  << stats.marching_triangles << " marching-squares triangles per face simplified to "
                  << stats.face_triangles << ", " << stats.contour_edges << " wall quads\n";
    });
}
} // namespace bodyfit::generators
