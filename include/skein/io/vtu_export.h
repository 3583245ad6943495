#pragma once

#include "skein/document/document.h"

#include <string>

namespace skein::io {

// The hexahedra of every volume that has them (Volume::hex) as one VTK XML UnstructuredGrid
// piece, ASCII: Float64 points, Int64 connectivity and offsets, UInt8 types, and an Int32 cell
// array "volume" (the volume's 0-based index in the list of volumes with hexahedra, whose ids a
// comment in the header names). Cells are VTK_HEXAHEDRON (12) in their own order, except a
// hexahedron with exactly one side collapsed (two consecutive bottom corners coincide, and the
// two above them: a 3-sided patch's collapsed side), written as the VTK_WEDGE (13) it is, in
// VTK's wedge order, so that readers' volume, quality and contour filters see a proper cell.
// Throws InputError when no volume has hexahedra.
std::string vtuText(const document::Document& doc);

}  // namespace skein::io
