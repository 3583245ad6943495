#pragma once

#include "skein/mesh/triangle_mesh.h"
#include "skein/progress.h"
#include "skein/session/scene_spec.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace skein::session {

// The most triangles a whole scene's meshes (primitives and files together) may have: 20 million.
// A scene costs roughly 150 bytes per triangle to hold and to index for ray queries (about 3 GB at
// the budget), so a scene over it is refused before anything is built.
constexpr std::uint64_t kSceneTriangleBudget = 20'000'000;

// Loads the mesh a MeshSpec names, in world space: a built-in primitive ("builtin:sphere", with
// its parameters from spec.params) or a file (relative paths against baseDir), then applies the
// transform. Throws InputError naming the parameter or the file. Warnings about a file that still
// reads (mesh::importMesh) are appended to `warnings`, when given. A file's read reports to
// `progress` (mesh::importMesh), and throws Cancelled when it is cancelled.
mesh::TriangleMesh loadMesh(const session::MeshSpec& spec, const std::filesystem::path& baseDir,
                            std::vector<std::string>* warnings = nullptr,
                            ProgressSpan progress = {});

// The triangles a MeshSpec will have, as far as is known without building or importing it: exact
// for a primitive, the count a PLY, OFF, STL or OBJ file declares (a lower bound), 0 when the
// format does not say (glTF, GLB, ASCII STL). Throws InputError as loadMesh() would for bad
// parameters or a file refused by mesh::checkMeshFile().
std::uint64_t estimateTriangleCount(const session::MeshSpec& spec,
                                    const std::filesystem::path& baseDir);

// Throws InputError naming kSceneTriangleBudget when `triangles` exceeds it.
void requireWithinTriangleBudget(std::uint64_t triangles);

// Throws InputError "layers[l].meshes[m] (<source>): ... budget of 20000000 triangles ..." at the
// first mesh where the running total of estimateTriangleCount() exceeds kSceneTriangleBudget.
void requireSceneWithinTriangleBudget(const SceneSpec& scene, const std::filesystem::path& baseDir);

// The names of the built-in primitives ("sphere", "torus", ...).
std::vector<std::string> builtinPrimitiveNames();

}  // namespace skein::session
