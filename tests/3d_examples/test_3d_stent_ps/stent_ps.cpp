/**
 * Palmaz-Schatz-like stent (CAD-BPG paper, section 3.3): a tube with a 0.12 mm wall cut by
 * staggered slots, two segments joined by bridges. Struts and wall are a few dx thick: the level
 * set is twice as fine as dx. The case resolution gives about 300 k particles (the paper: 226 775).
 */
#include "cad_body_case.h"

int main(int argc, char *argv[])
{
    bodyfit::CadBodyCase stent;
    stent.name = "stent_ps";
    stent.description = "Relaxes particles in a Palmaz-Schatz-like stent, 3.2 mm across (assets/stent_palmaz_schatz.stl).";
    stent.mesh_file = "stent_palmaz_schatz.stl";
    stent.characteristic_length = 3.2; // the outer diameter, mm
    stent.resolution = 128;            // dx = 0.025 mm: about 300 k particles, 4.8 across the wall
    stent.coarse_resolution = 80;      // dx = 0.04 mm: about 72 k, 3 across the wall
    stent.level_set_refinement = 2;
    // D_avg against the mesh at 1.5 times what the method reaches at each resolution (README).
    stent.coarse_bounds.max_surface_distance = 0.011;
    stent.bounds.max_surface_distance = 0.005;
    stent.coarse_bounds.min_spacing = 0.75;
    stent.bounds.min_spacing = 0.75;
    stent.slice = bodyfit::SlicePlane{2, 7.64, 0.5}; // across the axis, through the end band
    return bodyfit::runCadBodyCase(stent, argc, argv);
}
