#include "skein/tools/skip/scaffolds.h"

#include "skein/error.h"
#include "skein/mesh/mesh_import.h"
#include "skein/mesh/primitives.h"
#include "skein/mesh/tube.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace skein::tools::skip {

nlohmann::json toJson(const TubeRecord& record) {
  return {{"curve", record.curve}, {"radius", record.radius}};
}

std::vector<document::Id> referencesOf(const TubeRecord& record) {
  return {record.curve};
}

bool isScaffold(const document::Volume& volume) {
  const auto* kind = volume.data.get<std::string>(kScaffoldKey);
  return kind != nullptr && (*kind == kTransientType || *kind == kTubeType);
}

namespace {

std::shared_ptr<const mesh::TriangleMesh> volumeMesh(const document::Volume& v) {
  auto m = std::make_shared<mesh::TriangleMesh>();
  m->vertices = v.vertices;
  m->triangles = v.triangles;
  return m;
}

std::vector<const document::Volume*> scaffolds(const document::Document& doc) {
  std::vector<const document::Volume*> out;
  for (const document::Layer& layer : doc.layers) {
    for (const document::Volume& v : layer.volumes) {
      if (isScaffold(v) && !v.triangles.empty()) {
        out.push_back(&v);
      }
    }
  }
  return out;
}

std::vector<std::string> layerNames(const document::Document& doc) {
  std::vector<std::string> out;
  for (const document::Layer& layer : doc.layers) {
    out.push_back(layer.name);
  }
  return out;
}

// The rays of the scene meshes and scaffolds, and which ray-scene object is a scaffold (by id).
struct ScaffoldRays {
  scene::RayScene rays;
  std::vector<std::pair<scene::ObjectId, document::Id>> scaffoldObjects;
};

const ScaffoldRays& scaffoldRays(const ToolContext& context) {
  const document::Document& doc = context.document;
  const std::function<ScaffoldRays()> build = [&doc] {
    ScaffoldRays out;
    for (const document::Layer& layer : doc.layers) {
      for (const document::SceneMesh& m : layer.meshes) {
        out.rays.add(m.mesh);
      }
    }
    for (const document::Volume* v : scaffolds(doc)) {
      out.scaffoldObjects.emplace_back(out.rays.add(volumeMesh(*v)), v->id);
    }
    return out;
  };
  return context.cache.require<ScaffoldRays>(
      "skip.scaffold_rays", cache::Dependencies{layerNames(doc), false, false, {}}, build);
}

const scene::DistanceField& scaffoldField(const ToolContext& context,
                                          const document::Volume& volume) {
  const std::function<scene::DistanceField()> build = [&volume] {
    return scene::DistanceField(*volumeMesh(volume));
  };
  return context.cache.require<scene::DistanceField>(
      "skip.field." + volume.id, cache::Dependencies{{}, false, false, {volume.id}}, build);
}

double sceneSize(const SkipScene& s) {
  return s.workspace.empty() ? 0.0 : s.unitScale();
}

// The rotation taking +y to unit n.
Mat3 rotationFromY(const Vec3& n) {
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitY(), n).toRotationMatrix();
}

}  // namespace

SkipScene scaffoldedScene(const ToolContext& context) {
  const std::vector<const document::Volume*> extra = scaffolds(context.document);
  if (extra.empty()) {
    return skipScene(context);
  }
  SkipScene out = skipScene(context);
  const ScaffoldRays& rays = scaffoldRays(context);
  out.rays = &rays.rays;
  for (const document::Volume* v : extra) {
    out.fields.push_back(&scaffoldField(context, *v));
  }
  out.workspace = rays.rays.bounds();
  return out;
}

