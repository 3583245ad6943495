#include "skein/tools/ink/ink_tool.h"

#include "skein/error.h"
#include "skein/tools/plane/plane_tool.h"

#include <chrono>

namespace skein::tools::ink {
namespace {

geometry::Plane inkPlane(const ToolContext& context, const InkToolOptions& options) {
  return plane::viewPlane(context.camera, options.point.value_or(plane::defaultPlanePoint(
                                              context.scene, context.camera)));
}

}  // namespace

OptionsPtr InkTool::parseOptions(const json::JsonReader& options) const {
  auto out = std::make_shared<InkToolOptions>();
  if (options.has("point")) {
    out->point = options["point"].vec3();
  }
  return out;
}

document::Edit InkTool::apply(const ToolContext& context, const ToolRequest& request,
                              StageTimes& stages) const {
  const auto start = std::chrono::steady_clock::now();
  const geometry::Plane plane = inkPlane(context, optionsAs<InkToolOptions>(request.options));
  const Projector project = [&context, &plane](const std::vector<Vec2>& pixels) {
    return plane::projectOntoPlane(context.camera, pixels, plane);
  };
  // The surface is the view plane itself, compared as a plane: a roll of the camera (the paper
  // turned) keeps the view direction and so the plane, and a stroke after it refines the wet
  // curve; another view direction is another plane.
  document::Edit edit = inkStroke(context, request, name(), plane, "planar", project, ink);
  stages.emplace_back(
      "ink",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  return edit;
}

Preview InkTool::preview(const ToolContext& context, const ToolRequest& request) const {
  Preview p;
  const geometry::Plane plane = inkPlane(context, optionsAs<InkToolOptions>(request.options));
  PreviewCurve raw;
  for (const Vec2& px : request.stroke.distinctPositions()) {
    if (const std::optional<Vec3> q = plane::projectPixel(context.camera, px, plane)) {
      raw.points.push_back(*q);
    }
  }
  p.curves.push_back(std::move(raw));
  return p;
}

std::unique_ptr<StrokeOperation> InkTool::begin(const ToolContext& context,
                                                StrokeStart start) const {
  return beginInkStroke(*this, context, std::move(start));
}

std::unique_ptr<StrokeOperation> beginInkStroke(const Tool& finisher, const ToolContext& context,
                                                StrokeStart start) {
  const geometry::Plane plane = inkPlane(context, optionsAs<InkToolOptions>(*start.options));
  return plane::planePreviewOperation(finisher, context, std::move(start), plane);
}

std::vector<CommandSpec> InkTool::commands() const {
  return {{"ink_dry", {}, "dry the wet curve now (the tap gesture)"}};
}

document::Edit InkTool::command(const ToolContext& context, const std::string& /*name*/,
                                const json::JsonReader& /*args*/) const {
  return dryWetCurve(context.document);
}

}  // namespace skein::tools::ink
