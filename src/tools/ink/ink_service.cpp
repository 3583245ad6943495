#include "skein/tools/ink/ink_service.h"

#include "skein/error.h"
#include "skein/geometry/bounding_box.h"
#include "skein/tools/ink/wet_curve.h"

namespace skein::tools::ink {
namespace {

geometry::Polyline2 pixelsOf(const std::vector<Vec2>& pixels) {
  return {pixels.begin(), pixels.end()};
}

std::vector<Vec2> polylineOf(const geometry::BSpline2& spline, double tolerance) {
  const geometry::Polyline2 p = spline.polyline(tolerance);
  return {p.begin(), p.end()};
}

// A world-space cubic B-spline through the curve's points, within `relative` of its size.
geometry::BSpline3 worldSpline(const Polyline3& points, double relative) {
  geometry::BoundingBox box;
  for (const Vec3& p : points) {
    box.extend(p);
  }
  geometry::CurveFitOptions fit;
  const double size = std::max(box.diagonal(), 1e-9);
  fit.tolerance = relative * size;
  fit.errorWindow = 0.02 * size;
  fit.cornerWindow = 0.01 * size;
  fit.duplicateDistance = 1e-9 * size;
  geometry::PolylineN<3> samples(points.begin(), points.end());
  return geometry::fitCurve<3>(samples, fit).curve;
}

// The curve (with its world B-spline) through points already projected by the tool.
document::Curve curveThrough(Polyline3 points, const InkOptions& options) {
  document::Curve c;
  c.points = std::move(points);
  c.data.set(
      kSplineKey,
      document::makeData(kSplineKey, WorldSpline{worldSpline(c.points, options.splineTolerance)}));
  return c;
}

// The wet curve of the document, when it is the one a stroke of (tool, surface, camera) at
// `atMs` would refine.
const WetCurve* refinable(const ToolContext& context, const std::string& layer,
                          std::string_view tool, const std::string& surface,
                          const InkOptions& options) {
  const auto* wet = context.document.toolState.get<WetCurve>(kWetCurveKey);
  if (wet == nullptr || wet->tool != tool || wet->surface != surface ||
      !(wet->camera == context.camera)) {
    return nullptr;
  }
  const document::Layer* on = context.document.layerOf(wet->curve);
  if (on == nullptr || on->name != layer) {
    return nullptr;
  }
  if (!context.atMs || *context.atMs > dryAtMs(wet->spans, options.drying)) {
    return nullptr;  // dried before this stroke began (an untimed stroke comes long after)
  }
  return wet;
}

// The wet curve made dry: the same curve without its faint stroke curves.
document::Curve driedCurve(const document::Curve& wet) {
  document::Curve c = wet;
  c.data.set(kStrokeCurvesKey, nullptr);
  return c;
}

}  // namespace

document::Edit dryWetCurve(const document::Document& doc) {
  document::Edit edit;
  const auto* wet = doc.toolState.get<WetCurve>(kWetCurveKey);
  if (wet == nullptr) {
    return edit;
  }
  edit.label = "dry ink";
  if (const document::Curve* c = doc.findCurve(wet->curve)) {
    edit.replacements.emplace_back(driedCurve(*c));
  }
  edit.stateChanges.push_back({kWetCurveKey, nullptr});
  return edit;
}

double wetCurveWetness(const document::Document& doc, std::optional<double> nowMs,
                       const InkOptions& options) {
  const auto* wet = doc.toolState.get<WetCurve>(kWetCurveKey);
  return wet == nullptr ? 0.0 : wetness(wet->spans, nowMs, options.drying);
}

std::optional<WetCurveDisplay> wetCurveDisplay(const document::Document& doc,
                                               std::optional<double> nowMs,
                                               const InkOptions& options) {
  const auto* wet = doc.toolState.get<WetCurve>(kWetCurveKey);
  const document::Curve* c = wet != nullptr ? doc.findCurve(wet->curve) : nullptr;
  if (c == nullptr) {
    return std::nullopt;
  }
  const double w = wetness(wet->spans, nowMs, options.drying);
  if (w <= 0.0) {
    return std::nullopt;
  }
  WetCurveDisplay d;
  d.curve = c->points;
  if (const auto* strokes = c->data.get<StrokeCurves>(kStrokeCurvesKey)) {
    d.strokeCurves = strokes->curves;
  }
  d.wetness = w;
  return d;
}

document::Edit inkStroke(const ToolContext& context, const ToolRequest& request,
                         std::string_view tool, const std::string& surface, const std::string& type,
                         const Projector& project, const InkOptions& options) {
  const std::vector<Vec2> pixels = request.stroke.distinctPositions();
  project(pixels);  // every sample must reach the surface; the error names the one that does not
  const geometry::Polyline2 samples = pixelsOf(pixels);
  const StrokeSpan span{context.atMs.value_or(0.0),
                        context.atMs.value_or(0.0) + request.stroke.points.back().timeMs};
  // The stroke's own curve, for the faint display of the strokes of a wet curve.
  const geometry::StrokeEstimate<2> own = geometry::startEstimate<2>(samples, options.average);
  const Polyline3 ownCurve = project(polylineOf(own.curve, options.polylineTolerance));

  document::Edit edit;
  edit.label = std::string(tool) + " stroke";
  const WetCurve* wet = refinable(context, request.layer, tool, surface, options);
  if (wet != nullptr) {
    const geometry::StrokeAlignment a =
        geometry::alignStroke<2>(wet->estimate.curve, own.curve, options.average);
    if (!a.overlaps() || a.meanDistance > options.alongDistance) {
      wet = nullptr;  // drawn elsewhere: a new curve
    }
  }
  if (wet != nullptr) {
    // Refine the wet curve in place.
    WetCurve next = *wet;
    next.estimate = geometry::refineEstimate<2>(wet->estimate, samples, options.average);
    next.spans.push_back(span);
    const document::Curve& old = *context.document.findCurve(wet->curve);
    document::Curve c =
        curveThrough(project(polylineOf(next.estimate.curve, options.polylineTolerance)), options);
    c.id = old.id;
    c.tool = old.tool;
    c.type = old.type;
    c.closed = old.closed;
    c.strokes = old.strokes;
    c.strokes.push_back(drawnStroke(context, request));
    StrokeCurves strokes;
    if (const auto* before = old.data.get<StrokeCurves>(kStrokeCurvesKey)) {
      strokes = *before;
    }
    strokes.curves.push_back(ownCurve);
    c.data.set(kStrokeCurvesKey, document::makeData(kStrokeCurvesKey, strokes));
    edit.replacements.emplace_back(std::move(c));
    edit.stateChanges.push_back({kWetCurveKey, document::makeData(kWetCurveKey, next)});
    return edit;
  }
  // A new curve: whatever was wet dries first.
  const document::Edit dry = dryWetCurve(context.document);
  edit.replacements = dry.replacements;
  document::Curve c = curveThrough(ownCurve, options);  // one stroke: the curve is its own
  c.tool = std::string(tool);
  c.type = type;
  c.strokes = {drawnStroke(context, request)};
  if (context.atMs) {
    // Wet until it dries: later strokes along it refine it.
    c.data.set(kStrokeCurvesKey, document::makeData(kStrokeCurvesKey, StrokeCurves{{ownCurve}}));
    WetCurve next{context.document.peekId(document::ItemKind::Curve),
                  std::string(tool),
                  surface,
                  context.camera,
                  {span},
                  own};
    edit.stateChanges.push_back({kWetCurveKey, document::makeData(kWetCurveKey, next)});
  } else if (!dry.stateChanges.empty()) {
    edit.stateChanges = dry.stateChanges;  // an untimed stroke is long after: nothing stays wet
  }
  edit.additions.push_back({request.layer, 0, std::move(c)});
  return edit;
}

}  // namespace skein::tools::ink
