/**
 * Cypher-like stent (CAD-BPG paper, section 3.3): zigzag rings with round crowns joined by thin
 * links, wall 0.14 mm. The level set is twice as fine as dx. The case resolution gives about
 * 300 k particles (the paper: 45 644).
 */
#include "cad_body_case.h"

int main(int argc, char *argv[])
{
    bodyfit::CadBodyCase stent;
    stent.name = "stent_cypher";
    stent.description = "Relaxes particles in a Cypher-like stent, 3.0 mm across (assets/stent_cypher.stl).";
    stent.mesh_file = "stent_cypher.stl";
    stent.characteristic_length = 3.0; // the outer diameter, mm
    stent.resolution = 150;            // dx = 0.02 mm: about 300 k particles, 7 across the wall
    stent.coarse_resolution = 86;      // dx = 3/86 = 0.0349 mm: about 57 k, 4 across the wall
    stent.level_set_refinement = 2;
    // D_avg against the mesh at 1.5 times what the method reaches at each resolution (README).
    stent.coarse_bounds.max_surface_distance = 0.009;
    stent.bounds.max_surface_distance = 0.0042;
    stent.coarse_bounds.min_spacing = 0.75;
    stent.bounds.min_spacing = 0.75;
    stent.slice = bodyfit::SlicePlane{2, 0.0, 0.5}; // across the axis, through a ring
    return bodyfit::runCadBodyCase(stent, argc, argv);
}
