// 3-D OWSC (Wei et al. 2015): the 2-D case's code (tests/2d_examples/test_2d_owsc/owsc_case.h)
// on the 3-D tank, 4.58 m wide with the 1.04 m flap at its centre, shapes from the generator's STL
// files (owsc_shapes.h). At the paper's dx = 0.03 m (--resolution 4) it is about 2 million
// particles: --dry-run prints the counts, memory and time. By hand: --resolution 3 for the 13 s.
#include "bodyfit.h"
#include "owsc_case.h"

int main(int argc, char *argv[]) { return owsc::run(argc, argv, {"test_3d_owsc", 3, 13.0, "biesel"}); }
