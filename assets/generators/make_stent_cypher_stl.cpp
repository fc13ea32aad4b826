// Writes the Cypher-like stent asset:
//   make_stent_cypher_stl OUTPUT [--cells-around 720] [--cells-along 1008]
// The geometry is CypherStentParameters' defaults (cylindrical_pattern_mesher.h); the grid
// sets the resolution. The output is a pure function of the arguments, so the committed asset can
// be checked by regenerating it (ctest asset_stent_cypher_reproducible).
#include "bodyfit_error.h"
#include "cylindrical_pattern_mesher.h"
#include "stl_file.h"

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
const char *const usage = "usage: make_stent_cypher_stl OUTPUT [--cells-around 720] [--cells-along 1008]\n"
                          "Writes a Cypher-like stent of sinusoid-like rings (mm, axis z, centred at the origin)\n"
                          "as binary STL, meshed on a grid of cells-around x cells-along cells.\n";

int parseCount(const std::string &option, const std::string &text)
{
    std::size_t used = 0;
    int value = 0;
    try
    {
        value = std::stoi(text, &used);
    }
    catch (const std::exception &)
    {
        used = 0;
    }
    if (used != text.size() || text.empty())
        throw bodyfit::InputError(option + " needs a whole number, got '" + text + "'");
    return value;
}
} // namespace

int main(int argc, char **argv)
{
    std::string output_path;
    int cells_around = 720, cells_along = 1008;
    try
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string argument = argv[i];
            if (argument == "--help" || argument == "-h")
            {
                std::cout << usage;
                return EXIT_SUCCESS;
            }
            if (argument == "--cells-around" || argument == "--cells-along")
            {
                if (i + 1 >= argc)
                    throw bodyfit::InputError(argument + " needs a value");
                const int value = parseCount(argument, argv[++i]);
                (argument == "--cells-around" ? cells_around : cells_along) = value;
            }
            else if (argument.rfind("--", 0) == 0)
                throw bodyfit::InputError("unknown option '" + argument + "'");
            else if (output_path.empty())
                output_path = argument;
            else
                throw bodyfit::InputError("only one OUTPUT file may be given, got '" + output_path + "' and '" +
                                          argument + "'");
        }
        if (output_path.empty())
            throw bodyfit::InputError("no OUTPUT file given");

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
        return EXIT_SUCCESS;
    }
    catch (const bodyfit::InputError &error)
    {
        std::cerr << "make_stent_cypher_stl: " << error.what() << "\n" << usage;
        return EXIT_FAILURE;
    }
}
