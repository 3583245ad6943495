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

const FirstStroke* symmetricFirst(const document::Document& doc) {
  return doc.toolState.get<FirstStroke>(kSymmetricFirstKey);
}

// The tool's method about `plane` (the parts that need no plane: any).
TwoCurveMethod toolMethod(const SymmetricTool& tool, const geometry::Plane& plane) {
  return symmetricMethod(plane, std::string(tool.name()), kSymmetricFirstKey, tool.name(),
                         tool.epipolar, tool.samples);
}

std::string viewChanged() {
  return "symmetric: the view changed since the first stroke; expected its mirror image drawn "
         "in the same view (undo the first stroke to start again in this view)";
}

}  // namespace

std::vector<document::Curve> symmetricPairCurves(const FirstStroke& first,
                                                 const FirstStroke& second,
                                                 const geometry::Plane& plane,
                                                 std::string_view tool,
                                                 const view::EpipolarOptions& epipolar, int samples,
                                                 StrokeOutcome* outcome) {
  const view::SymmetricCurves pair = view::reconstructSymmetric(
      first.drawn.camera, first.fitted, second.fitted, plane, epipolar, samples);
  if (outcome != nullptr) {
    outcome->detail = reconstructionDetail("symmetric pair", pair.stats);
  }
  return {reconstructedCurve(pair.curve, strokesOf(first), tool, "symmetric"),
          reconstructedCurve(pair.mirror, strokesOf(second), tool, "symmetric")};
}

TwoCurveMethod symmetricMethod(const geometry::Plane& plane, const std::string& inkTool,
                               const std::string& key, std::string_view tool,
                               const view::EpipolarOptions& epipolar, int samples) {
  TwoCurveMethod m;
  m.inkTool = inkTool;
  m.key = key;
  m.what = "symmetric";
  m.refuseSecond = [](const view::Camera& firstCamera,
                      const view::Camera& camera) -> std::optional<std::string> {
    if (!(firstCamera == camera)) {
      return viewChanged();
    }
    return std::nullopt;
  };
  const std::string curveTool(tool);
  m.build = [plane, curveTool, epipolar, samples](
                const FirstStroke& first, const FirstStroke& second, StrokeOutcome* outcome) {
    return symmetricPairCurves(first, second, plane, curveTool, epipolar, samples, outcome);
  };
  return m;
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
  // A stroke in another view would end a first curve being inked and be its mirror: refused too.
  const std::optional<FirstStroke> first =
      firstCurve(context.document, toolMethod(*this, geometry::Plane{}));
  if (first && !(first->drawn.camera == context.camera)) {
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
  if (const std::optional<FirstStroke> first =
          firstCurve(context.document, toolMethod(*this, plane))) {
    const geometry::Polyline2 px = fittedPolyline(first->fitted);
    out.push_back(
        pixelsInWorld(first->drawn.camera, {px.begin(), px.end()}, first->drawn.camera.target));
  }
  return out;
}

std::optional<double> SymmetricTool::sketchability(const ToolContext& context,
                                                   const ToolOptions& options) const {
  const FirstStroke* first = symmetricFirst(context.document);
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
  if (request.stroke.distinctPositions().size() < 2) {
    // A click: the tap dries the wet curve.
    return dryTwoCurveInk(context.document,
                          toolMethod(*this, optionsAs<SymmetricOptions>(request.options).plane));
  }
  const geometry::Plane& plane = optionsAs<SymmetricOptions>(request.options).plane;
  if (symmetricFirst(context.document) == nullptr) {
    // Fails now, not at the mirror, when the view looks along the plane normal.
    const std::vector<Vec2> px = request.stroke.distinctPositions();
    view::recedingLines(context.camera, geometry::Polyline2(px.begin(), px.end()), plane);
  }
  document::Edit edit = twoCurveStroke(context, request, toolMethod(*this, plane), ink);
  stages.emplace_back(
      "ink",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  return edit;
}

std::vector<CommandSpec> SymmetricTool::commands() const {
  return {{"symmetric_dry", {}, "dry the wet curve of the pair now (the tap gesture)"}};
}

document::Edit SymmetricTool::command(const ToolContext& context, const std::string& /*name*/,
                                      const json::JsonReader& /*args*/) const {
  return dryTwoCurveInk(context.document, toolMethod(*this, geometry::Plane{}));
}

std::unique_ptr<StrokeOperation> SymmetricTool::begin(const ToolContext& context,
                                                      StrokeStart start) const {
  const view::Camera camera = context.camera;
  const geometry::Plane& plane = optionsAs<SymmetricOptions>(*start.options).plane;
  const Vec3 depth = camera.target;
  auto onViewPlane = [camera, depth](const Vec2& px) -> std::optional<Vec3> {
    return pixelInWorld(camera, px, depth);
  };
  const std::optional<FirstStroke> first = firstCurve(context.document, toolMethod(*this, plane));
  if (!first) {
    return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, {},
                                   "symmetric: first curve; draw its mirror image next");
  }
  if (!(first->drawn.camera == camera)) {
    return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, {},
                                   viewChanged());
  }
  const geometry::Polyline2 firstPx = fittedPolyline(first->fitted);
  std::vector<PreviewCurve> fixed;
  fixed.push_back(
      {pixelsInWorld(camera, {firstPx.begin(), firstPx.end()}, depth), PreviewRole::Construction});
  std::string message = symmetricFirst(context.document) != nullptr
                            ? "symmetric: draw the mirror image of the first curve"
                            : "symmetric: refine the first curve, or draw its mirror image";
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
