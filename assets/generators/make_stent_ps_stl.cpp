// Writes the Palmaz-Schatz-like stent asset:
//   make_stent_ps_stl OUTPUT [--cells-around 720] [--cells-along 1111]
// The geometry is PalmazSchatzStentParameters' defaults (cylindrical_pattern_mesher.h); the grid
// sets the resolution. The output is a pure function of the arguments, so the committed asset can
// be checked by regenerating it (ctest asset_stent_palmaz_schatz_reproducible).
#include "stent_generator.h"

int main(int argc, char **argv)
{
    const bodyfit::generators::StentGenerator generator{
        "make_stent_ps_stl", "Palmaz-Schatz-like",
        "Writes a Palmaz-Schatz-like slotted-tube stent (mm, axis z, centred at the origin)", 1111};
    return bodyfit::generators::runStentGenerator(
        generator, bodyfit::PalmazSchatzStentParameters(),
        [](const bodyfit::PalmazSchatzStentParameters &stent, int around, int along,
           bodyfit::CylindricalPatternStats *stats) { return bodyfit::makePalmazSchatzStent(stent, around, along, {}, stats); },
        argc, argv);
}
