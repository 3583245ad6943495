#pragma once
// The wet curve of multi-stroke inking, kept in the document's tool state under "ink.wet": the
// curve being refined, its strokes' times, the camera and sketch surface they were drawn on, and
// the 2D estimate (the weighted average of the strokes, in that camera's pixels), and the dry
// curves it will connect to when it settles. On a sketch plane, strokes drawn in another camera
// (the paper turned, the view moved) are mapped into the wet curve's camera through the plane
// before they refine it.

#include "skein/document/engine_data.h"
#include "skein/geometry/plane.h"
#include "skein/geometry/stroke_average.h"
#include "skein/tools/ink/drying.h"
#include "skein/view/camera.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace skein::tools::ink {

// The tool-state key of the wet curve.
inline constexpr const char* kWetCurveKey = "ink.wet";
// Per-curve data: the curve's cubic B-spline in world space, and (while wet) the curves of its
// strokes one by one, drawn faintly.
inline constexpr const char* kSplineKey = "ink.spline";
inline constexpr const char* kStrokeCurvesKey = "ink.stroke_curves";

struct WetCurve {
  document::Id curve;                    // the wet curve in the document
  std::string tool;                      // the tool that draws it ("plane", "ink", ...)
  std::string surface;                   // which sketch surface of that tool (its options)
  std::optional<geometry::Plane> plane;  // the surface, when it is a plane (then it names it)
  view::Camera camera;                   // the camera its estimate is in (its first stroke's);
                                         // on a plane, later strokes may come from other views
  std::vector<StrokeSpan> spans;         // its strokes' times, oldest first
  geometry::StrokeEstimate<2> estimate;  // the averaged 2D curve, in the camera's pixels
  // The dry curves it starts or ends tangentially at an end of, as its latest stroke found them
  // (on its sketch surface): it connects to them when it settles (ink_service.h, settleWetCurve).
  std::vector<document::Id> connectable;

  bool operator==(const WetCurve& o) const;
};

nlohmann::json toJson(const WetCurve& wet);
std::vector<document::Id> referencesOf(const WetCurve& wet);

// World polylines (faint stroke curves), for TypedData.
struct StrokeCurves {
  std::vector<Polyline3> curves;
  bool operator==(const StrokeCurves&) const = default;
};
nlohmann::json toJson(const StrokeCurves& curves);

// A world-space cubic B-spline, for TypedData.
struct WorldSpline {
  geometry::BSpline3 spline;
  bool operator==(const WorldSpline&) const = default;
};
nlohmann::json toJson(const WorldSpline& spline);

}  // namespace skein::tools::ink
