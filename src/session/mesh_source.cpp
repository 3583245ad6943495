#include "skein/session/mesh_source.h"

#include "skein/error.h"
#include "skein/json/json_reader.h"
#include "skein/mesh/mesh_file_check.h"
#include "skein/mesh/mesh_import.h"
#include "skein/mesh/primitives.h"

#include <algorithm>
#include <string_view>
#include <type_traits>
#include <variant>

namespace skein::session {
namespace {

using json::JsonReader;

constexpr std::string_view kBuiltinPrefix = "builtin:";

// Throws when params has a member that the primitive does not take (a typo would be ignored).
void requireKnownKeys(const JsonReader& p, const std::string& name,
                      const std::vector<std::string>& keys) {
  p.requireKnownKeys(keys, "builtin:" + name, "parameter");
}

// A built-in primitive's options, parsed from its parameters.
struct Builtin {
  std::string name;
  std::variant<mesh::SphereOptions, mesh::TorusOptions, mesh::CylinderOptions, mesh::BoxOptions,
               mesh::PlaneOptions>
      options;
};

Builtin parseBuiltin(const std::string& name, const JsonReader& p) {
  if (name == "sphere") {
    requireKnownKeys(p, name, {"radius", "center", "resolution"});
  } else if (name == "torus") {
    requireKnownKeys(p, name, {"major_radius", "minor_radius", "center", "axis", "resolution"});
  } else if (name == "cylinder" || name == "capsule") {
    requireKnownKeys(p, name, {"radius", "height", "center", "axis", "resolution"});
  } else if (name == "box") {
    requireKnownKeys(p, name, {"size", "center", "resolution"});
  } else if (name == "plane") {
    requireKnownKeys(p, name, {"size", "center", "normal", "resolution"});
  }
  auto res = [&p](int fallback) { return p.integer("resolution", fallback); };
  if (name == "sphere") {
    mesh::SphereOptions o;
    return {name, mesh::SphereOptions{p.number("radius", o.radius), p.vec3("center", o.center),
                                      res(o.resolution)}};
  }
  if (name == "torus") {
    mesh::TorusOptions o;
    return {name,
            mesh::TorusOptions{p.number("major_radius", o.majorRadius),
                               p.number("minor_radius", o.minorRadius), p.vec3("center", o.center),
                               p.vec3("axis", o.axis), res(o.resolution)}};
  }
  if (name == "cylinder" || name == "capsule") {
    mesh::CylinderOptions o;
    return {name, mesh::CylinderOptions{p.number("radius", o.radius), p.number("height", o.height),
                                        p.vec3("center", o.center), p.vec3("axis", o.axis),
                                        res(o.resolution)}};
  }
  if (name == "box") {
    mesh::BoxOptions o;
    return {name, mesh::BoxOptions{p.vec3("size", o.size), p.vec3("center", o.center),
                                   res(o.resolution)}};
  }
  if (name == "plane") {
    mesh::PlaneOptions o;
    return {name, mesh::PlaneOptions{p.number("size", o.size), p.vec3("center", o.center),
                                     p.vec3("normal", o.normal), res(o.resolution)}};
  }
  std::string known;
  for (const std::string& n : builtinPrimitiveNames()) {
    known += (known.empty() ? "builtin:" : ", builtin:") + n;
  }
  throw InputError("source: unknown built-in mesh 'builtin:" + name + "'; known: " + known);
}

// The builtin a spec names (its source starts with "builtin:"), parsed.
Builtin parseBuiltin(const session::MeshSpec& spec) {
  const JsonReader params(spec.params, "");
  params.requireObject();
  return parseBuiltin(spec.source.substr(kBuiltinPrefix.size()), params);
}

bool isBuiltin(const session::MeshSpec& spec) {
  return spec.source.rfind(kBuiltinPrefix, 0) == 0;
}

mesh::TriangleMesh build(const Builtin& b) {
  return std::visit(
      [&b](const auto& o) -> mesh::TriangleMesh {
        using T = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<T, mesh::SphereOptions>) {
          return mesh::sphere(o);
        } else if constexpr (std::is_same_v<T, mesh::TorusOptions>) {
          return mesh::torus(o);
        } else if constexpr (std::is_same_v<T, mesh::CylinderOptions>) {
          return b.name == "cylinder" ? mesh::cylinder(o) : mesh::capsule(o);
        } else if constexpr (std::is_same_v<T, mesh::BoxOptions>) {
          return mesh::box(o);
        } else {
          return mesh::plane(o);
        }
      },
      b.options);
}

std::size_t triangleCount(const Builtin& b) {
  return std::visit(
      [&b](const auto& o) -> std::size_t {
        using T = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<T, mesh::SphereOptions>) {
          return mesh::sphereTriangleCount(o);
        } else if constexpr (std::is_same_v<T, mesh::TorusOptions>) {
          return mesh::torusTriangleCount(o);
        } else if constexpr (std::is_same_v<T, mesh::CylinderOptions>) {
          return b.name == "cylinder" ? mesh::cylinderTriangleCount(o)
                                      : mesh::capsuleTriangleCount(o);
        } else if constexpr (std::is_same_v<T, mesh::BoxOptions>) {
          return mesh::boxTriangleCount(o);
        } else {
          return mesh::planeTriangleCount(o);
        }
      },
      b.options);
}

