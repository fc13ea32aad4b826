// STL surface files: the body shapes that particles are generated inside.
#pragma once

#include "base_data_type.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace bodyfit
{
/** Triangle surface as read from a file: vertices welded (bit-identical coordinates share one index). */
struct SurfaceMesh
{
    std::vector<Vec3d> vertices;
    std::vector<std::array<int, 3>> triangles;
    /** Triangles left out by readStlFile because two of their corners welded into one vertex. */
    std::size_t dropped_degenerate_triangles = 0;
};

/** Reads ASCII or binary STL. Binary is recognised by its size (84 + 50*n bytes with n from the
 *  header) even when its 80-byte header begins with "solid"; otherwise ASCII is parsed.
 *  Coordinates +0 and -0 are welded together. Throws InputError naming the path when the file
 *  is missing, truncated, unparsable, has no triangles or has a NaN/Inf coordinate. */
SurfaceMesh readStlFile(const std::string &path);

/** Writes binary STL (80-byte header text, little-endian float32), atomically. The header text is
 *  cut at 80 bytes and padded with spaces; facet normals are computed from the vertices.
 *  Throws InputError for a triangle index out of range or a coordinate that is not a finite float. */
void writeBinaryStlFile(const std::string &path, const SurfaceMesh &mesh, const std::string &header_text);
} // namespace bodyfit
