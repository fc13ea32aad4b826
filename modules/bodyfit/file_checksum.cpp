#include "file_checksum.h"

#include "bodyfit_error.h"

#include <cstdio>
#include <fstream>
#include <vector>

namespace bodyfit_cli
{
std::string FileChecksum::hex() const
{
    char text[17];
    std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(fnv1a64));
    return text;
}

FileChecksum checksumOfFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw bodyfit::InputError("cannot read '" + path + "' back to checksum it");
    FileChecksum sum;
    std::uint64_t hash = 0xcbf29ce484222325ull;
    std::vector<char> buffer(1 << 20);
    while (in)
    {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        const std::streamsize got = in.gcount();
        for (std::streamsize k = 0; k < got; ++k)
        {
            hash ^= static_cast<unsigned char>(buffer[k]);
            hash *= 0x100000001b3ull;
        }
        sum.bytes += static_cast<std::uint64_t>(got);
    }
    if (in.bad())
        throw bodyfit::InputError("reading '" + path + "' back to checksum it failed");
    sum.fnv1a64 = hash;
    return sum;
}
} // namespace bodyfit_cli
