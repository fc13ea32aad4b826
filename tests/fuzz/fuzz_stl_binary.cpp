// Binary STL through readStlFile. The input's triangle count (bytes 80..83) is set to what its
// size holds and a partial last record is cut off, so that the fuzzer spends its time in the
// triangle records rather than in the size check (which the ASCII target reaches as well).
#include "bodyfit_error.h"
#include "fuzz_input_file.h"
#include "stl_file.h"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    std::vector<std::uint8_t> bytes(data, data + size);
    if (bytes.size() >= 84)
    {
        const std::size_t count = (bytes.size() - 84) / 50;
        bytes.resize(84 + 50 * count);
        for (int b = 0; b < 4; ++b)
            bytes[80 + b] = static_cast<std::uint8_t>(count >> (8 * b));
    }
    const std::string path = bodyfit_fuzz::writeInputFile(bytes.data(), bytes.size(), ".stl");
    try
    {
        bodyfit::readStlFile(path);
    }
    catch (const bodyfit::InputError &)
    {
    }
    return 0;
}
