// The only translation unit that includes assimp.
#include "skein/mesh/mesh_import.h"

#include "skein/error.h"
#include "skein/file_access.h"
#include "skein/mesh/mesh_file_check.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace skein::mesh {
namespace {

constexpr std::array<const char*, 6> kExtensions = {".obj", ".ply",  ".stl",
                                                    ".off", ".gltf", ".glb"};

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

bool isMeshFile(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  return std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end();
}

namespace {

// Assimp's progress (reading, then its post-processing steps) into a ProgressSpan; asks assimp to
// stop when the span's progress is cancelled.
class ProgressAdapter : public Assimp::ProgressHandler {
 public:
  explicit ProgressAdapter(ProgressSpan span) : span_(span) {}
  bool Update(float percentage) override {
    if (percentage >= 0.0F) {
      span_.set(static_cast<double>(percentage));
    }
    return !span_.cancelled();
  }

 private:
  ProgressSpan span_;
};

}  // namespace

TriangleMesh importMesh(const std::filesystem::path& path, std::vector<std::string>* warnings,
                        ProgressSpan progress) {
  const std::string name = path.string();
  if (progress.cancelled()) {
    throw Cancelled(name + ": reading the mesh was cancelled");
  }
  requireRegularFile(path, "mesh file");
  if (!isMeshFile(path)) {
    throw InputError(name + ": unsupported mesh format '" + lowerExtension(path) +
                     "'; expected .obj, .ply, .stl, .off, .gltf or .glb");
  }
  // What assimp cannot be trusted with (hangs, deep recursion, huge allocations) is refused here.
  const MeshFileCheck check = checkMeshFile(path);
  if (warnings != nullptr) {
    for (const std::string& w : check.warnings) {
      warnings->push_back(name + ": " + w);
    }
  }
  if (lowerExtension(path) == ".off") {  // read here: assimp would clamp bad indices
    TriangleMesh mesh = readOff(path);
    try {
      mesh.validate();
    } catch (const InputError& e) {
      throw withContext(name, e);
    }
    progress.set(1.0);
    return mesh;
  }

  Assimp::Importer importer;
  // The importer owns the handler it is given (and deletes it).
  importer.SetProgressHandler(new ProgressAdapter(progress));
  // Keep positions only, so welding merges vertices that differ just in normals or UVs.
  importer.SetPropertyInteger(
      AI_CONFIG_PP_RVC_FLAGS,
      aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
          aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
          aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS | aiComponent_MATERIALS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_RemoveComponent | aiProcess_Triangulate |
                         aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                         aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(name, flags);
  // Assimp heeds its handler's answer in some steps only: cancelled is checked here too.
  if (progress.cancelled()) {
    throw Cancelled(name + ": reading the mesh was cancelled");
  }
  if (scene == nullptr) {
    std::string signs;  // a truncated file often explains what assimp says
    for (const std::string& w : check.warnings) {
      signs += "; " + w;
    }
    throw InputError(name + ": cannot read mesh: " + importer.GetErrorString() + signs);
  }

  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if ((in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) {
      continue;
    }
    const int offset = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) {
        continue;
      }
      mesh.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                  offset + static_cast<int>(face.mIndices[1]),
                                  offset + static_cast<int>(face.mIndices[2]));
    }
  }
  try {
    mesh.validate();
  } catch (const InputError& e) {
    throw withContext(name, e);
  }
  progress.set(1.0);
  return mesh;
}

}  // namespace skein::mesh
