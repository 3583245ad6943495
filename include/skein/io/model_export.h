#pragma once
// The one entry point for exporting a model: the format comes from the output file's extension
// (docs/formats.md, "Export formats"). Every exporter makes the file's bytes first; the file is
// then written atomically (io::writeFileAtomically).

#include "skein/document/document.h"
#include "skein/io/cad_export.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skein::io {

enum class ExportFormat {
  Obj,   // Wavefront OBJ: meshes, surfaces, volumes (triangles), curves (`l` polylines)
  Ply,   // ASCII PLY: the same, in one vertex list; curves as `edge` elements
  Glb,   // binary glTF 2.0: a node per layer, a child node per item (triangles or line strips)
  Step,  // STEP AP214 (OpenCASCADE): curves as B-spline curves, patches as B-spline surfaces
  Iges,  // IGES 5.3 (OpenCASCADE): the same as STEP
  Vtu,   // VTK XML unstructured grid (ASCII): the volumes' hexahedra (VTK_HEXAHEDRON = 12)
};

// Options of every exporter; each format reads its own.
struct ExportOptions {
  CadOptions cad;  // STEP and IGES
};

// The format's lower-case name ("obj", "step").
std::string exportFormatName(ExportFormat format);
// The format named `name` ("obj", "ply", "glb", "step"/"stp", "iges"/"igs", "vtu";
// case-insensitive), or nullopt.
std::optional<ExportFormat> parseExportFormat(std::string_view name);
// The format of a path from its extension; throws InputError naming the path, the extension
// found and the supported ones.
ExportFormat exportFormatOf(const std::filesystem::path& path);
// The file extensions export understands, with their dot (".obj", ".stp", ...).
std::vector<std::string> exportExtensions();

// The bytes of the document in `format`. Throws InputError when the document has nothing the
// format can hold (no hexahedra for VTU; no curves, surfaces or volumes for STEP/IGES), naming
// what was expected and what was found. OBJ, PLY and GLB of an empty document are valid, empty
// files.
std::string exportBytes(const document::Document& doc, ExportFormat format,
                        const ExportOptions& options = {});

// Writes the document to `path` in the format of its extension, atomically. Throws InputError
// (bad extension, nothing to export: with the path) or Error (the file cannot be written).
void exportModel(const document::Document& doc, const std::filesystem::path& path,
                 const ExportOptions& options = {});

}  // namespace skein::io
