#include "skein/tools/plane/plane_tool.h"

#include "skein/error.h"
#include "skein/geometry/plane_grid.h"

#include <chrono>
#include <cmath>
#include <string>

namespace skein::tools::plane {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

nlohmann::json planeJson(const Vec3& point, const Vec3& normal) {
  return {{"plane",
           {{"point", {point.x(), point.y(), point.z()}},
            {"normal", {normal.x(), normal.y(), normal.z()}}}}};
}

// Where principal planes pass: the scene centre, or the origin in an empty scene (so that
// panning the camera does not move them).
Vec3 sceneCentre(const ToolContext& context) {
  const geometry::BoundingBox box = context.scene.bounds();
  return box.empty() ? Vec3::Zero() : box.center();
}

void requireEyeOffPlane(const view::Camera& camera, const geometry::Plane& plane) {
  if (camera.projection != view::Projection::Perspective) {
    return;
  }
  const double scale = std::max(1.0, (camera.eye - camera.target).norm());
  if (std::abs(plane.signedDistance(camera.eye)) <= 1e-9 * scale) {
    throw InputError(
        "sketch plane: it passes through the camera's eye, so every viewing ray meets it at the "
        "eye; expected a plane that does not contain the eye");
  }
}

document::Edit planarCurveEdit(Polyline3 points, const ToolContext& context,
                               const ToolRequest& request, std::string_view tool) {
  document::Curve curve;
  curve.points = std::move(points);
  curve.closed = false;
  curve.tool = std::string(tool);
  curve.type = "planar";
  curve.strokes = {drawnStroke(context, request)};
  document::Edit edit;
  edit.label = std::string(tool) + " stroke";
  edit.additions.push_back({request.layer, 0, std::move(curve)});
  return edit;
}

geometry::Plane viewPlaneFor(const ToolContext& context, const ViewPlaneToolOptions& options) {
  return viewPlane(context.camera,
                   options.point.value_or(defaultPlanePoint(context.scene, context.camera)));
}

// The incremental operation of both plane tools: each new sample is projected once; the preview
// is the projected points so far, and finish() reuses them when every sample met the plane.
class PlaneOperation final : public StrokeOperation {
 public:
  PlaneOperation(const ToolContext& context, StrokeStart start, geometry::Plane plane,
                 std::string tool)
      : StrokeOperation(context, std::move(start)),
        plane_(std::move(plane)),
        tool_(std::move(tool)) {
    preview_.curves.push_back({{}, PreviewRole::Result});
  }

  // Finishes with `finisher`'s apply() instead of reusing the projected points.
  void finishWith(const Tool& finisher) { finisher_ = &finisher; }

  document::Edit finish(StageTimes& stages) override {
    if (finisher_ != nullptr) {
      return finisher_->apply(context(), request(), stages);
    }
    const auto start = Clock::now();
    Polyline3 points = missed_ ? projectOntoPlane(context().camera, stroke().distinctPositions(),
                                                  plane_)  // throws, naming the sample
                               : preview_.curves.front().points;
    if (!missed_) {
      requireEyeOffPlane(context().camera, plane_);
    }
    stages.emplace_back("project", msSince(start));
    return planarCurveEdit(std::move(points), context(), request(), tool_);
  }

 private:
  void extended(std::size_t firstNew) override {
    Polyline3& out = preview_.curves.front().points;
    const auto& samples = stroke().points;
    for (std::size_t i = firstNew; i < samples.size(); ++i) {
      const Vec2& px = samples[i].position;
      // The same rule as Stroke::distinctPositions(): skip repeats of the last distinct pixel.
      if (hasLast_ && (px - last_).norm() <= 1e-9) {
        continue;
      }
      if (!allFinite(px)) {
        missed_ = true;
        continue;
      }
      last_ = px;
      hasLast_ = true;
      if (const std::optional<Vec3> p = projectPixel(context().camera, px, plane_)) {
        out.push_back(*p);
      } else {
        missed_ = true;
      }
    }
  }

  geometry::Plane plane_;
  std::string tool_;
  const Tool* finisher_ = nullptr;
  Vec2 last_ = Vec2::Zero();
  bool hasLast_ = false;
  bool missed_ = false;
};

}  // namespace

std::unique_ptr<StrokeOperation> planePreviewOperation(const Tool& tool, const ToolContext& context,
                                                       StrokeStart start,
                                                       const geometry::Plane& plane) {
  auto op =
      std::make_unique<PlaneOperation>(context, std::move(start), plane, std::string(tool.name()));
  op->finishWith(tool);
  return op;
}

