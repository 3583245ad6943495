#include "skein/session/mesh_source.h"

#include "skein/error.h"
#include "skein/json/json_reader.h"
#include "skein/mesh/mesh_import.h"
#include "skein/mesh/primitives.h"

#include <algorithm>
#include <initializer_list>
#include <string_view>

namespace skein::session {
namespace {

using json::JsonReader;

constexpr std::string_view kBuiltinPrefix = "builtin:";

// Throws when params has a member that the primitive does not take (a typo would be ignored).
void requireKnownKeys(const JsonReader& p, const std::string& name,
                      std::initializer_list<std::string_view> keys) {
  for (const auto& [key, value] : p.value().items()) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      std::string known;
      for (std::string_view k : keys) {
        known += (known.empty() ? "" : ", ") + std::string(k);
      }
      throw InputError(key + ": builtin:" + name + " has no parameter '" + key +
                       "'; its parameters are: " + known);
    }
  }
}

mesh::TriangleMesh builtin(const std::string& name, const JsonReader& p) {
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
    return mesh::sphere(
        {p.number("radius", o.radius), p.vec3("center", o.center), res(o.resolution)});
  }
  if (name == "torus") {
    mesh::TorusOptions o;
    return mesh::torus({p.number("major_radius", o.majorRadius),
                        p.number("minor_radius", o.minorRadius), p.vec3("center", o.center),
                        p.vec3("axis", o.axis), res(o.resolution)});
  }
  if (name == "cylinder" || name == "capsule") {
    mesh::CylinderOptions o;
    const mesh::CylinderOptions opts{p.number("radius", o.radius), p.number("height", o.height),
                                     p.vec3("center", o.center), p.vec3("axis", o.axis),
                                     res(o.resolution)};
    return name == "cylinder" ? mesh::cylinder(opts) : mesh::capsule(opts);
  }
  if (name == "box") {
    mesh::BoxOptions o;
    return mesh::box({p.vec3("size", o.size), p.vec3("center", o.center), res(o.resolution)});
  }
  if (name == "plane") {
    mesh::PlaneOptions o;
    return mesh::plane({p.number("size", o.size), p.vec3("center", o.center),
                        p.vec3("normal", o.normal), res(o.resolution)});
  }
  std::string known;
  for (const std::string& n : builtinPrimitiveNames()) {
    known += (known.empty() ? "builtin:" : ", builtin:") + n;
  }
  throw InputError("source: unknown built-in mesh 'builtin:" + name + "'; known: " + known);
}

}  // namespace

std::vector<std::string> builtinPrimitiveNames() {
  return {"sphere", "torus", "cylinder", "capsule", "box", "plane"};
}

mesh::TriangleMesh loadMesh(const session::MeshSpec& spec, const std::filesystem::path& baseDir) {
  mesh::TriangleMesh m;
  if (spec.source.rfind(kBuiltinPrefix, 0) == 0) {
    const JsonReader params(spec.params, "");
    params.requireObject();
    m = builtin(spec.source.substr(kBuiltinPrefix.size()), params);
  } else {
    if (spec.source.empty()) {
      throw InputError("source: expected a file path or builtin:<name>, found an empty string");
    }
    std::filesystem::path path(spec.source);
    if (path.is_relative() && !baseDir.empty()) {
      path = baseDir / path;
    }
    m = mesh::importMesh(path);
  }
  if (spec.transform != Mat4::Identity()) {
    try {
      m = mesh::transformed(m, spec.transform);
    } catch (const InputError& e) {
      throw withContext("mesh", e);
    }
  }
  return m;
}

}  // namespace skein::session
