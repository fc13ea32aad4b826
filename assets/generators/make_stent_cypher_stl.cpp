// Writes the Cypher-like stent asset:
//   make_stent_cypher_stl OUTPUT [--cells-around 720] [--cells-along 1008]
// The geometry is CypherStentParameters' defaults (cylindrical_pattern_mesher.h); the grid
// sets the resolution. The output is a pure function of the arguments, so the committed asset can
// be checked by regenerating it (ctest asset_stent_cypher_reproducible).
#include "stent_generator.h"

int main(int argc, char **argv)
{
    const bodyfit::generators::StentGenerator generator{
        "make_stent_cypher_stl", "Cypher-like",
        "Writes a Cypher-like stent of sinusoid-like rings (mm, axis z, centred at the origin)", 1008};
    return bodyfit::generators::runStentGenerator(
        generator, bodyfit::CypherStentParameters(),
        [](const bodyfit::CypherStentParameters &stent, int around, int along, bodyfit::CylindricalPatternStats *stats) {
            return bodyfit::makeCypherStent(stent, around, along, {}, stats);
        },
        argc, argv);
}