PlaneToolOptions parsePlaneToolOptions(const json::JsonReader& options) {
  options.requireKnownKeys({"plane"}, "tool 'plane'", "option");
  const json::JsonReader plane = options["plane"];
  plane.requireKnownKeys({"point", "normal"}, "a plane", "field");
  const json::JsonReader normal = plane["normal"];
  if (normal.vec3().norm() < 1e-12) {
    normal.fail("a non-zero normal");
  }
  PlaneToolOptions out;
  out.plane = geometry::Plane::fromPointNormal(plane["point"].vec3(), normal.vec3());
  return out;
}

ViewPlaneToolOptions parseViewPlaneToolOptions(const json::JsonReader& options) {
  options.requireKnownKeys({"point"}, "tool 'view_plane'", "option");
  ViewPlaneToolOptions out;
  if (options.has("point")) {
    out.point = options["point"].vec3();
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

std::optional<Vec3> projectPixel(const view::Camera& camera, const Vec2& pixel,
                                 const geometry::Plane& plane) {
  const geometry::Ray ray = camera.rayThroughPixel(pixel);
  const std::optional<double> t = geometry::intersect(ray, plane);
  if (!t) {
    return std::nullopt;
  }
  return ray.at(*t);
}

Polyline3 projectOntoPlane(const view::Camera& camera, const std::vector<Vec2>& pixels,
                           const geometry::Plane& plane) {
  requireEyeOffPlane(camera, plane);
  Polyline3 out;
  out.reserve(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const std::optional<Vec3> p = projectPixel(camera, pixels[i], plane);
    if (!p) {
      throw InputError("stroke point " + std::to_string(i) +
                       ": its viewing ray does not meet the sketch plane (parallel to it, or the "
                       "plane is behind the camera)");
    }
    out.push_back(*p);
  }
  return out;
}

OptionsPtr PlaneTool::parseOptions(const json::JsonReader& options) const {
  return std::make_shared<const PlaneToolOptions>(parsePlaneToolOptions(options));
}

std::vector<ToolPreset> PlaneTool::presets(const ToolContext& context) const {
  const Vec3 c = sceneCentre(context);
  return {{"XY plane", planeJson(c, Vec3::UnitZ())},
          {"YZ plane", planeJson(c, Vec3::UnitX())},
          {"ZX plane", planeJson(c, Vec3::UnitY())}};
}

std::vector<Polyline3> PlaneTool::guides(const ToolContext& context,
                                         const ToolOptions& options) const {
  const geometry::Plane& plane = optionsAs<PlaneToolOptions>(options).plane;
  const geometry::BoundingBox box = context.scene.bounds();
  const double halfSize = box.empty() ? 1.0 : 0.6 * box.diagonal();
  return geometry::gridOnPlane(plane, box.empty() ? plane.point : box.center(), halfSize, 12);
}

document::Edit PlaneTool::apply(const ToolContext& context, const ToolRequest& request,
                                StageTimes& stages) const {
  const auto& options = optionsAs<PlaneToolOptions>(request.options);
  const auto start = Clock::now();
  Polyline3 points =
      projectOntoPlane(context.camera, request.stroke.distinctPositions(), options.plane);
  stages.emplace_back("project", msSince(start));
  return planarCurveEdit(std::move(points), context, request, name());
}

std::unique_ptr<StrokeOperation> PlaneTool::begin(const ToolContext& context,
                                                  StrokeStart start) const {
  const geometry::Plane plane = optionsAs<PlaneToolOptions>(*start.options).plane;
  return std::make_unique<PlaneOperation>(context, std::move(start), plane, std::string(name()));
}

OptionsPtr ViewPlaneTool::parseOptions(const json::JsonReader& options) const {
  return std::make_shared<const ViewPlaneToolOptions>(parseViewPlaneToolOptions(options));
}

document::Edit ViewPlaneTool::apply(const ToolContext& context, const ToolRequest& request,
                                    StageTimes& stages) const {
  const auto& options = optionsAs<ViewPlaneToolOptions>(request.options);
  const auto start = Clock::now();
  Polyline3 points = projectOntoPlane(context.camera, request.stroke.distinctPositions(),
                                      viewPlaneFor(context, options));
  stages.emplace_back("project", msSince(start));
  return planarCurveEdit(std::move(points), context, request, name());
}

std::unique_ptr<StrokeOperation> ViewPlaneTool::begin(const ToolContext& context,
                                                      StrokeStart start) const {
  const geometry::Plane plane =
      viewPlaneFor(context, optionsAs<ViewPlaneToolOptions>(*start.options));
  return std::make_unique<PlaneOperation>(context, std::move(start), plane, std::string(name()));
}

}  // namespace skein::tools::plane
