#pragma once

#include "skein/document/document.h"

#include <string>

namespace skein::io {

// The hexahedra of every volume that has them (Volume::hex) as one VTK XML UnstructuredGrid
// piece, ASCII: Float64 points, Int64 connectivity and offsets, UInt8 types (VTK_HEXAHEDRON =
// 12), and an Int32 cell array "volume" (the volume's 0-based index in the list of volumes with
// hexahedra, whose ids a comment in the header names). Throws InputError when no volume has
// hexahedra.
std::string vtuText(const document::Document& doc);

}  // namespace skein::io
