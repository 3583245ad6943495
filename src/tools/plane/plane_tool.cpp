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

// One inked stroke on the plane (see ink_service.h): fitted, refining the wet curve drawn along
// it on the same plane (compared as a plane; from another camera too, when both see it well), or
// a new curve.
document::Edit inkOnPlane(const ToolContext& context, const ToolRequest& request,
                          std::string_view tool, const geometry::Plane& plane,
                          const ink::InkOptions& options, StageTimes& stages) {
  const auto start = Clock::now();
  const ink::Projector project = [&context, &plane](const std::vector<Vec2>& pixels) {
    return projectOntoPlane(context.camera, pixels, plane);
  };
  document::Edit edit = ink::inkStroke(context, request, tool, plane, "planar", project, options);
  stages.emplace_back("ink", msSince(start));
  return edit;
}

geometry::Plane viewPlaneFor(const ToolContext& context, const ViewPlaneToolOptions& options) {
  return viewPlane(context.camera,
                   options.point.value_or(defaultPlanePoint(context.scene, context.camera)));
}

// The incremental preview of any tool that draws on a plane: each new sample is projected
// once, and the preview is the projected points so far; finish() is the tool's apply() on the
// whole stroke, so that it gives the very edit of a replay.
class PlaneOperation final : public StrokeOperation {
 public:
  PlaneOperation(const Tool& finisher, const ToolContext& context, StrokeStart start,
                 geometry::Plane plane)
      : StrokeOperation(context, std::move(start)), finisher_(finisher), plane_(std::move(plane)) {
    preview_.curves.push_back({{}, PreviewRole::Result});
  }

  document::Edit finish(StageTimes& stages) override {
    return finisher_.apply(context(), request(), stages);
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
        continue;
      }
      last_ = px;
      hasLast_ = true;
      if (const std::optional<Vec3> p = projectPixel(context().camera, px, plane_)) {
        out.push_back(*p);
      }
    }
  }

  const Tool& finisher_;
  geometry::Plane plane_;
  Vec2 last_ = Vec2::Zero();
  bool hasLast_ = false;
};

}  // namespace

std::unique_ptr<StrokeOperation> planePreviewOperation(const Tool& tool, const ToolContext& context,
                                                       StrokeStart start,
                                                       const geometry::Plane& plane) {
  return std::make_unique<PlaneOperation>(tool, context, std::move(start), plane);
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

std::vector<Vec3> PlaneTool::markers(const ToolContext& context, const ToolOptions& options) const {
  return methods3d::crossingPoints(methods3d::surfaceCrossings(
      context.document, optionsAs<PlaneToolOptions>(options).plane, snap));
}

document::Edit PlaneTool::apply(const ToolContext& context, const ToolRequest& request,
                                StageTimes& stages) const {
  const geometry::Plane& plane = optionsAs<PlaneToolOptions>(request.options).plane;
  document::Edit edit = inkOnPlane(context, request, name(), plane, ink, stages);
  // On a plane the pulled points stay on it: no reprojection.
  methods3d::snapToCrossings(context, request, edit,
                             methods3d::surfaceCrossings(context.document, plane, snap), {}, snap);
  return edit;
}

std::unique_ptr<StrokeOperation> PlaneTool::begin(const ToolContext& context,
                                                  StrokeStart start) const {
  const geometry::Plane plane = optionsAs<PlaneToolOptions>(*start.options).plane;
  return planePreviewOperation(*this, context, std::move(start), plane);
}

OptionsPtr ViewPlaneTool::parseOptions(const json::JsonReader& options) const {
  return std::make_shared<const ViewPlaneToolOptions>(parseViewPlaneToolOptions(options));
}

document::Edit ViewPlaneTool::apply(const ToolContext& context, const ToolRequest& request,
                                    StageTimes& stages) const {
  return inkOnPlane(context, request, name(),
                    viewPlaneFor(context, optionsAs<ViewPlaneToolOptions>(request.options)), ink,
                    stages);
}

std::unique_ptr<StrokeOperation> ViewPlaneTool::begin(const ToolContext& context,
                                                      StrokeStart start) const {
  const geometry::Plane plane =
      viewPlaneFor(context, optionsAs<ViewPlaneToolOptions>(*start.options));
  return planePreviewOperation(*this, context, std::move(start), plane);
}

}  // namespace skein::tools::plane
