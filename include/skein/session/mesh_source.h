#pragma once

#include "skein/mesh/triangle_mesh.h"
#include "skein/session/scene_spec.h"

#include <filesystem>

namespace skein::session {

// Loads the mesh a MeshSpec names, in world space: a built-in primitive ("builtin:sphere", with
// its parameters from spec.params) or a file (relative paths against baseDir), then applies the
// transform. Throws InputError naming the parameter or the file.
mesh::TriangleMesh loadMesh(const session::MeshSpec& spec, const std::filesystem::path& baseDir);

// The names of the built-in primitives ("sphere", "torus", ...).
std::vector<std::string> builtinPrimitiveNames();

}  // namespace skein::session
