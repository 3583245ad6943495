#pragma once
// Checks of a mesh file made before any parser (assimp in particular) sees it: what a broken or
// hostile file could make a parser do (hang, recurse without bound, allocate gigabytes) is caught
// here, from headers and declared sizes, in plain C++. Also the OFF reader, which needs no
// assimp at all.

#include "skein/mesh/triangle_mesh.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace skein::mesh {

// The largest mesh file Skein reads: 2 GiB.
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{2} << 30;

// What checkMeshFile() learned about a mesh file without reading its geometry.
struct MeshFileCheck {
  // Triangles the file declares, a lower bound (a polygon becomes 1 or more triangles): PLY and
  // OFF face counts, binary STL triangle counts, OBJ face lines; empty when the format does not
  // say (ASCII STL, glTF, GLB).
  std::optional<std::uint64_t> declaredTriangles;
  // Signs of a damaged file that still reads (an OBJ whose last line is cut short).
  std::vector<std::string> warnings;
};

// Checks a mesh file by its extension (any case): the file is regular and at most
// kMaxMeshFileBytes; a PLY header is complete (ends with end_header) and its element counts fit
// the file; an OFF's counts fit the file; a binary STL's triangle count matches the file size; a
// glTF's or GLB's JSON nests at most json::kMaxJsonDepth deep and GLB lengths fit the file; an
// OBJ that looks truncated gets a warning. Throws InputError "<file>: ..." saying what was
// expected and what was found.
MeshFileCheck checkMeshFile(const std::filesystem::path& path);

// Reads an OFF file: an optional "OFF" keyword (COFF, NOFF, ... too), the vertex, face and edge
// counts, vertices (x y z, anything more on the line ignored) and faces (n i1 ... in, colours
// ignored), with '#' comments. Polygons are fanned into triangles; vertices are kept as written.
// Throws InputError "<file>: line L: ..." for a bad count, a missing number, a face with fewer
// than 3 vertices or a vertex index out of range.
TriangleMesh readOff(const std::filesystem::path& path);

}  // namespace skein::mesh
