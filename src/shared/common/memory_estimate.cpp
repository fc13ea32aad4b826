#include "memory_estimate.h"
#include "bodyfit_error.h"

#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

namespace bodyfit
{
double availableMemoryBytes()
{
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    double kilobytes = 0.0;
    while (meminfo >> key >> kilobytes)
    {
        if (key == "MemAvailable:")
            return kilobytes * 1024.0;
        meminfo.ignore(256, '\n');
    }
    return static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
}

double peakResidentMemoryBytes()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) * 1024.0; // Linux reports kilobytes
}

void requireMemory(double bytes, const std::string &what)
{
    const double available = availableMemoryBytes();
    if (!(bytes <= 0.8 * available))
    {
        std::ostringstream message;
        message.precision(3);
        message << what << " would need about " << bytes / 1.0e9 << " GB of memory, but only " << available / 1.0e9
                << " GB is available: choose a coarser resolution (larger dx)";
        throw InputError(message.str());
    }
}
} // namespace bodyfit