mesh::TriangleMesh transientSource(const std::string& source) {
  const std::string prefix = "builtin:";
  if (source.starts_with(prefix)) {
    const std::string name = source.substr(prefix.size());
    if (name == "sphere") {
      return mesh::sphere({1.0, Vec3::Zero(), 32});
    }
    if (name == "torus") {
      return mesh::torus({1.0, 0.25, Vec3::Zero(), Vec3::UnitY(), 32});
    }
    if (name == "cylinder") {
      return mesh::cylinder({0.5, 1.0, Vec3::Zero(), Vec3::UnitY(), 32});
    }
    if (name == "capsule") {
      return mesh::capsule({0.5, 1.0, Vec3::Zero(), Vec3::UnitY(), 32});
    }
    if (name == "box") {
      return mesh::box({Vec3::Ones(), Vec3::Zero(), 1});
    }
    throw InputError(
        "source: expected builtin:sphere, builtin:torus, builtin:cylinder, "
        "builtin:capsule, builtin:box or a mesh file, found '" +
        source + "'");
  }
  try {
    return mesh::importMesh(source);
  } catch (const InputError& err) {
    throw InputError(std::string("source: ") + err.what());
  }
}

mesh::TriangleMesh placeTransient(const mesh::TriangleMesh& unit, const std::optional<Vec3>& at,
                                  const Vec3& normal, double scale) {
  mesh::TriangleMesh out = unit;
  const geometry::BoundingBox box = unit.bounds();
  if (!at) {
    const Vec3 c = box.center();
    for (Vec3& p : out.vertices) {
      p = scale * (p - c);
    }
    return out;
  }
  // The lowest point along +y, centred in x and z, rests on the surface.
  const Vec3 base(box.center().x(), box.min.y(), box.center().z());
  const Mat3 r = rotationFromY(normal.normalized());
  for (Vec3& p : out.vertices) {
    p = *at + r * (scale * (p - base));
  }
  return out;
}

document::Edit addTransient(const ToolContext& context, const json::JsonReader& args) {
  const std::string source = args.string("source", "builtin:sphere");
  const SkipScene s = scaffoldedScene(context);
  const double size = sceneSize(s);
  const double scale = args.number("scale", size > 0.0 ? 0.1 * size : 1.0);
  if (scale <= 0.0) {
    args["scale"].fail("a scale > 0");
  }
  const mesh::TriangleMesh unit = transientSource(source);
  std::optional<Vec3> at;
  Vec3 normal = Vec3::UnitY();
  if (size > 0.0) {
    if (!args.has("at")) {
      throw InputError(
          "at: expected the pixel [x, y] of a surface to place the transient on, "
          "found none (the scene has geometry)");
    }
    const Vec2 pixel = args["at"].vec2();
    const geometry::Ray ray = context.camera.rayThroughPixel(pixel);
    const std::optional<scene::Hit> hit = s.rays->firstHit(ray);
    if (!hit) {
      args["at"].fail("a pixel on a surface (its ray meets no geometry)");
    }
    at = hit->point;
    normal = hit->normal.dot(ray.direction) > 0.0 ? Vec3(-hit->normal) : hit->normal;
  }
  document::Volume v;
  const mesh::TriangleMesh placed = placeTransient(unit, at, normal, scale);
  v.vertices = placed.vertices;
  v.triangles = placed.triangles;
  v.closed = true;
  v.data.set(kScaffoldKey, document::makeData(kScaffoldKey, std::string(kTransientType)));
  v.data.set("skip.transient_source", document::makeData("skip.transient_source", source));
  const Vec3 anchor = at ? *at : Vec3::Zero();
  v.data.set(kTransientAnchorKey,
             document::makeData(kTransientAnchorKey,
                                std::vector<double>{anchor.x(), anchor.y(), anchor.z()}));
  document::Edit edit;
  edit.label = "add transient";
  edit.additions.push_back({context.document.layers.back().name, 0, std::move(v)});
  return edit;
}

