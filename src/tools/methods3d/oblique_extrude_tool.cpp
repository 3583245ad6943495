#include "skein/tools/methods3d/oblique_extrude_tool.h"

#include "skein/error.h"
#include "skein/tools/methods3d/extrusion.h"
#include "skein/view/sketchability.h"

#include <cstdio>

namespace skein::tools::methods3d {

ObliqueExtrudeOptions parseObliqueExtrudeOptions(const json::JsonReader& options) {
  options.requireKnownKeys({"curve", "direction"}, "tool 'oblique_extrude'", "option");
  ObliqueExtrudeOptions out;
  out.curve = parseCurveOption(options);
  const json::JsonReader direction = options["direction"];
  const Vec3 d = direction.vec3();
  if (!(d.norm() > 1e-12)) {
    direction.fail("a non-zero extrusion direction");
  }
  out.direction = d.normalized();
  return out;
}

OptionsPtr ObliqueExtrudeTool::parseOptions(const json::JsonReader& options) const {
  return std::make_shared<const ObliqueExtrudeOptions>(parseObliqueExtrudeOptions(options));
}

std::vector<ToolPreset> ObliqueExtrudeTool::presets(const ToolContext& /*context*/) const {
  return {};  // the direction comes from a flick (the axis widget), not from a fixed list
}

std::optional<std::string> ObliqueExtrudeTool::poll(const ToolContext& context) const {
  return extrusionPoll(context, name());
}

std::vector<Polyline3> ObliqueExtrudeTool::guides(const ToolContext& context,
                                                  const ToolOptions& options) const {
  const auto& o = optionsAs<ObliqueExtrudeOptions>(options);
  const auto surface = extrusionSurface(context, o.curve, o.direction, name());
  return surface ? extrusionGuides(*surface) : std::vector<Polyline3>{};
}

mesh::TriangleMesh ObliqueExtrudeTool::surfaceFill(const ToolContext& context,
                                                   const ToolOptions& options) const {
  const auto& o = optionsAs<ObliqueExtrudeOptions>(options);
  const auto surface = extrusionSurface(context, o.curve, o.direction, name());
  return surface ? extrusionFill(*surface) : mesh::TriangleMesh{};
}

std::optional<double> ObliqueExtrudeTool::sketchability(const ToolContext& context,
                                                        const ToolOptions& options) const {
  const auto& o = optionsAs<ObliqueExtrudeOptions>(options);
  try {
    const document::Curve& c = generatorCurve(context, o.curve, name());
    return view::obliqueExtrudeSketchability(context.camera, c.points, o.direction);
  } catch (const InputError&) {
    return std::nullopt;  // no such curve, or one without extent across the direction
  }
}

std::vector<Vec3> ObliqueExtrudeTool::markers(const ToolContext& context,
                                              const ToolOptions& options) const {
  const auto& o = optionsAs<ObliqueExtrudeOptions>(options);
  return extrusionMarkers(context, o.curve, o.direction, name(), snap);
}

document::Edit ObliqueExtrudeTool::apply(const ToolContext& context, const ToolRequest& request,
                                         StageTimes& stages) const {
  const auto& o = optionsAs<ObliqueExtrudeOptions>(request.options);
  const document::Curve& c = generatorCurve(context, o.curve, name());
  const geometry::ExtrudedSurface surface =
      geometry::ExtrudedSurface::fromCurve(c.points, o.direction);
  return inkOnExtrusion(context, request, name(), c.id, surface, ink, snap, stages);
}

std::unique_ptr<StrokeOperation> ObliqueExtrudeTool::begin(const ToolContext& context,
                                                           StrokeStart start) const {
  const auto& o = optionsAs<ObliqueExtrudeOptions>(*start.options);
  std::optional<geometry::ExtrudedSurface> surface;
  std::string message;
  try {
    const document::Curve& c = generatorCurve(context, o.curve, name());
    surface = geometry::ExtrudedSurface::fromCurve(c.points, o.direction);
    std::array<char, 48> buf{};
    std::snprintf(buf.data(), buf.size(), "sketchability %.2f",
                  view::obliqueExtrudeSketchability(context.camera, c.points, o.direction));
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
