// 2-D hydrostatic tank: a 1 m wide tank 1.2 m high, water 1 m deep. The CI run (--check, H/dx =
// 40, 20 s) asserts the settled state; the set-up is the library's (hydrostatic_tank_case.h).
#include "hydrostatic_tank_case.h"

int main(int argc, char *argv[])
{
    return bodyfit::runHydrostaticTankCase(argc, argv, {"hydrostatic_tank_2d", bodyfit::Vecd(1.0, 1.2), 40, 20.0, 1e-3});
}
