#include "skein/tools/plane/plane_tool.h"

#include "skein/error.h"
#include "skein/json/json_reader.h"

#include <chrono>
#include <string>

namespace skein::tools::plane {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

document::Edit planarCurveEdit(const Polyline3& points, const ToolRequest& request,
                               std::string_view tool) {
  document::Curve curve;
  curve.points = points;
  curve.closed = false;
  curve.tool = std::string(tool);
  curve.type = "planar";
  curve.strokes = {request.stroke};
  document::Edit edit;
  edit.label = std::string(tool) + " stroke";
  edit.additions.push_back({request.layer, 0, std::move(curve)});
  return edit;
}

Vec3 viewPlanePoint(const ToolContext& context, const ViewPlaneToolOptions& options) {
  return options.point.value_or(defaultPlanePoint(context.scene, context.camera));
}

}  // namespace

PlaneToolOptions parsePlaneToolOptions(const nlohmann::json& options) {
  const json::JsonReader plane = json::JsonReader(options, "")["plane"];
  const json::JsonReader normal = plane["normal"];
  if (normal.vec3().norm() < 1e-12) {
    normal.fail("a non-zero normal");
  }
  return {geometry::Plane::fromPointNormal(plane["point"].vec3(), normal.vec3())};
}

ViewPlaneToolOptions parseViewPlaneToolOptions(const nlohmann::json& options) {
  const json::JsonReader r(options, "");
  ViewPlaneToolOptions out;
  if (r.has("point")) {
    out.point = r["point"].vec3();
  }
  return out;
}

Vec3 defaultPlanePoint(const scene::RayScene& scene, const view::Camera& camera) {
  const geometry::BoundingBox box = scene.bounds();
  return box.empty() ? camera.target : box.center();
}

geometry::Plane viewPlane(const view::Camera& camera, const Vec3& point) {
  return {point, -camera.forward()};
}

Polyline3 projectOntoPlane(const view::Camera& camera, const std::vector<Vec2>& pixels,
                           const geometry::Plane& plane) {
  Polyline3 out;
  out.reserve(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const geometry::Ray ray = camera.rayThroughPixel(pixels[i]);
    const std::optional<double> t = geometry::intersect(ray, plane);
    if (!t) {
      throw InputError("stroke point " + std::to_string(i) +
                       ": its viewing ray does not meet the sketch plane (parallel to it, or the "
                       "plane is behind the camera)");
    }
    out.push_back(ray.at(*t));
  }
  return out;
}

Polyline3 projectOntoPlaneLenient(const view::Camera& camera, const std::vector<Vec2>& pixels,
                                  const geometry::Plane& plane) {
  Polyline3 out;
  out.reserve(pixels.size());
  for (const Vec2& px : pixels) {
    const geometry::Ray ray = camera.rayThroughPixel(px);
    if (const std::optional<double> t = geometry::intersect(ray, plane)) {
      out.push_back(ray.at(*t));
    }
  }
  return out;
}

document::Edit PlaneTool::apply(const ToolContext& context, const ToolRequest& request,
                                StageTimes& stages) const {
  const PlaneToolOptions options = parsePlaneToolOptions(request.options);
  const auto start = Clock::now();
  const Polyline3 points =
      projectOntoPlane(context.camera, request.stroke.distinctPositions(), options.plane);
  stages.emplace_back("project", msSince(start));
  return planarCurveEdit(points, request, name());
}

Polyline3 PlaneTool::preview(const ToolContext& context, const ToolRequest& request) const {
  try {
    const PlaneToolOptions options = parsePlaneToolOptions(request.options);
    return projectOntoPlaneLenient(context.camera, request.stroke.distinctPositions(),
                                   options.plane);
  } catch (const InputError&) {
    return {};
  }
}

document::Edit ViewPlaneTool::apply(const ToolContext& context, const ToolRequest& request,
                                    StageTimes& stages) const {
  const ViewPlaneToolOptions options = parseViewPlaneToolOptions(request.options);
  const auto start = Clock::now();
  const geometry::Plane plane = viewPlane(context.camera, viewPlanePoint(context, options));
  const Polyline3 points =
      projectOntoPlane(context.camera, request.stroke.distinctPositions(), plane);
  stages.emplace_back("project", msSince(start));
  return planarCurveEdit(points, request, name());
}

Polyline3 ViewPlaneTool::preview(const ToolContext& context, const ToolRequest& request) const {
  try {
    const ViewPlaneToolOptions options = parseViewPlaneToolOptions(request.options);
    const geometry::Plane plane = viewPlane(context.camera, viewPlanePoint(context, options));
    return projectOntoPlaneLenient(context.camera, request.stroke.distinctPositions(), plane);
  } catch (const InputError&) {
    return {};
  }
}

}  // namespace skein::tools::plane
