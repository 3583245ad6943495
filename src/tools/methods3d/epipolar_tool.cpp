#include "skein/tools/methods3d/epipolar_tool.h"

#include "skein/error.h"
#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/methods3d/surface_preview.h"
#include "skein/view/sketchability.h"
#include "skein/view/two_view_reconstruction.h"

#include <chrono>
#include <cstdio>

namespace skein::tools::methods3d {
namespace {

const FirstStroke* epipolarFirst(const document::Document& doc) {
  return doc.toolState.get<FirstStroke>(kEpipolarFirstKey);
}

std::string viewUnchanged() {
  return "epipolar: the view has not changed since the first stroke; expected the same curve drawn "
         "from another view (turn the camera first, or undo the first stroke)";
}

// The model's curves (not the 2D curves being inked).
std::vector<Polyline3> documentCurves(const document::Document& doc) {
  std::vector<Polyline3> out;
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      if (!isTwoCurveInk(c)) {
        out.push_back(c.points);
      }
    }
  }
  return out;
}

TwoCurveMethod toolMethod(const EpipolarTool& tool) {
  return twoViewMethod(std::string(tool.name()), kEpipolarFirstKey, tool.name(), tool.epipolar,
                       tool.samples);
}

}  // namespace

document::Curve twoViewCurve(const FirstStroke& first, const FirstStroke& second,
                             std::string_view tool, const view::EpipolarOptions& epipolar,
                             int samples, StrokeOutcome* outcome) {
  const view::TwoViewCurve curve = view::reconstructTwoView(
      first.drawn.camera, first.fitted, second.drawn.camera, second.fitted, epipolar, samples);
  if (outcome != nullptr) {
    outcome->detail = reconstructionDetail("two-view curve", curve.stats);
  }
  std::vector<document::DrawnStroke> strokes = strokesOf(first);
  for (document::DrawnStroke& s : strokesOf(second)) {
    strokes.push_back(std::move(s));
  }
  return reconstructedCurve(curve.curve, std::move(strokes), tool, "epipolar");
}

TwoCurveMethod twoViewMethod(const std::string& inkTool, const std::string& key,
                             std::string_view tool, const view::EpipolarOptions& epipolar,
                             int samples) {
  TwoCurveMethod m;
  m.inkTool = inkTool;
  m.key = key;
  m.what = "epipolar";
  m.refuseSecond = [](const view::Camera& firstCamera,
                      const view::Camera& camera) -> std::optional<std::string> {
    if (firstCamera == camera) {
      return viewUnchanged();
    }
    return std::nullopt;
  };
  const std::string curveTool(tool);
  m.build = [curveTool, epipolar, samples](const FirstStroke& first, const FirstStroke& second,
                                           StrokeOutcome* outcome) {
    return std::vector<document::Curve>{
        twoViewCurve(first, second, curveTool, epipolar, samples, outcome)};
  };
  return m;
}

OptionsPtr EpipolarTool::parseOptions(const json::JsonReader& options) const {
  options.requireKnownKeys({}, "tool 'epipolar'", "option");
  return std::make_shared<const EpipolarToolOptions>();
}

std::optional<std::string> EpipolarTool::poll(const ToolContext& context) const {
  const FirstStroke* first = epipolarFirst(context.document);
  if (first != nullptr && first->drawn.camera == context.camera) {
    return viewUnchanged();
  }
  return std::nullopt;
}

std::vector<Polyline3> EpipolarTool::guides(const ToolContext& context,
                                            const ToolOptions& /*options*/) const {
  const std::optional<FirstStroke> first = firstCurve(context.document, toolMethod(*this));
  if (!first) {
    return {};
  }
  try {
    return epipolarLinesInWorld(context.camera, *first);
  } catch (const InputError&) {
    return {};  // the same view (or a ray through the eye): no lines to show
  }
}

std::optional<double> EpipolarTool::sketchability(const ToolContext& context,
                                                  const ToolOptions& /*options*/) const {
  const FirstStroke* first = epipolarFirst(context.document);
  if (first == nullptr) {
    return std::nullopt;  // no first stroke: no stroke surface to judge yet
  }
  try {
    return view::twoViewSketchability(context.camera, first->drawn.camera,
                                      fittedPolyline(first->fitted));
  } catch (const InputError&) {
    return std::nullopt;
  }
}

document::Edit EpipolarTool::apply(const ToolContext& context, const ToolRequest& request,
                                   StageTimes& stages) const {
  const auto start = std::chrono::steady_clock::now();
  if (request.stroke.distinctPositions().size() < 2) {
    return dryTwoCurveInk(context.document, toolMethod(*this));  // a click: the tap dries it
  }
  document::Edit edit = twoCurveStroke(context, request, toolMethod(*this), ink);
  stages.emplace_back(
      "ink",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  return edit;
}

std::vector<CommandSpec> EpipolarTool::commands() const {
  return {{"epipolar_dry", {}, "dry the wet curve of the pair now (the tap gesture)"}};
}

document::Edit EpipolarTool::command(const ToolContext& context, const std::string& /*name*/,
                                     const json::JsonReader& /*args*/) const {
  return dryTwoCurveInk(context.document, toolMethod(*this));
}

std::unique_ptr<StrokeOperation> EpipolarTool::begin(const ToolContext& context,
                                                     StrokeStart start) const {
  const view::Camera camera = context.camera;
  const Vec3 depth = camera.target;
  auto onViewPlane = [camera, depth](const Vec2& px) -> std::optional<Vec3> {
    return pixelInWorld(camera, px, depth);
  };
  const std::optional<FirstStroke> first = firstCurve(context.document, toolMethod(*this));
  if (!first) {
    return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, {},
                                   "epipolar: first curve; turn the view and draw it again");
  }
  if (first->drawn.camera == camera) {
    return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, {},
                                   epipolarFirst(context.document) != nullptr
                                       ? viewUnchanged()
                                       : "epipolar: first curve; refine it, or turn the "
                                         "view and draw it again");
  }
  const geometry::Polyline2 firstPx = fittedPolyline(first->fitted);
  std::vector<PreviewCurve> fixed;
  for (Polyline3& line : guides(context, *start.options)) {
    fixed.push_back({std::move(line), PreviewRole::Guide});
  }
  std::string message = "epipolar: draw the first curve from this view";
  try {
    for (const geometry::CurveCrossing& c : view::strokeSurfaceCrossings(
             first->drawn.camera, firstPx, documentCurves(context.document))) {
      fixed.push_back({{c.point}, PreviewRole::Construction});
    }
    std::array<char, 48> buf{};
    std::snprintf(buf.data(), buf.size(), "; sketchability %.2f",
                  view::twoViewSketchability(camera, first->drawn.camera, firstPx));
    message += buf.data();
  } catch (const InputError& e) {
    message = e.what();
  }
  return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, std::move(fixed),
                                 std::move(message));
}

}  // namespace skein::tools::methods3d
