// ASCII STL ("solid ... facet normal ... vertex x y z ... endsolid") through readStlFile.
// Any input must end in a mesh or an InputError; anything else (a crash, a sanitizer report,
// another exception) is a finding.
#include "bodyfit_error.h"
#include "fuzz_input_file.h"
#include "stl_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = bodyfit_fuzz::writeInputFile(data, size, ".stl");
    try
    {
        bodyfit::readStlFile(path);
    }
    catch (const bodyfit::InputError &)
    {
    }
    return 0;
}
