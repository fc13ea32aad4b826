// Fuzz inputs as the parsers take them. The parsers read files by path, so each fuzz input is written to one scratch file per process
// (in /dev/shm when there is one, to keep the disk out of the loop) and parsed from there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bodyfit_fuzz
{
/** A command line from a fuzz input: `program`, then the input split at its NUL bytes. */
std::vector<std::string> commandLineWords(const std::string &program, const std::uint8_t *data, std::size_t size);

/** Writes data to <scratch folder of this process>/input<extension> and returns that path.
 *  Aborts if the file cannot be written: a fuzz run on a full disk must not look clean. */
std::string writeInputFile(const std::uint8_t *data, std::size_t size, const std::string &extension);
} // namespace bodyfit_fuzz
