// Numbers in messages and labels: six significant digits, the shortest form that reads well.
#pragma once

#include <cstdio>
#include <string>

namespace bodyfit
{
/** `value` as printf's %.6g writes it (what an ostream writes by default): 0.1, 1e+300, inf, nan. */
inline std::string shortNumber(double value)
{
    char text[32];
    std::snprintf(text, sizeof(text), "%.6g", value);
    return text;
}
} // namespace bodyfit
