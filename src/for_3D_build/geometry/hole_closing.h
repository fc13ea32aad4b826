// Closing small holes in a triangle surface: the few triangles an exporter or a repair tool lost
// leave a loop of open edges, and an open surface has no exact inside. A loop whose perimeter is
// small against the body is such a loss and is patched; a large one may be an opening the body
// really has (a pipe's end, a shell's rim) and is left, and reported where it is.
#pragma once

#include "stl_file.h"

#include <vector>

namespace bodyfit
{
/** Largest perimeter of a hole closed, relative to the bounding-box diagonal of the connected
 *  part of the mesh it is in (parts far apart and cavities each have their own size): a loop of
 *  perimeter P spans about P / pi, so holes up to 0.16 of the part's diagonal across. The patch
 *  follows the surface's bend (see closeSmallHoles) and lies about r^2 / 8R from a surface of
 *  radius of curvature R across a hole of radius r: 0.01 of the radius of a sphere with the
 *  largest hole closed. An opening wider than that is more likely meant (a pipe's end). */
constexpr Real relative_closable_hole_perimeter = 0.5;

/** A loop of open edges: the boundary of a hole. */
struct BoundaryLoop
{
    std::vector<int> vertices; // in order around the loop
    Real perimeter = 0.0;
    Vec3d centre = Vec3d::Zero(); // mean of its vertices
    Vec3d lower = Vec3d::Zero(), upper = Vec3d::Zero(); // its bounding box
};

/** The loops of open edges (edges of one triangle only) along which every vertex has exactly two
 *  open edges; open edges that branch (a vertex where two holes touch) are in no loop. */
std::vector<BoundaryLoop> findBoundaryLoops(const SurfaceMesh &mesh);

struct HoleClosing
{
    std::size_t holes_closed = 0;
    std::size_t edges_closed = 0;           // open edges the patches closed
    std::size_t cracks_closed = 0;          // loops of zero area: a triangle split at the vertices on its edge
    std::vector<BoundaryLoop> holes_left;   // too large to close, or a crack of another shape
};

/** Closes every crack: a loop whose vertices lie on one line (a T-junction, where one side of an
 *  edge has vertices on it that the other side lacks, as a removed sliver leaves it), by splitting
 *  the triangle on the edge's side at those vertices; a patch there would have no area.
 *  Patches every other boundary loop whose perimeter is at most relative_perimeter times the
 *  bounding-box diagonal of its connected part: a triangle for a loop of three, otherwise a fan
 *  around a new vertex, each patch triangle turned to run its open edge against the triangle
 *  beside it. The new vertex is the loop's centre raised along the patch's normal by what the
 *  tilt of the triangles around the rim says the surface rises there (r sin(tilt) / 2 on average:
 *  r^2 / 2R on a sphere), so a patch on a curved surface bulges with it instead of cutting the
 *  cap off flat. */
HoleClosing closeSmallHoles(SurfaceMesh &mesh, Real relative_perimeter = relative_closable_hole_perimeter);
} // namespace bodyfit
