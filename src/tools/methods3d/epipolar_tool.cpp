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

const FirstStroke* pending(const document::Document& doc) {
  return doc.toolState.get<FirstStroke>(kEpipolarFirstKey);
}

std::string viewUnchanged() {
  return "epipolar: the view has not changed since the first stroke; expected the same curve drawn "
         "from another view (turn the camera first, or undo the first stroke)";
}

std::vector<Polyline3> documentCurves(const document::Document& doc) {
  std::vector<Polyline3> out;
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      out.push_back(c.points);
    }
  }
  return out;
}

}  // namespace

document::Edit twoViewEdit(const ToolContext& context, const ToolRequest& request,
                           const FirstStroke& first, std::string_view tool, const std::string& key,
                           const view::EpipolarOptions& epipolar, int samples,
                           const geometry::CurveFitOptions& fit) {
  const geometry::BSpline2 second = fitStroke(request.stroke, fit);
  const view::TwoViewCurve curve = view::reconstructTwoView(
      first.drawn.camera, first.fitted, context.camera, second, epipolar, samples);
  if (request.outcome != nullptr) {
    request.outcome->detail = reconstructionDetail("two-view curve", curve.stats);
  }
  document::Edit edit;
  edit.label = "epipolar curve";
  edit.additions.push_back(
      {request.layer, 0,
       reconstructedCurve(curve.curve, {first.drawn, drawnStroke(context, request)}, tool,
                          "epipolar")});
  edit.stateChanges.push_back({key, nullptr});
  return edit;
}

OptionsPtr EpipolarTool::parseOptions(const json::JsonReader& options) const {
  options.requireKnownKeys({}, "tool 'epipolar'", "option");
  return std::make_shared<const EpipolarToolOptions>();
}

std::optional<std::string> EpipolarTool::poll(const ToolContext& context) const {
  const FirstStroke* first = pending(context.document);
  if (first != nullptr && first->drawn.camera == context.camera) {
    return viewUnchanged();
  }
  return std::nullopt;
}

std::vector<Polyline3> EpipolarTool::guides(const ToolContext& context,
                                            const ToolOptions& /*options*/) const {
  const FirstStroke* first = pending(context.document);
  if (first == nullptr) {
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
  const FirstStroke* first = pending(context.document);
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
  const FirstStroke* first = pending(context.document);
  if (first == nullptr) {
    document::Edit edit =
        firstStrokeEdit(context, request, kEpipolarFirstKey, "epipolar first stroke", fit);
    stages.emplace_back(
        "fit", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                   .count());
    return edit;
  }
  if (first->drawn.camera == context.camera) {
    throw InputError(viewUnchanged());
  }
  document::Edit edit =
      twoViewEdit(context, request, *first, name(), kEpipolarFirstKey, epipolar, samples, fit);
  stages.emplace_back(
      "reconstruct",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  return edit;
}

std::unique_ptr<StrokeOperation> EpipolarTool::begin(const ToolContext& context,
                                                     StrokeStart start) const {
  const view::Camera camera = context.camera;
  const Vec3 depth = camera.target;
  auto onViewPlane = [camera, depth](const Vec2& px) -> std::optional<Vec3> {
    return pixelInWorld(camera, px, depth);
  };
  const FirstStroke* first = pending(context.document);
  if (first == nullptr) {
    return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, {},
                                   "epipolar: first stroke; turn the view and draw it again");
  }
  if (first->drawn.camera == camera) {
    return surfacePreviewOperation(*this, context, std::move(start), onViewPlane, {},
                                   viewUnchanged());
  }
  const geometry::Polyline2 firstPx = fittedPolyline(first->fitted);
  std::vector<PreviewCurve> fixed;
  for (Polyline3& line : guides(context, *start.options)) {
    fixed.push_back({std::move(line), PreviewRole::Guide});
  }
  std::string message = "epipolar: draw the first stroke's curve from this view";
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
