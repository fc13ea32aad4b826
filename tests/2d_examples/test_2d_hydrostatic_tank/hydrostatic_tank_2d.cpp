// 2-D hydrostatic tank: a 1 m wide tank 1.2 m high, water 1 m deep. The CI run (--check, H/dx =
// 40, 20 s) asserts the settled state; see hydrostatic_tank.h for the set-up.
#include "hydrostatic_tank.h"

int main(int argc, char *argv[])
{
    return hydrostatic_tank::run(argc, argv, {"hydrostatic_tank_2d", bodyfit::Vecd(1.0, 1.2), 40, 20.0, 1e-3});
}
