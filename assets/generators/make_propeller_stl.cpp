// Writes the propeller asset: make_propeller_stl OUTPUT [--blades 12] [--chord-intervals 36]
//   [--span-intervals 40] [--hub-segments 96]
// A hub and thin twisted blades with sharp trailing edges, each its own closed shell, overlapping
// (see propeller_geometry.h). The output is a pure function of the arguments, so the committed
// asset can be checked by regenerating it (ctest asset_propeller_reproducible).
#include "generator_arguments.h"
#include "parametric_surfaces.h"
#include "propeller_geometry.h"
#include "stl_file.h"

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
} // namespace

int main(int argc, char **argv)
{
    // The defaults are PropellerParameters' own, so the options bind straight to its fields.
    bodyfit::PropellerParameters parameters;
    bodyfit::generators::GeneratorArguments arguments("make_propeller_stl", usage);
    arguments.option("--blades", parameters.blade_count);
    arguments.option("--chord-intervals", parameters.chord_intervals);
    arguments.option("--span-intervals", parameters.span_intervals);
    arguments.option("--hub-segments", parameters.hub_segments);
    return bodyfit::generators::runGenerator(arguments, argc, argv, [&](const std::string &output_path) {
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
    });
}
