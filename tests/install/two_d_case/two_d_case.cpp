// A square of side 1 less a centred square hole of side 0.4, relaxed at dx = 0.05 with the
// installed 2-D library. Prints the particle count and how many lie outside the polygon.
#include "bodyfit.h"

#include <iostream>

using namespace bodyfit;

int main()
try
{
    const Real dx = 0.05;
    SPHSystem system(BoundingBox(Vecd::Constant(-0.2), Vecd::Constant(1.2)), dx);
    system.setOutputFolder("two_d_output");
    const auto outer = PolygonShape::rectangle("outer", Vecd::Zero(), Vecd::Constant(1.0));
    const auto hole = PolygonShape::rectangle("hole", Vecd::Constant(0.3), Vecd::Constant(0.7));
    const auto shape = PolygonShape::subtract("SquareWithHole", *outer, *hole);
    SPHBody body(system, "SquareWithHole", std::make_shared<LevelSetShape>(shape, dx));
    generateLatticeParticles(body);
    perturbPositions(body.particles(), 0.25 * dx, 1);
    InnerRelation inner(body);
    RelaxationStep relaxation(inner);
    for (int step = 0; step < 50; ++step)
        relaxation.exec();
    std::size_t outside = 0;
    for (const Vecd &p : body.particles().positions())
        outside += !shape->contains(p);
    std::cout << "particles " << body.particles().size() << " outside " << outside << "\n";
    return 0;
}
catch (...)
{
    return exitStatusOfCurrentException();
}
