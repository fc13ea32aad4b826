// One run at a time in an output folder: an exclusive flock on the folder itself (no lock file;
// the system releases it when the process ends, however it ends). A second run on a folder in
// use is refused, rather than both writing the same files.
#pragma once

#include <string>

namespace bodyfit
{
class OutputFolderLock
{
  public:
    /** Creates the folder if missing and locks it; InputError naming the folder when it cannot be
     *  made or opened, or another run holds it. */
    explicit OutputFolderLock(const std::string &folder);
    ~OutputFolderLock();
    OutputFolderLock(const OutputFolderLock &) = delete;
    OutputFolderLock &operator=(const OutputFolderLock &) = delete;

  private:
    int descriptor_ = -1;
};
} // namespace bodyfit
