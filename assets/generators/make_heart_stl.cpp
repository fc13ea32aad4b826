// Writes the heart asset: make_heart_stl OUTPUT [--spacing 1.7]
// The myocardium of a simplified four-chamber heart as one closed solid with the four blood
// cavities as closed holes, meshed by marching tetrahedra on a grid of the given spacing in mm (see
// heart_geometry.h). The output is a pure function of the arguments, so the committed asset can be
// checked by regenerating it (ctest asset_heart_reproducible).
#include "bodyfit_error.h"
#include "heart_geometry.h"
#include "stl_file.h"

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
const char *const usage = "usage: make_heart_stl OUTPUT [--spacing 1.7]\n"
                          "Writes the myocardium of a four-chamber heart (79 x 63 x 100 mm) as binary STL,\n"
                          "meshed by marching tetrahedra on a grid of the given spacing (mm, at most 5).\n";

double parseSpacing(const std::string &text)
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
        throw bodyfit::InputError("--spacing needs a number, got '" + text + "'");
    return value;
}
} // namespace

int main(int argc, char **argv)
{
    std::string output_path;
    double spacing = 1.7;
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
            if (argument == "--spacing")
            {
                if (i + 1 >= argc)
                    throw bodyfit::InputError(argument + " needs a value");
                spacing = parseSpacing(argv[++i]);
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

        const bodyfit::SurfaceMesh heart = bodyfit::makeHeart(spacing);
        // No date or path in the header: it must not change between runs.
        std::ostringstream header;
        header << "bodyfit make_heart_stl myocardium marching tetrahedra spacing " << spacing;
        bodyfit::writeBinaryStlFile(output_path, heart, header.str());
        std::cout << "wrote " << output_path << ": " << heart.triangles.size() << " triangles, "
                  << heart.vertices.size() << " vertices, grid spacing " << spacing << " mm\n";
        return EXIT_SUCCESS;
    }
    catch (const bodyfit::InputError &error)
    {
        std::cerr << "make_heart_stl: " << error.what() << "\n" << usage;
        return EXIT_FAILURE;
    }
}
