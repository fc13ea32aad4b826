// VTK XML PolyData (.vtp, Points and Polys) through readSurfaceMesh, which picks the reader by content (a
// binary or ASCII STL named .vtp goes to the STL reader) and otherwise reads through Simbody's
// PolygonalMesh. Simbody is not instrumented, so coverage guides the fuzzer only through bodyfit's
// side; a crash inside Simbody is still caught, and must be avoided by checking the file first.
#include "bodyfit_error.h"
#include "fuzz_input_file.h"
#include "surface_mesh_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = bodyfit_fuzz::writeInputFile(data, size, ".vtp");
    try
    {
        bodyfit::readSurfaceMesh(path);
    }
    catch (const bodyfit::InputError &)
    {
    }
    return 0;
}
