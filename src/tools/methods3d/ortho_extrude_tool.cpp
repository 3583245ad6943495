#include "skein/tools/methods3d/ortho_extrude_tool.h"

#include "skein/error.h"
#include "skein/tools/gestures/auto_tool.h"
#include "skein/tools/methods3d/extrusion.h"
#include "skein/view/sketchability.h"

#include <cstdio>

namespace skein::tools::methods3d {
namespace {

// The curve the presets extrude: the selected one, else the newest of the topmost layer with
// curves; nullptr when the document has none.
const document::Curve* presetCurve(const document::Document& doc) {
  if (const auto* sel = doc.toolState.get<gestures::Selection>(gestures::kSelectionKey)) {
    if (const document::Curve* c = doc.findCurve(sel->curve)) {
      return c;
    }
  }
  for (auto layer = doc.layers.rbegin(); layer != doc.layers.rend(); ++layer) {
    if (!layer->curves.empty()) {
      return &layer->curves.back();
    }
  }
  return nullptr;
}

}  // namespace

OrthoExtrudeOptions parseOrthoExtrudeOptions(const json::JsonReader& options) {
  options.requireKnownKeys({"curve", "axis"}, "tool 'ortho_extrude'", "option");
  OrthoExtrudeOptions out;
  out.curve = parseCurveOption(options);
  const json::JsonReader axis = options["axis"];
  try {
    out.axis = geometry::axisFromName(axis.string());
  } catch (const InputError&) {
    axis.fail(R"txt("x", "y" or "z" (the extrusion direction))txt");
  }
  return out;
}

OptionsPtr OrthoExtrudeTool::parseOptions(const json::JsonReader& options) const {
  return std::make_shared<const OrthoExtrudeOptions>(parseOrthoExtrudeOptions(options));
}

std::vector<ToolPreset> OrthoExtrudeTool::presets(const ToolContext& context) const {
  const document::Curve* c = presetCurve(context.document);
  if (c == nullptr) {
    return {};
  }
  std::vector<ToolPreset> out;
  for (const char* axis : {"x", "y", "z"}) {
    out.push_back({"Extrude " + c->id + " along " + axis, {{"curve", c->id}, {"axis", axis}}});
  }
  return out;
}

std::optional<std::string> OrthoExtrudeTool::poll(const ToolContext& context) const {
  return extrusionPoll(context, name());
}

std::vector<Polyline3> OrthoExtrudeTool::guides(const ToolContext& context,
                                                const ToolOptions& options) const {
  const auto& o = optionsAs<OrthoExtrudeOptions>(options);
  const auto surface = extrusionSurface(context, o.curve, geometry::axisVector(o.axis), name());
  return surface ? extrusionGuides(*surface) : std::vector<Polyline3>{};
}

mesh::TriangleMesh OrthoExtrudeTool::surfaceFill(const ToolContext& context,
                                                 const ToolOptions& options) const {
  const auto& o = optionsAs<OrthoExtrudeOptions>(options);
  const auto surface = extrusionSurface(context, o.curve, geometry::axisVector(o.axis), name());
  return surface ? extrusionFill(*surface) : mesh::TriangleMesh{};
}

std::optional<double> OrthoExtrudeTool::sketchability(const ToolContext& context,
                                                      const ToolOptions& options) const {
  const auto& o = optionsAs<OrthoExtrudeOptions>(options);
  try {
    const document::Curve& c = generatorCurve(context, o.curve, name());
    return view::orthoExtrudeSketchability(context.camera, c.points, o.axis);
  } catch (const InputError&) {
    return std::nullopt;  // no such curve, or one without extent across the direction
  }
}

std::vector<Vec3> OrthoExtrudeTool::markers(const ToolContext& context,
                                            const ToolOptions& options) const {
  const auto& o = optionsAs<OrthoExtrudeOptions>(options);
  return extrusionMarkers(context, o.curve, geometry::axisVector(o.axis), name(), snap);
}

document::Edit OrthoExtrudeTool::apply(const ToolContext& context, const ToolRequest& request,
                                       StageTimes& stages) const {
  const auto& o = optionsAs<OrthoExtrudeOptions>(request.options);
  const document::Curve& c = generatorCurve(context, o.curve, name());
  const geometry::ExtrudedSurface surface =
      geometry::ExtrudedSurface::fromCurve(c.points, geometry::axisVector(o.axis));
  return inkOnExtrusion(context, request, name(), c.id, surface, ink, snap, stages);
}

std::unique_ptr<StrokeOperation> OrthoExtrudeTool::begin(const ToolContext& context,
                                                         StrokeStart start) const {
  const auto& o = optionsAs<OrthoExtrudeOptions>(*start.options);
  std::optional<geometry::ExtrudedSurface> surface;
  std::string message;
  try {
    const document::Curve& c = generatorCurve(context, o.curve, name());
    surface = geometry::ExtrudedSurface::fromCurve(c.points, geometry::axisVector(o.axis));
    std::array<char, 48> buf{};
    std::snprintf(buf.data(), buf.size(), "sketchability %.2f",
                  view::orthoExtrudeSketchability(context.camera, c.points, o.axis));
    message = buf.data();
  } catch (const InputError& e) {
    message = e.what();
  }
  std::vector<Vec3> marks;
  if (surface) {
    marks = extrusionMarkers(context, o.curve, surface->direction, name(), snap);
  }
  return extrusionOperation(*this, context, std::move(start), surface, std::move(message),
                            std::move(marks));
}

}  // namespace skein::tools::methods3d
