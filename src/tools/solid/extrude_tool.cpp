#include "skein/tools/solid/extrude_tool.h"

#include "skein/error.h"
#include "skein/geometry/plane.h"
#include "skein/tools/solid/swept_volume.h"

#include <cmath>

namespace skein::tools::solid {

geometry::Plane normalPlane(const SurfaceHit& hit, const view::Camera& camera) {
  constexpr double kAlong = 1e-6;
  const Vec3 n = hit.normal.normalized();
  Vec3 facing = camera.forward() - camera.forward().dot(n) * n;
  if (facing.norm() < kAlong) {
    facing = camera.right() - camera.right().dot(n) * n;
  }
  return geometry::Plane::fromPointNormal(hit.point, facing);
}

std::optional<std::pair<SurfaceHit, Polyline3>> extrusionPath(const document::Document& doc,
                                                              const view::Camera& camera,
                                                              const std::vector<Vec2>& pixels) {
  if (pixels.empty()) {
    return std::nullopt;
  }
  const std::optional<SurfaceHit> hit = surfaceHit(doc, camera, pixels.front());
  if (!hit) {
    return std::nullopt;
  }
  const geometry::Plane plane = normalPlane(*hit, camera);
  Polyline3 path = {hit->point};
  for (std::size_t i = 1; i < pixels.size(); ++i) {
    const geometry::Ray ray = camera.rayThroughPixel(pixels[i]);
    if (const std::optional<double> t = geometry::intersect(ray, plane)) {
      path.push_back(ray.at(*t));
    }
  }
  return std::pair{*hit, path};
}

OptionsPtr ExtrudeTool::parseOptions(const json::JsonReader& /*options*/) const {
  return std::make_shared<ToolOptions>();
}

std::vector<ToolPreset> ExtrudeTool::presets(const ToolContext& /*context*/) const {
  return {};
}

std::optional<std::string> ExtrudeTool::poll(const ToolContext& context) const {
  for (const document::Layer& layer : context.document.layers) {
    if (!layer.surfaces.empty()) {
      return std::nullopt;
    }
  }
  return "extrude: no surface to extrude yet (make a patch first)";
}

Preview ExtrudeTool::preview(const ToolContext& context, const ToolRequest& request) const {
  Preview p;
  const auto path =
      extrusionPath(context.document, context.camera, request.stroke.distinctPositions());
  if (path && path->second.size() >= 2) {
    p.curves.push_back({path->second, PreviewRole::Result});
    p.message = "extrude " + path->first.id;
  }
  return p;
}

document::Edit ExtrudeTool::apply(const ToolContext& context, const ToolRequest& request,
                                  StageTimes& /*stages*/) const {
  const document::Document& doc = context.document;
  const auto found = extrusionPath(doc, context.camera, request.stroke.distinctPositions());
  if (!found) {
    throw InputError("stroke: an extrusion starts on a surface; its first point is on none");
  }
  const auto& [hit, path] = *found;
  const document::Surface& surface = *doc.findSurface(hit.id);
  SweptVolume swept;
  try {
    swept = extrudedVolume(surface, path, SweptVolumeOptions{});
  } catch (const InputError& e) {
    throw withContext("stroke", e);
  }
  document::Curve curve;
  curve.points = path;
  curve.tool = "extrude";
  curve.type = "normal_plane";
  curve.strokes.push_back({request.stroke, context.camera});
  document::Volume v;
  v.vertices = swept.boundary.vertices;
  v.triangles = swept.boundary.triangles;
  v.closed = swept.solid();
  v.surfaces = {hit.id};
  v.hex = swept.hex;
  document::Edit edit;
  edit.label = "extrude " + hit.id;
  edit.additions.push_back({request.layer, 0, std::move(curve)});
  edit.additions.push_back({request.layer, 0, std::move(v)});
  return edit;
}

}  // namespace skein::tools::solid
