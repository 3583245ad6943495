#pragma once

#include "skein/mesh/triangle_mesh.h"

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
// (a truncated OBJ) are appended to `warnings` as "<file>: ...", when given.
TriangleMesh importMesh(const std::filesystem::path& path,
                        std::vector<std::string>* warnings = nullptr);

}  // namespace skein::mesh
