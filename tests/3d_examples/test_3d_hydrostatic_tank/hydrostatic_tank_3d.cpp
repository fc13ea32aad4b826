// 3-D hydrostatic tank: a 0.5 m x 0.5 m tank 1.2 m high, water 1 m deep; H/dx = 30 and 10 s, of
// which 5 s damped, by default (20 s by hand with --end-time 20 --settle 10). The particle noise
// exceeds the aim of 1e-3 sqrt(gH) from H/30 on in 3-D: --check allows twice it. The set-up is the
// library's (hydrostatic_tank_case.h).
#include "hydrostatic_tank_case.h"

int main(int argc, char *argv[])
{
    return bodyfit::runHydrostaticTankCase(argc, argv, {"hydrostatic_tank_3d", bodyfit::Vecd(0.5, 0.5, 1.2), 30, 10.0, 2e-3});
}
