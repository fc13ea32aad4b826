#include "memory_estimate.h"
#include "bodyfit_error.h"

#include <cmath>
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

double latticeCellsInBox(const BoundingBox &box, Real dx)
{
    const Vecd cells = box.size() / dx;
    double count = 1.0;
    for (int d = 0; d < Dimensions; ++d)
        count *= std::ceil(cells[d]) + 1.0;
    return count;
}

double latticeCellsInBoxes(const std::vector<BoundingBox> &boxes, Real dx)
{
    double count = 0.0;
    for (const BoundingBox &box : boxes)
        count += latticeCellsInBox(box, dx);
    return count;
}

void requireMemoryForParticles(const std::vector<BoundingBox> &boxes, Real dx, const std::string &body_name)
{
    const double particles = latticeCellsInBoxes(boxes, dx);
    std::ostringstream what;
    what.precision(3);
    what << "the particles of '" << body_name << "' at dx = " << dx << " (up to " << particles << ")";
    requireMemory(particles * estimated_bytes_per_particle, what.str());
    if (particles > 4.0e9)
        throw InputError(what.str() + " are more than one body can index: choose a larger dx");
}

void requireMemory(double bytes, const std::string &what)
{
    const double available = availableMemoryBytes();
    if (!std::isfinite(bytes))
        throw InputError(what + " would need more memory than any machine has (the estimate overflows): choose a "
                                "coarser resolution (larger dx)");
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
