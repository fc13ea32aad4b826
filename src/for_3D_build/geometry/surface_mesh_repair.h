// Makes a triangle surface as real exporters leave it fit for inside/outside and distance
// queries: welds vertices that are one point to within rounding, closes small holes, drops
// degenerate and duplicate triangles, orients every shell consistently (flipped
// triangles turned back), turns each shell outward, and recognises shells nested inside others
// as cavities (turned inward) and shells that overlap others (their union is the body).
#pragma once

#include "hole_closing.h"
#include "stl_file.h"

#include <string>
#include <vector>

namespace bodyfit
{
struct MeshRepairReport
{
    std::size_t welded_vertices = 0;      // within rounding of another vertex: merged into it
    std::size_t closed_holes = 0;         // small loops of open edges: patched
    std::size_t closed_hole_edges = 0;    // the open edges those patches closed
    std::size_t closed_cracks = 0;        // zero-area loops (T-junctions): closed by splitting a triangle
    std::size_t degenerate_triangles = 0; // zero area or repeated corners: removed
    std::size_t duplicate_triangles = 0;  // same corners as another triangle: removed
    std::size_t reoriented_triangles = 0; // turned over: against their neighbours, or a shell inside out
    std::size_t open_edges = 0;           // edges of one triangle only: holes or gaps
    std::size_t non_manifold_edges = 0;   // edges of three or more triangles
    std::size_t shells = 0;
    std::size_t cavities = 0;             // shells nested inside another shell
    std::vector<BoundaryLoop> open_holes; // loops of open edges too large to close: where the surface is open

    bool isClosed() const { return open_edges == 0 && non_manifold_edges == 0; }
    /** Where the surface stays open, for the user: "N open edges, holes at (x, y, z) ..." or empty. */
    std::string openSurfaceDescription() const;
    /** One line per defect found, for the user. */
    std::vector<std::string> warnings() const;
};

/** A solid of the body: one outer shell with the cavity shells nested in it. Solids may overlap;
 *  the body is their union. */
struct MeshSolid
{
    SurfaceMesh mesh;
    bool closed = true; // no open edges: the ray winding number is exact
};

/** Repairs the mesh and splits it into solids; fills the report. */
std::vector<MeshSolid> repairSurfaceMesh(const SurfaceMesh &mesh, MeshRepairReport &report);
} // namespace bodyfit
