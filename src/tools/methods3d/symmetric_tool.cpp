#include "skein/tools/methods3d/symmetric_tool.h"

#include "skein/error.h"
#include "skein/geometry/plane_grid.h"
#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/methods3d/surface_preview.h"
#include "skein/view/sketchability.h"
#include "skein/view/symmetric_reconstruction.h"

#include <chrono>
#include <cstdio>

namespace skein::tools::methods3d {
namespace {

const FirstStroke* pending(const document::Document& doc) {
  return doc.toolState.get<FirstStroke>(kSymmetricFirstKey);
}

std::string viewChanged() {
  return "symmetric: the view changed since the first stroke; expected its mirror image drawn "
         "in the same view (undo the first stroke to start again in this view)";
}

}  // namespace

document::Edit symmetricPairEdit(const ToolContext& context, const ToolRequest& request,
                                 const FirstStroke& first, const geometry::Plane& plane,
                                 std::string_view tool, const std::string& key,
                                 const view::EpipolarOptions& epipolar, int samples,
                                 const geometry::CurveFitOptions& fit) {
  const geometry::BSpline2 second = fitStroke(request.stroke, fit);
  const view::SymmetricCurves pair =
      view::reconstructSymmetric(context.camera, first.fitted, second, plane, epipolar, samples);
  if (request.outcome != nullptr) {
    request.outcome->detail = reconstructionDetail("symmetric pair", pair.stats);
  }
  document::Edit edit;
  edit.label = "symmetric pair";
  edit.additions.push_back(
      {request.layer, 0, reconstructedCurve(pair.curve, {first.drawn}, tool, "symmetric")});
  edit.additions.push_back(
      {request.layer, 0,
       reconstructedCurve(pair.mirror, {drawnStroke(context, request)}, tool, "symmetric")});
  edit.stateChanges.push_back({key, nullptr});
  return edit;
}

SymmetricOptions parseSymmetricOptions(const json::JsonReader& options) {
  options.requireKnownKeys({"plane"}, "tool 'symmetric'", "option");
  SymmetricOptions out;
  if (!options.has("plane")) {
    return out;
  }
  const json::JsonReader plane = options["plane"];
  plane.requireKnownKeys({"point", "normal"}, "a plane", "field");
  const json::JsonReader normal = plane["normal"];
  if (!(normal.vec3().norm() > 1e-12)) {
    normal.fail("a non-zero normal");
  }
  out.plane = geometry::Plane::fromPointNormal(plane["point"].vec3(), normal.vec3());
  return out;
}

OptionsPtr SymmetricTool::parseOptions(const json::JsonReader& options) const {
  return std::make_shared<const SymmetricOptions>(parseSymmetricOptions(options));
}

std::vector<ToolPreset> SymmetricTool::presets(const ToolContext& /*context*/) const {
  return {{"Symmetric pair (x = 0)", nlohmann::json::object()}};
}

std::optional<std::string> SymmetricTool::poll(const ToolContext& context) const {
  const FirstStroke* first = pending(context.document);
  if (first != nullptr && !(first->drawn.camera == context.camera)) {
    return viewChanged();
  }
  return std::nullopt;
}

std::vector<Polyline3> SymmetricTool::guides(const ToolContext& context,
                                             const ToolOptions& options) const {
  const geometry::Plane& plane = optionsAs<SymmetricOptions>(options).plane;
  const geometry::BoundingBox box = context.scene.bounds();
  const double halfSize = box.empty() ? 1.0 : 0.6 * box.diagonal();
  std::vector<Polyline3> out = geometry::gridOnPlane(plane, plane.point, halfSize, 4);
  if (const FirstStroke* first = pending(context.document)) {
    const geometry::Polyline2 px = fittedPolyline(first->fitted);
    out.push_back(
        pixelsInWorld(first->drawn.camera, {px.begin(), px.end()}, first->drawn.camera.target));
  }
  return out;
}

std::optional<double> SymmetricTool::sketchability(const ToolContext& context,
                                                   const ToolOptions& options) const {
  const FirstStroke* first = pending(context.document);
  if (first == nullptr) {
    return std::nullopt;  // no first stroke: no stroke surface to judge yet
  }
  try {
    return view::symmetricSketchability(context.camera, first->drawn.camera,
                                        fittedPolyline(first->fitted),
                                        optionsAs<SymmetricOptions>(options).plane);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

document::Edit SymmetricTool::apply(const ToolContext& context, const ToolRequest& request,
                                    StageTimes& stages) const {
  const auto start = std::chrono::steady_clock::now();
  const geometry::Plane& plane = optionsAs<SymmetricOptions>(request.options).plane;
  const FirstStroke* first = pending(context.document);
  if (first == nullptr) {
    // Fails now, not at the second stroke, when the view looks along the plane normal.
    const std::vector<Vec2> px = request.stroke.distinctPositions();
    view::recedingLines(context.camera, geometry::Polyline2(px.begin(), px.end()), plane);
    document::Edit edit =
        firstStrokeEdit(context, request, kSymmetricFirstKey, "symmetric first stroke", fit);
    stages.emplace_back(
        "fit", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                   .count());
    return edit;
  }
  if (!(first->drawn.camera == context.camera)) {
    throw InputError(viewChanged());
  }
  document::Edit edit = symmetricPairEdit(context, request, *first, plane, name(),
                                          kSymmetricFirstKey, epipolar, samples, fit);
  stages.emplace_back(
      "reconstruct",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  return edit;
}

std::unique_ptr<StrokeOperation> SymmetricTool::begin(const ToolContext& context,
                                                      StrokeStart start) const {
  const view::Camera camera = context.camera;
  const geometry::Plane& plane = optionsAs<SymmetricOptions>(*start.options).plane;
  const Vec3 depth = camera.target;
  auto onViewPlane = [camera, depth](const Vec2& px) -> std::optional<Vec3> {
    return pixelInWorld(camera, px, depth);
  };
  const FirstStroke* first = pending(context.document);
  if (first == nullptr) {
    return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, {},
                                   "symmetric: first stroke; draw its mirror image next");
  }
  if (!(first->drawn.camera == camera)) {
    return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, {},
                                   viewChanged());
  }
  const geometry::Polyline2 firstPx = fittedPolyline(first->fitted);
  std::vector<PreviewCurve> fixed;
  fixed.push_back(
      {pixelsInWorld(camera, {firstPx.begin(), firstPx.end()}, depth), PreviewRole::Construction});
  std::string message = "symmetric: draw the mirror image of the first stroke";
  try {
    for (Polyline3& line : recedingLinesInWorld(camera, *first, plane)) {
      fixed.push_back({std::move(line), PreviewRole::Guide});
    }
    std::array<char, 48> buf{};
    std::snprintf(buf.data(), buf.size(), "; sketchability %.2f",
                  view::symmetricSketchability(camera, camera, firstPx, plane));
    message += buf.data();
  } catch (const InputError& e) {
    message = e.what();
  }
  return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, std::move(fixed),
                                 std::move(message));
}

}  // namespace skein::tools::methods3d
