#pragma once

#include "skein/document/document.h"

#include <string>

namespace skein::io {

// The document as binary glTF 2.0 (.glb): one scene whose root nodes are the layers (named as
// the layers), each with a child node per item named by its id, and a mesh per item: triangles
// (mode 4) for scene meshes, surfaces and volumes, a line strip (mode 3; a closed curve repeats
// its first vertex) for curves. Positions are float32 with min/max, indices uint32; the JSON
// chunk is padded with spaces and the binary chunk with zeros to 4 bytes. Surfaces are written
// with their exactly coincident vertices welded (mesh::weldCoincident), as in OBJ and PLY.
std::string glbBytes(const document::Document& doc);

}  // namespace skein::io
