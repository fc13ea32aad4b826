#include "run_summary.h"

#include <cmath>
#include <cstdio>

namespace bodyfit
{
void printRunSummary(std::ostream &out, const std::vector<std::pair<std::string, double>> &figures,
                     const RelaxationDiagnostics &start, const RelaxationDiagnostics &end)
{
    char line[256];
    out << "\nSummary\n";
    for (const auto &[name, value] : figures)
    {
        std::snprintf(line, sizeof(line), "  %-34s %14.6g\n", name.c_str(), value);
        out << line;
    }
    out << "\n  " << std::string(34, ' ') << "       start          end\n";
    auto row = [&](const char *name, double a, double b) {
        std::snprintf(line, sizeof(line), "  %-34s %12.6g %12.6g\n", name, a, b);
        out << line;
    };
    row("D_avg / dx, exact surface", start.surface_distance_exact, end.surface_distance_exact);
    row("surface layer off by > dx/20, exact", double(start.surface_misplaced_exact),
        double(end.surface_misplaced_exact));
    row("D_avg / dx, level set", start.surface_distance, end.surface_distance);
    row("residual, interior", start.residual_interior, end.residual_interior);
    row("residual, surface layer", start.residual_surface, end.residual_surface);
    row("spacing mean / dx", start.spacing_mean, end.spacing_mean);
    row("spacing std / mean", start.spacing_relative_std, end.spacing_relative_std);
    row("spacing min / dx", start.spacing_min, end.spacing_min);
    row("particles outside the exact shape", double(start.particles_outside_exact),
        double(end.particles_outside_exact));
    row("particles outside phi = 0", double(start.particles_outside), double(end.particles_outside));
}

void QualityCheck::expectAtMost(const std::string &what, double value, double bound)
{
    lines_.push_back({what + " = " + std::to_string(value) + " <= " + std::to_string(bound), value <= bound});
}

void QualityCheck::expectAtLeast(const std::string &what, double value, double bound)
{
    lines_.push_back({what + " = " + std::to_string(value) + " >= " + std::to_string(bound), value >= bound});
}

void QualityCheck::expectNear(const std::string &what, double value, double target, double tolerance)
{
    lines_.push_back({what + " = " + std::to_string(value) + " within " + std::to_string(tolerance) + " of " +
                          std::to_string(target),
                      std::abs(value - target) <= tolerance});
}

int QualityCheck::report(std::ostream &out) const
{
    bool all = true;
    out << "\nQuality check\n";
    for (const auto &line : lines_)
    {
        out << "  " << (line.passed ? "pass  " : "FAIL  ") << line.text << "\n";
        all = all && line.passed;
    }
    out << (all ? "all bounds hold\n" : "some bounds fail\n");
    return all ? 0 : 1;
}
} // namespace bodyfit
