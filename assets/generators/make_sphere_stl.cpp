// Writes the sphere asset: make_sphere_stl OUTPUT [--radius 40] [--subdivisions 6]
// The output is a pure function of the arguments, so the committed asset can be checked by
// regenerating it (ctest asset_sphere_R40_reproducible).
#include "generator_arguments.h"
#include "icosphere.h"
#include "stl_file.h"

#include <iostream>
#include <sstream>
#include <string>

namespace
{
const char *const usage = "usage: make_sphere_stl OUTPUT [--radius 40] [--subdivisions 6]\n"
                          "Writes a subdivided icosahedron (20 * 4^subdivisions triangles) as binary STL.\n";
} // namespace

int main(int argc, char **argv)
{
    double radius = 40.0;
    int subdivisions = 6;
    bodyfit::generators::GeneratorArguments arguments("make_sphere_stl", usage);
    arguments.option("--radius", radius);
    arguments.option("--subdivisions", subdivisions);
    return bodyfit::generators::runGenerator(arguments, argc, argv, [&](const std::string &output_path) {
        const bodyfit::SurfaceMesh sphere = bodyfit::makeIcosphere(radius, subdivisions);
        // No date or path in the header: it must not change between runs.
        std::ostringstream header;
        header << "bodyfit make_sphere_stl icosphere radius " << radius << " subdivisions " << subdivisions;
        bodyfit::writeBinaryStlFile(output_path, sphere, header.str());
        std::cout << "wrote " << output_path << ": " << sphere.triangles.size() << " triangles, "
                  << sphere.vertices.size() << " vertices, radius " << radius << "\n";
    });
}
