#include "output_folder_lock.h"
#include "atomic_file.h"
#include "bodyfit_error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace bodyfit
{
OutputFolderLock::OutputFolderLock(const std::string &folder)
{
    createDirectories(folder);
    descriptor_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (descriptor_ < 0)
        throw InputError("cannot open output folder '" + folder + "': " + std::strerror(errno));
    if (::flock(descriptor_, LOCK_EX | LOCK_NB) != 0)
    {
        const int reason = errno;
        ::close(descriptor_);
        descriptor_ = -1;
        if (reason == EWOULDBLOCK)
            throw InputError("output folder '" + folder + "' is in use by another bodyfit run: wait for it or choose another output folder");
        throw InputError("cannot lock output folder '" + folder + "': " + std::strerror(reason));
    }
}

OutputFolderLock::~OutputFolderLock()
{
    if (descriptor_ >= 0)
        ::close(descriptor_); // releases the lock
}
} // namespace bodyfit
