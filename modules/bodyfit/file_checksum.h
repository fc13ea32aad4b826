// A file's 64-bit FNV-1a checksum (Fowler-Noll-Vo, variant 1a: for each byte, hash ^= byte, then
// hash *= 0x100000001b3, starting from 0xcbf29ce484222325), as summary.json records it beside
// each output file's size: a few lines in any language recompute it.
#pragma once

#include <cstdint>
#include <string>

namespace bodyfit_cli
{
struct FileChecksum
{
    std::uint64_t bytes = 0;
    std::uint64_t fnv1a64 = 0;
    /** The checksum as 16 lower-case hexadecimal digits. */
    std::string hex() const;
};

/** Reads the whole file; throws bodyfit::InputError if it cannot. */
FileChecksum checksumOfFile(const std::string &path);
} // namespace bodyfit_cli
