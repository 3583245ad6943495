#pragma once

#include "skein/document/document.h"

#include <string>

namespace skein::io {

// The document as ASCII PLY (one vertex list): the triangles of every scene mesh, surface and
// volume as `face` elements, and every curve's segments (a closed curve's closing one too) as
// `edge` elements (vertex1, vertex2). A comment line per item names it and its vertex range
// ("comment item c1 curve layer base vertices 8 3"). Surfaces are written with their exactly
// coincident vertices welded (mesh::weldCoincident: an envelope band's seam row, a 3-sided
// patch's collapsed side), so a band is one connected mesh.
std::string plyText(const document::Document& doc);

}  // namespace skein::io