document::Edit removeTransient(const ToolContext& context, const json::JsonReader& args) {
  document::Edit edit;
  edit.label = "remove transient";
  if (args.has("id")) {
    const std::string id = args["id"].string();
    const document::Volume* v = context.document.findVolume(id);
    if (v == nullptr || !isScaffold(*v)) {
      args["id"].fail("the id of a transient object or tube");
    }
    edit.removals.push_back(id);
    return edit;
  }
  if (!args.has("at")) {
    throw InputError("remove_transient: expected an id or a pixel (at), found neither");
  }
  if (scaffolds(context.document).empty()) {
    args["at"].fail("a pixel on a transient object (there are none)");
  }
  const std::optional<document::Id> id = scaffoldAt(context, args["at"].vec2());
  if (!id) {
    args["at"].fail("a pixel on a transient object (its ray meets none)");
  }
  edit.removals.push_back(*id);
  return edit;
}

std::optional<document::Id> scaffoldAt(const ToolContext& context, const Vec2& pixel) {
  if (scaffolds(context.document).empty()) {
    return std::nullopt;
  }
  const ScaffoldRays& rays = scaffoldRays(context);
  const geometry::Ray ray = context.camera.rayThroughPixel(pixel);
  for (const scene::Hit& hit : rays.rays.allHits(ray)) {
    for (const auto& [object, id] : rays.scaffoldObjects) {
      if (object == hit.object) {
        return id;
      }
    }
  }
  return std::nullopt;
}

document::Edit scaleTransient(const ToolContext& context, const json::JsonReader& args) {
  const double factor = args["factor"].number();
  if (!(factor > 0.0) || !std::isfinite(factor)) {
    args["factor"].fail("a finite factor > 0");
  }
  std::string id;
  if (args.has("id")) {
    id = args["id"].string();
  } else if (args.has("at")) {
    const std::optional<document::Id> hit = scaffoldAt(context, args["at"].vec2());
    if (!hit) {
      args["at"].fail("a pixel on a transient object (its ray meets none)");
    }
    id = *hit;
  } else {
    throw InputError("scale_transient: expected an id or a pixel (at), found neither");
  }
  const document::Volume* v = context.document.findVolume(id);
  const auto* type = v == nullptr ? nullptr : v->data.get<std::string>(kScaffoldKey);
  if (type == nullptr || *type != kTransientType) {
    args[args.has("id") ? "id" : "at"].fail("a transient object (found '" + id + "')");
  }
  Vec3 anchor = Vec3::Zero();
  const auto* stored = v->data.get<std::vector<double>>(kTransientAnchorKey);
  if (stored != nullptr && stored->size() == 3) {
    anchor = Vec3((*stored)[0], (*stored)[1], (*stored)[2]);
  } else {
    geometry::BoundingBox box;
    for (const Vec3& p : v->vertices) {
      box.extend(p);
    }
    anchor = box.center();
  }
  document::Volume scaled = *v;
  for (Vec3& p : scaled.vertices) {
    p = anchor + factor * (p - anchor);
  }
  document::Edit edit;
  edit.label = "scale transient";
  edit.replacements.emplace_back(std::move(scaled));
  return edit;
}

document::Edit curveToGeometry(const ToolContext& context, const json::JsonReader& args) {
  const std::string id = args["curve"].string();
  const document::Curve* curve = context.document.findCurve(id);
  if (curve == nullptr) {
    args["curve"].fail("the id of a curve");
  }
  const SkipScene s = scaffoldedScene(context);
  const double size = sceneSize(s);
  const double radius = args.number("radius", 0.01 * (size > 0.0 ? size : 1.0));
  if (radius <= 0.0) {
    args["radius"].fail("a radius > 0");
  }
  mesh::TriangleMesh m;
  try {
    m = mesh::tube(curve->points, {radius, 12, curve->closed});
  } catch (const InputError& err) {
    throw InputError(std::string("curve: ") + err.what());
  }
  document::Volume v;
  v.vertices = std::move(m.vertices);
  v.triangles = std::move(m.triangles);
  v.closed = true;
  v.data.set(kScaffoldKey, document::makeData(kScaffoldKey, std::string(kTubeType)));
  v.data.set("skip.tube", document::makeData("skip.tube", TubeRecord{id, radius}));
  document::Edit edit;
  edit.label = "curve to geometry";
  edit.additions.push_back({context.document.layerOf(id)->name, 0, std::move(v)});
  return edit;
}

}  // namespace skein::tools::skip
