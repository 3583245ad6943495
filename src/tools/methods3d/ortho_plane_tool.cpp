#include "skein/tools/methods3d/ortho_plane_tool.h"

#include "skein/error.h"
#include "skein/geometry/plane_grid.h"
#include "skein/tools/methods3d/surface_preview.h"
#include "skein/tools/plane/plane_tool.h"
#include "skein/view/sketchability.h"
#include "skein/view/stroke_projection.h"

#include <array>
#include <chrono>
#include <cstdio>

namespace skein::tools::methods3d {
namespace {

std::string vecText(const Vec3& v) {
  std::array<char, 96> buf{};
  std::snprintf(buf.data(), buf.size(), "(%.17g, %.17g, %.17g)", v.x(), v.y(), v.z());
  return buf.data();
}

// Where the guides' grid (and the fill) lies on the plane: about the scene's centre, 0.6 of its
// diagonal each way (a unit square about the plane's point in an empty scene).
struct GuideSquare {
  Vec3 centre;
  double halfSize = 1.0;
};

GuideSquare guideSquare(const ToolContext& context, const geometry::Plane& plane) {
  const geometry::BoundingBox box = context.scene.bounds();
  return box.empty() ? GuideSquare{plane.point, 1.0}
                     : GuideSquare{box.center(), 0.6 * box.diagonal()};
}

std::string sketchabilityText(double s) {
  std::array<char, 48> buf{};
  std::snprintf(buf.data(), buf.size(), "sketchability %.2f", s);
  return buf.data();
}

}  // namespace

OrthoPlaneOptions parseOrthoPlaneOptions(const json::JsonReader& options) {
  options.requireKnownKeys({"point", "axis"}, "tool 'ortho_plane'", "option");
  OrthoPlaneOptions out;
  if (options.has("point")) {
    out.point = options["point"].vec3();
  }
  const json::JsonReader axis = options["axis"];
  try {
    out.axis = geometry::axisFromName(axis.string());
  } catch (const InputError&) {
    axis.fail(R"txt("x", "y" or "z" (the plane's normal))txt");
  }
  return out;
}

geometry::Plane orthoPlaneOf(const ToolContext& context, const OrthoPlaneOptions& options) {
  return view::orthographicPlane(options.point.value_or(sceneCentreOrOrigin(context)),
                                 options.axis);
}

OptionsPtr OrthoPlaneTool::parseOptions(const json::JsonReader& options) const {
  return std::make_shared<const OrthoPlaneOptions>(parseOrthoPlaneOptions(options));
}

std::vector<ToolPreset> OrthoPlaneTool::presets(const ToolContext& /*context*/) const {
  // The point defaults to the scene centre, so the presets follow the scene.
  return {{"Ortho plane, normal x", {{"axis", "x"}}},
          {"Ortho plane, normal y", {{"axis", "y"}}},
          {"Ortho plane, normal z", {{"axis", "z"}}}};
}

std::vector<Polyline3> OrthoPlaneTool::guides(const ToolContext& context,
                                              const ToolOptions& options) const {
  const geometry::Plane plane = orthoPlaneOf(context, optionsAs<OrthoPlaneOptions>(options));
  const GuideSquare square = guideSquare(context, plane);
  return geometry::gridOnPlane(plane, square.centre, square.halfSize, 12);
}

mesh::TriangleMesh OrthoPlaneTool::surfaceFill(const ToolContext& context,
                                               const ToolOptions& options) const {
  const geometry::Plane plane = orthoPlaneOf(context, optionsAs<OrthoPlaneOptions>(options));
  const GuideSquare square = guideSquare(context, plane);
  const std::array<Vec3, 4> corners =
      geometry::squareOnPlane(plane, square.centre, square.halfSize);
  return {{corners.begin(), corners.end()}, {{0, 1, 2}, {0, 2, 3}}};
}

std::optional<double> OrthoPlaneTool::sketchability(const ToolContext& context,
                                                    const ToolOptions& options) const {
  try {
    return view::orthoPlaneSketchability(
        context.camera, orthoPlaneOf(context, optionsAs<OrthoPlaneOptions>(options)));
  } catch (const InputError&) {
    return std::nullopt;  // the eye at the plane's point
  }
}

std::vector<Vec3> OrthoPlaneTool::markers(const ToolContext& context,
                                          const ToolOptions& options) const {
  return crossingPoints(surfaceCrossings(
      context.document, orthoPlaneOf(context, optionsAs<OrthoPlaneOptions>(options)), snap));
}

document::Edit OrthoPlaneTool::apply(const ToolContext& context, const ToolRequest& request,
                                     StageTimes& stages) const {
  const auto start = std::chrono::steady_clock::now();
  const auto& options = optionsAs<OrthoPlaneOptions>(request.options);
  const geometry::Plane plane = orthoPlaneOf(context, options);
  const ink::Projector project = [&context, &plane](const std::vector<Vec2>& pixels) {
    return view::projectStroke(context.camera, geometry::Polyline2(pixels.begin(), pixels.end()),
                               plane);
  };
  const std::string surface =
      "ortho_plane " + geometry::axisName(options.axis) + " through " + vecText(plane.point);
  document::Edit edit = ink::inkStroke(context, request, name(), surface, "planar", project, ink);
  // On a plane the pulled points stay on it: no reprojection.
  snapToCrossings(context, request, edit, surfaceCrossings(context.document, plane, snap), {},
                  snap);
  stages.emplace_back(
      "ink",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  return edit;
}

std::unique_ptr<StrokeOperation> OrthoPlaneTool::begin(const ToolContext& context,
                                                       StrokeStart start) const {
  const geometry::Plane plane = orthoPlaneOf(context, optionsAs<OrthoPlaneOptions>(*start.options));
  const view::Camera camera = context.camera;
  std::string message;
  try {
    message = sketchabilityText(view::orthoPlaneSketchability(camera, plane));
  } catch (const InputError&) {
    message.clear();
  }
  return surfacePreviewOperation(
      *this, context, std::move(start),
      [camera, plane](const Vec2& px) { return plane::projectPixel(camera, px, plane); }, {},
      std::move(message), crossingPoints(surfaceCrossings(context.document, plane, snap)));
}

}  // namespace skein::tools::methods3d
