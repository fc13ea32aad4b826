// Reading a VTK XML PolyData file (.vtp) of ASCII data arrays: the points and polygons of every
// piece, polygons split into fans of triangles. bodyfit's own parser of the small, strict XML
// subset VTK writes (elements, attributes in quotes, declarations, comments), every read
// bounded by the text: Simbody's reader, through TinyXML, aborts or reads past its buffer on
// damaged files.
#pragma once

#include "stl_file.h"

#include <string>

namespace bodyfit
{
/** Throws InputError naming the path and the offset for markup that is not well formed, a data
 *  array that is not ASCII, a count that does not match, an index out of range, a NaN or
 *  infinite coordinate, or no triangles. */
SurfaceMesh readVtpFile(const std::string &path);
} // namespace bodyfit
