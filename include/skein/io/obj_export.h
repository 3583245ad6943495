#pragma once

#include "skein/document/document.h"

#include <filesystem>
#include <ostream>
#include <string>

namespace skein::io {

// A layer name or id as written on an OBJ "g" or "o" line: control characters, spaces, DEL and
// the bytes % # \ become %XX (two upper-case hex digits), so that a name can neither end the line
// nor start a comment, and the original name can be recovered; other bytes (UTF-8) are kept.
std::string objName(const std::string& name);

// Writes the document as Wavefront OBJ: one object ("o <id>") per scene mesh, surface and volume
// (v/f), and per curve (v and one `l` polyline, closed curves repeat their first vertex); layers
// are groups ("g <layer>"). Names are written through objName(). Surfaces are written with their
// exactly coincident vertices welded (mesh::weldCoincident), so a band's seam is shared.
void writeObj(const document::Document& doc, std::ostream& out);
// The OBJ text of writeObj, as a string.
std::string objText(const document::Document& doc);
// As above, to a file, atomically (io::writeFileAtomically); throws Error naming it on failure.
void writeObjFile(const document::Document& doc, const std::filesystem::path& path);

}  // namespace skein::io