// The file a non-builtin spec names, relative paths against baseDir.
std::filesystem::path meshPath(const session::MeshSpec& spec,
                               const std::filesystem::path& baseDir) {
  if (spec.source.empty()) {
    throw InputError("source: expected a file path or builtin:<name>, found an empty string");
  }
  std::filesystem::path path(spec.source);
  if (path.is_relative() && !baseDir.empty()) {
    path = baseDir / path;
  }
  return path;
}

}  // namespace

std::vector<std::string> builtinPrimitiveNames() {
  return {"sphere", "torus", "cylinder", "capsule", "box", "plane"};
}

mesh::TriangleMesh loadMesh(const session::MeshSpec& spec, const std::filesystem::path& baseDir,
                            std::vector<std::string>* warnings, ProgressSpan progress) {
  mesh::TriangleMesh m = isBuiltin(spec)
                             ? build(parseBuiltin(spec))
                             : mesh::importMesh(meshPath(spec, baseDir), warnings, progress);
  if (spec.transform != Mat4::Identity()) {
    try {
      m = mesh::transformed(m, spec.transform);
    } catch (const InputError& e) {
      throw withContext("mesh", e);
    }
  }
  return m;
}

std::uint64_t estimateTriangleCount(const session::MeshSpec& spec,
                                    const std::filesystem::path& baseDir) {
  if (isBuiltin(spec)) {
    return triangleCount(parseBuiltin(spec));
  }
  return mesh::checkMeshFile(meshPath(spec, baseDir)).declaredTriangles.value_or(0);
}

void requireWithinTriangleBudget(std::uint64_t triangles) {
  if (triangles > kSceneTriangleBudget) {
    throw InputError("the scene's meshes would have " + std::to_string(triangles) +
                     " triangles so far, more than the budget of " +
                     std::to_string(kSceneTriangleBudget) + " triangles for a whole scene");
  }
}

void requireSceneWithinTriangleBudget(const SceneSpec& scene,
                                      const std::filesystem::path& baseDir) {
  std::uint64_t total = 0;
  for (std::size_t l = 0; l < scene.layers.size(); ++l) {
    const LayerSpec& layer = scene.layers[l];
    for (std::size_t m = 0; m < layer.meshes.size(); ++m) {
      try {
        total += estimateTriangleCount(layer.meshes[m], baseDir);
        requireWithinTriangleBudget(total);
      } catch (const InputError& e) {
        throw withContext("layers[" + std::to_string(l) + "].meshes[" + std::to_string(m) + "] (" +
                              layer.meshes[m].source + ")",
                          e);
      }
    }
  }
}

}  // namespace skein::session
