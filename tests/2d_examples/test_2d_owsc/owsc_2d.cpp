// 2-D OWSC (Wei et al. 2015, the seed paper's §3.3): the case is owsc_case.h. By hand, the
// paper's spacing (--resolution 4, dx = 0.03 m) for 1 s of settling and 12 s of waves; CI runs
// --resolution 3 (dx = 0.04 m) with --check.
#include "bodyfit.h"
#include "owsc_checks.h"
#include "owsc_case.h"

int main(int argc, char *argv[]) { return owsc::run(argc, argv, {"test_2d_owsc", 4, 13.0, "calibrated"}); }
