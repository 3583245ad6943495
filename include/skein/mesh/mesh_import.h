#pragma once

#include "skein/mesh/triangle_mesh.h"
#include "skein/progress.h"

#include <filesystem>
#include <string>
#include <vector>

namespace skein::mesh {

// True when the path's extension (any case) is one importMesh() reads: .obj .ply .stl .off
// .gltf .glb.
bool isMeshFile(const std::filesystem::path& path);

// Reads a triangle mesh from an OBJ, PLY, STL, glTF or GLB file (through assimp, after
// checkMeshFile()) or an OFF file (readOff(), without assimp). Polygons are triangulated, node
// transforms applied, all meshes in the file merged and (except OFF) vertices welded. Throws
// InputError naming the file when it is missing, not a regular file, unreadable, not a mesh,
// refused by checkMeshFile(), or fails TriangleMesh::validate(). Signs of damage that still read
// (a truncated OBJ) are appended to `warnings` as "<file>: ...", when given. Reports how far the
// read has got to `progress` (assimp's reading and its post-processing steps; an OFF file at its
// end), and throws Cancelled when it is cancelled (checked before and after the read, and within
// it where assimp heeds its progress handler).
TriangleMesh importMesh(const std::filesystem::path& path,
                        std::vector<std::string>* warnings = nullptr, ProgressSpan progress = {});

}  // namespace skein::mesh
