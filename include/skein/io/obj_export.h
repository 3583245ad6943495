#pragma once

#include "skein/document/document.h"

#include <filesystem>
#include <ostream>
#include <string>

namespace skein::io {

// Writes the document as Wavefront OBJ: one object ("o <id>") per scene mesh, surface and volume
// (v/f), and per curve (v and one `l` polyline, closed curves repeat their first vertex).
void writeObj(const document::Document& doc, std::ostream& out);
// The OBJ text of writeObj, as a string.
std::string objText(const document::Document& doc);
// As above, to a file, atomically (io::writeFileAtomically); throws Error naming it on failure.
void writeObjFile(const document::Document& doc, const std::filesystem::path& path);

}  // namespace skein::io
