#pragma once

#include <cstdlib>
#include <string>

namespace bodyfit
{
/** Path of a file the project ships in assets/: $BODYFIT_ASSETS if set, else the source tree's. */
inline std::string assetPath(const std::string &file_name)
{
    const char *folder = std::getenv("BODYFIT_ASSETS");
    return std::string(folder && *folder ? folder : BODYFIT_SOURCE_DIR "/assets") + "/" + file_name;
}
} // namespace bodyfit
