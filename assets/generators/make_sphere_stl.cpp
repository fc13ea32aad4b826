// Writes the sphere asset: make_sphere_stl OUTPUT [--radius 40] [--subdivisions 6]
// The output is a pure function of the arguments, so the committed asset can be checked by
// regenerating it (ctest asset_sphere_R40_reproducible).
#include "bodyfit_error.h"
#include "icosphere.h"
#include "stl_file.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
const char *const usage = "usage: make_sphere_stl OUTPUT [--radius 40] [--subdivisions 6]\n"
                          "Writes a subdivided icosahedron (20 * 4^subdivisions triangles) as binary STL.\n";

double parseRadius(const std::string &text)
{
    std::size_t used = 0;
    double value = 0.0;
    try
    {
        value = std::stod(text, &used);
    }
    catch (const std::exception &)
    {
        used = 0;
    }
    if (used != text.size() || text.empty())
        throw bodyfit::InputError("--radius needs a number, got '" + text + "'");
    return value;
}

int parseSubdivisions(const std::string &text)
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
        throw bodyfit::InputError("--subdivisions needs a whole number, got '" + text + "'");
    return value;
}
} // namespace

int main(int argc, char **argv)
{
    std::string output_path;
    double radius = 40.0;
    int subdivisions = 6;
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
            if (argument == "--radius" || argument == "--subdivisions")
            {
                if (i + 1 >= argc)
                    throw bodyfit::InputError(argument + " needs a value");
                const std::string value = argv[++i];
                if (argument == "--radius")
                    radius = parseRadius(value);
                else
                    subdivisions = parseSubdivisions(value);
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

        const bodyfit::SurfaceMesh sphere = bodyfit::makeIcosphere(radius, subdivisions);
        // No date or path in the header: it must not change between runs.
        std::ostringstream header;
        header << "bodyfit make_sphere_stl icosphere radius " << radius << " subdivisions " << subdivisions;
        bodyfit::writeBinaryStlFile(output_path, sphere, header.str());
        std::cout << "wrote " << output_path << ": " << sphere.triangles.size() << " triangles, "
                  << sphere.vertices.size() << " vertices, radius " << radius << "\n";
        return EXIT_SUCCESS;
    }
    catch (const bodyfit::InputError &error)
    {
        std::cerr << "make_sphere_stl: " << error.what() << "\n" << usage;
        return EXIT_FAILURE;
    }
}
