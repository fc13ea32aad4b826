/**
 * Four-chamber heart (CAD-BPG paper, section 3.4): the myocardium around the left and right
 * ventricles and atria, with the septa, one closed solid with its cavities inside. The case
 * resolution gives about 400 k particles (the paper: 500 091).
 */
#include "cad_body_case.h"

int main(int argc, char *argv[])
{
    bodyfit::CadBodyCase heart;
    heart.name = "heart";
    heart.description = "Relaxes particles in the myocardium of a four-chamber heart, 100 high (assets/heart.stl).";
    heart.mesh_file = "heart.stl";
    heart.characteristic_length = 100.0; // the height
    heart.resolution = 150;              // dx = 0.67: about 415 k particles
    heart.coarse_resolution = 100;       // dx = 1: about 123 k, 3 across the thinnest (atrial) wall
    heart.level_set_refinement = 1;      // the walls are several dx thick
    // D_avg against the mesh at 1.5 times what the method reaches at each resolution (README).
    heart.coarse_bounds.max_surface_distance = 0.0075;
    heart.bounds.max_surface_distance = 0.007;
    heart.coarse_bounds.min_spacing = 0.75;
    heart.bounds.min_spacing = 0.75;
    heart.slice = bodyfit::SlicePlane{1, 0.0, 0.5}; // the x-z plane: a long-axis cut through all four chambers
    return bodyfit::runCadBodyCase(heart, argc, argv);
}
