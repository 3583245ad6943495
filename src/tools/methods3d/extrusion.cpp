#include "skein/tools/methods3d/extrusion.h"

#include "skein/error.h"
#include "skein/geometry/bounding_box.h"
#include "skein/tools/gestures/auto_tool.h"
#include "skein/tools/methods3d/surface_preview.h"
#include "skein/view/stroke_projection.h"

#include <chrono>

namespace skein::tools::methods3d {

const document::Curve& generatorCurve(const ToolContext& context,
                                      const std::optional<document::Id>& curve,
                                      std::string_view tool) {
  const std::string who(tool);
  if (curve) {
    const document::Curve* c = context.document.findCurve(*curve);
    if (c == nullptr) {
      throw InputError(who +
                       ": curve: expected the id of a curve of the document to extrude; "
                       "found '" +
                       *curve + "', which names none");
    }
    return *c;
  }
  const auto* sel = context.document.toolState.get<gestures::Selection>(gestures::kSelectionKey);
  if (sel == nullptr) {
    throw InputError(who +
                     ": no curve to extrude: expected the option 'curve' (a curve id) or a "
                     "curve selected by a small lasso; found neither");
  }
  const document::Curve* c = context.document.findCurve(sel->curve);
  if (c == nullptr) {
    throw InputError(who + ": the selected curve '" + sel->curve + "' is not in the document");
  }
  return *c;
}

std::optional<geometry::ExtrudedSurface> extrusionSurface(const ToolContext& context,
                                                          const std::optional<document::Id>& curve,
                                                          const Vec3& direction,
                                                          std::string_view tool) {
  try {
    return geometry::ExtrudedSurface::fromCurve(generatorCurve(context, curve, tool).points,
                                                direction);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

std::optional<std::string> extrusionPoll(const ToolContext& context, std::string_view tool) {
  if (context.document.curveCount() == 0) {
    return std::string(tool) +
           ": no curve to extrude; draw a 3D curve first (and select it with a "
           "small lasso, or name it in the option 'curve')";
  }
  return std::nullopt;
}

namespace {

// How far the guides and the fill reach along the direction: half the generator's size.
Vec3 guideOffset(const geometry::ExtrudedSurface& surface) {
  geometry::BoundingBox box;
  for (const Vec3& p : surface.generator) {
    box.extend(p);
  }
  return 0.5 * std::max(box.diagonal(), 1e-6) * surface.direction;
}

}  // namespace

std::vector<Polyline3> extrusionGuides(const geometry::ExtrudedSurface& surface) {
  const Vec3 d = guideOffset(surface);
  std::vector<Polyline3> out;
  for (const double s : {-1.0, 1.0}) {
    Polyline3 copy;
    for (const Vec3& p : surface.generator) {
      copy.push_back(p + s * d);
    }
    out.push_back(std::move(copy));
  }
  const std::size_t n = surface.generator.size();
  const std::size_t step = std::max<std::size_t>(1, (n - 1) / 10);
  for (std::size_t i = 0; i < n; i += step) {
    out.push_back({surface.generator[i] - d, surface.generator[i] + d});
  }
  return out;
}

mesh::TriangleMesh extrusionFill(const geometry::ExtrudedSurface& surface) {
  const Vec3 d = guideOffset(surface);
  mesh::TriangleMesh out;
  for (const Vec3& p : surface.generator) {
    out.vertices.emplace_back(p - d);  // 2 i
    out.vertices.emplace_back(p + d);  // 2 i + 1
  }
  for (int i = 0; i + 1 < static_cast<int>(surface.generator.size()); ++i) {
    out.triangles.emplace_back(2 * i, 2 * i + 2, 2 * i + 3);
    out.triangles.emplace_back(2 * i, 2 * i + 3, 2 * i + 1);
  }
  return out;
}

document::Edit inkOnExtrusion(const ToolContext& context, const ToolRequest& request,
                              std::string_view tool, const document::Id& generator,
                              const geometry::ExtrudedSurface& surface,
                              const ink::InkOptions& options, const SnapOptions& snap,
                              StageTimes& stages) {
  const auto start = std::chrono::steady_clock::now();
  const ink::Projector project = [&context, &surface](const std::vector<Vec2>& pixels) {
    return view::projectStroke(context.camera, geometry::Polyline2(pixels.begin(), pixels.end()),
                               surface);
  };
  const Vec3& d = surface.direction;
  const std::string name = std::string(tool) + " " + generator + " along (" +
                           std::to_string(d.x()) + ", " + std::to_string(d.y()) + ", " +
                           std::to_string(d.z()) + ")";
  document::Edit edit = ink::inkStroke(context, request, tool, name, "extruded", project, options);
  // Pulled points go back onto the (curved) surface through their pixels.
  const view::Camera camera = context.camera;
  snapToCrossings(
      context, request, edit, surfaceCrossings(context.document, surface, generator, snap),
      [&camera, &surface](const Vec2& px) -> std::optional<Vec3> {
        const std::optional<geometry::SurfaceHit> hit =
            geometry::intersect(camera.rayThroughPixel(px), surface);
        return hit ? std::optional<Vec3>(hit->point) : std::nullopt;
      },
      snap);
  stages.emplace_back(
      "ink",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  return edit;
}

std::vector<Vec3> extrusionMarkers(const ToolContext& context,
                                   const std::optional<document::Id>& curve, const Vec3& direction,
                                   std::string_view tool, const SnapOptions& snap) {
  try {
    const document::Curve& c = generatorCurve(context, curve, tool);
    return crossingPoints(surfaceCrossings(
        context.document, geometry::ExtrudedSurface::fromCurve(c.points, direction), c.id, snap));
  } catch (const InputError&) {
    return {};
  }
}

std::unique_ptr<StrokeOperation> extrusionOperation(
    const Tool& tool, const ToolContext& context, StrokeStart start,
    const std::optional<geometry::ExtrudedSurface>& surface, std::string message,
    std::vector<Vec3> markers) {
  if (!surface) {
    return surfacePreviewOperation(
        tool, context, std::move(start), [](const Vec2& /*px*/) { return std::optional<Vec3>{}; },
        {}, std::move(message));
  }
  const view::Camera camera = context.camera;
  return surfacePreviewOperation(
      tool, context, std::move(start),
      [camera, s = *surface](const Vec2& px) -> std::optional<Vec3> {
        const std::optional<geometry::SurfaceHit> hit =
            geometry::intersect(camera.rayThroughPixel(px), s);
        if (!hit) {
          return std::nullopt;
        }
        return hit->point;
      },
      {}, std::move(message), std::move(markers));
}

std::optional<document::Id> parseCurveOption(const json::JsonReader& options) {
  if (!options.has("curve")) {
    return std::nullopt;
  }
  const json::JsonReader curve = options["curve"];
  const std::string id = curve.string();
  if (id.empty()) {
    curve.fail("a curve id (\"c3\")");
  }
  return id;
}

}  // namespace skein::tools::methods3d
