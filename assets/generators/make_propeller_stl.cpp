// Writes the propeller asset: make_propeller_stl OUTPUT [--blades 12] [--chord-intervals 36]
//   [--span-intervals 40] [--hub-segments 96]
// A hub and thin twisted blades with sharp trailing edges, each its own closed shell, overlapping
// (see propeller_geometry.h). The output is a pure function of the arguments, so the committed
// asset can be checked by regenerating it (ctest asset_propeller_reproducible).
#include "bodyfit_error.h"
#include "parametric_surfaces.h"
#include "propeller_geometry.h"
#include "stl_file.h"

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
const char *const usage =
    "usage: make_propeller_stl OUTPUT [--blades 12] [--chord-intervals 36] [--span-intervals 40] [--hub-segments 96]\n"
    "Writes a propeller (hub radius 10, length 24; blades from radius 8 to 50, chord 16 to 6, NACA\n"
    "thickness 9 %, pitch 60 to 20 degrees, sharp trailing edges) as binary STL of overlapping\n"
    "closed shells.\n";

int parseWholeNumber(const std::string &option, const std::string &text)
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
    bodyfit::PropellerParameters parameters;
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
            if (argument == "--blades" || argument == "--chord-intervals" || argument == "--span-intervals" ||
                argument == "--hub-segments")
            {
                if (i + 1 >= argc)
                    throw bodyfit::InputError(argument + " needs a value");
                const int value = parseWholeNumber(argument, argv[++i]);
                if (argument == "--blades")
                    parameters.blade_count = value;
                else if (argument == "--chord-intervals")
                    parameters.chord_intervals = value;
                else if (argument == "--span-intervals")
                    parameters.span_intervals = value;
                else
                    parameters.hub_segments = value;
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

        const bodyfit::SurfaceMesh propeller = bodyfit::makePropeller(parameters);
        // No date or path in the header: it must not change between runs.
        std::ostringstream header;
        header << "bodyfit make_propeller_stl blades " << parameters.blade_count << " chord "
               << parameters.chord_intervals << " span " << parameters.span_intervals << " hub "
               << parameters.hub_segments;
        bodyfit::writeBinaryStlFile(output_path, propeller, header.str());
        std::cout << "wrote " << output_path << ": " << propeller.triangles.size() << " triangles, "
                  << propeller.vertices.size() << " vertices, " << parameters.blade_count + 1
                  << " overlapping shells (hub and blades)\n";
        return EXIT_SUCCESS;
    }
    catch (const bodyfit::InputError &error)
    {
        std::cerr << "make_propeller_stl: " << error.what() << "\n" << usage;
        return EXIT_FAILURE;
    }
}
