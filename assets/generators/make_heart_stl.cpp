// Writes the heart asset: make_heart_stl OUTPUT [--spacing 1.7]
// The myocardium of a simplified four-chamber heart as one closed solid with the four blood
// cavities as closed holes, meshed by marching tetrahedra on a grid of the given spacing in mm (see
// heart_geometry.h). The output is a pure function of the arguments, so the committed asset can be
// checked by regenerating it (ctest asset_heart_reproducible).
#include "generator_arguments.h"
#include "heart_geometry.h"
#include "stl_file.h"

#include <iostream>
#include <sstream>
#include <string>

namespace
{
const char *const usage = "usage: make_heart_stl OUTPUT [--spacing 1.7]\n"
                          "Writes the myocardium of a four-chamber heart (79 x 63 x 100 mm) as binary STL,\n"
                          "meshed by marching tetrahedra on a grid of the given spacing (mm, at most 5).\n";
} // namespace

int main(int argc, char **argv)
{
    double spacing = 1.7;
    bodyfit::generators::GeneratorArguments arguments("make_heart_stl", usage);
    arguments.option("--spacing", spacing);
    return bodyfit::generators::runGenerator(arguments, argc, argv, [&](const std::string &output_path) {
        const bodyfit::SurfaceMesh heart = bodyfit::makeHeart(spacing);
        // No date or path in the header: it must not change between runs.
        std::ostringstream header;
        header << "bodyfit make_heart_stl myocardium marching tetrahedra spacing " << spacing;
        bodyfit::writeBinaryStlFile(output_path, heart, header.str());
        std::cout << "wrote " << output_path << ": " << heart.triangles.size() << " triangles, "
                  << heart.vertices.size() << " vertices, grid spacing " << spacing << " mm\n";
    });
}
