/**
 * Propeller (CAD-BPG paper, section 3.2): a hub with 12 thin, twisted blades whose trailing edges
 * are sharp, far thinner than dx. The hub and the blades are separate closed shells that overlap;
 * the body is their union. The case resolution gives about 300 k particles (the paper: 955 450).
 */
#include "cad_body_case.h"

int main(int argc, char *argv[])
{
    bodyfit::CadBodyCase propeller;
    propeller.name = "propeller";
    propeller.description = "Relaxes particles in a 12-blade propeller of diameter 100 (assets/propeller.stl).";
    propeller.mesh_file = "propeller.stl";
    propeller.characteristic_length = 100.0; // the diameter
    propeller.resolution = 300;              // dx = 0.33: about 300 k particles
    propeller.coarse_resolution = 200;       // dx = 0.5: about 86 k
    propeller.level_set_refinement = 2;
    // The blades are 1 to 3 dx thick at dx = 0.5 (2 to 4 at the case resolution). D_avg against
    // the mesh at 1.5 times what the method reaches at each resolution (README); the minimum
    // spacing at 0.75 catches pairs jammed across thin blade parts by surface bounding.
    propeller.coarse_bounds.max_surface_distance = 0.018;
    propeller.bounds.max_surface_distance = 0.012;
    propeller.coarse_bounds.min_spacing = 0.75;
    propeller.bounds.min_spacing = 0.75;
    propeller.slice = bodyfit::SlicePlane{2, 0.0, 0.5}; // through the hub and the blades' mid-span
    return bodyfit::runCadBodyCase(propeller, argc, argv);
}
