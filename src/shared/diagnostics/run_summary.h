// The end-of-run report of a case: named figures, then the diagnostics at the start and the end.
#pragma once

#include "relaxation_diagnostics.h"

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace bodyfit
{
void printRunSummary(std::ostream &out, const std::vector<std::pair<std::string, double>> &figures,
                     const RelaxationDiagnostics &start, const RelaxationDiagnostics &end);

/** Named bounds checked at the end of a case run; report() prints each and gives the exit code. */
class QualityCheck
{
  public:
    void expectAtMost(const std::string &what, double value, double bound);
    void expectAtLeast(const std::string &what, double value, double bound);
    void expectNear(const std::string &what, double value, double target, double tolerance);
    /** 0 if every bound holds, 1 otherwise. */
    int report(std::ostream &out) const;

  private:
    struct Line
    {
        std::string text;
        bool passed;
    };
    std::vector<Line> lines_;
};
} // namespace bodyfit
