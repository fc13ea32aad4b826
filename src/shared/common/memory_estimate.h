// Memory checks made before large allocations, so that a resolution too fine for this machine is
// reported as such instead of ending in std::bad_alloc or the out-of-memory killer.
#pragma once

#include <string>

namespace bodyfit
{
/** Physical memory available to this process now, in bytes. */
double availableMemoryBytes();

/** Peak resident memory of this process so far, in bytes. */
double peakResidentMemoryBytes();

/** Throws InputError naming what, the bytes it needs and the bytes available, when the
 *  allocation would take more than 80 % of the memory available. */
void requireMemory(double bytes, const std::string &what);
} // namespace bodyfit
