// Writes the Cypher-like stent asset:
//   make_stent_cypher_stl OUTPUT [--cells-around 720] [--cells-along 1008]
// The geometry is CypherStentParameters' defaults (cylindrical_pattern_mesher.h); the grid
// sets the resolution. The output is a pure function of the arguments, so the committed asset can
// be checked by regenerating it (ctest asset_stent_cypher_reproducible).
#include "cylindrical_pattern_mesher.h"
#include "generator_arguments.h"
#include "stl_file.h"

#include <iostream>
#include <sstream>
#include <string>

namespace
{
const char *const usage = "usage: make_stent_cypher_stl OUTPUT [--cells-around 720] [--cells-along 1008]\n"
                          "Writes a Cypher-like stent of sinusoid-like rings (mm, axis z, centred at the origin)\n"
                          "as binary STL, meshed on a grid of cells-around x cells-along cells.\n";
} // namespace

int main(int argc, char **argv)
{
    int cells_around = 720, cells_along = 1008;
    bodyfit::generators::GeneratorArguments arguments("make_stent_cypher_stl", usage);
    arguments.option("--cells-around", cells_around);
    arguments.option("--cells-along", cells_along);
    return bodyfit::generators::runGenerator(arguments, argc, argv, [&](const std::string &output_path) {
        const bodyfit::CypherStentParameters stent;
        bodyfit::CylindricalPatternStats stats;
        const bodyfit::SurfaceMesh mesh =
            bodyfit::makeCypherStent(stent, cells_around, cells_along, {}, &stats);
        // No date or path in the header: it must not change between runs.
        std::ostringstream header;
        header << "bodyfit make_stent_cypher_stl Cypher-like mm grid " << cells_around << "x" << cells_along;
        bodyfit::writeBinaryStlFile(output_path, mesh, header.str());
        std::cout << "wrote " << output_path << ": " << mesh.triangles.size() << " triangles, "
                  << mesh.vertices.size() << " vertices; length " << stent.totalLength() << " mm, outer radius "
                  << stent.outer_radius << " mm, wall " << stent.wall_thickness << " mm; "
                  << stats.marching_triangles << " marching-squares triangles per face simplified to "
                  << stats.face_triangles << ", " << stats.contour_edges << " wall quads\n";
    });
}
