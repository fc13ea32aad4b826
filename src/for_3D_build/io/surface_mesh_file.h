// Reading a surface mesh from any format a user may bring: STL and VTP through bodyfit's own
// readers (exact size checks and messages for truncated or corrupt files), OBJ through Simbody's
// PolygonalMesh, polygons split into triangles.
#pragma once

#include "stl_file.h"

#include <string>

namespace bodyfit
{
/** Chooses the reader by the file extension (.stl, .obj, .vtp; case-insensitive). Throws
 *  InputError naming the path for an unknown extension, a missing or unreadable file, an empty
 *  mesh or a NaN/Inf coordinate. */
SurfaceMesh readSurfaceMesh(const std::string &path);
} // namespace bodyfit
