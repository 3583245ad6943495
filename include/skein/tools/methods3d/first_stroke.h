#pragma once
// The first curve of a two-curve method (symmetric, epipolar), kept in the document's tool state
// from when its ink dries until the pair is done: its strokes as drawn with their camera, the
// inked 2D curve in that camera's pixels, and the layer it was drawn for. The same struct is the
// data of a 2D curve being inked (two_curve_ink.h).

#include "skein/document/document.h"
#include "skein/document/edit.h"
#include "skein/geometry/bspline.h"
#include "skein/geometry/curve_fit.h"
#include "skein/geometry/plane.h"
#include "skein/tools/tool_context.h"
#include "skein/view/epipolar_geometry.h"

#include <nlohmann/json.hpp>

#include <string>

namespace skein::tools::methods3d {

struct FirstStroke {
  document::DrawnStroke drawn;  // the curve's first stroke and the camera all its strokes share
  geometry::BSpline2 fitted;    // the inked curve (the strokes' weighted average), pixels
  std::string layer;            // the target layer of the first stroke
  std::vector<document::DrawnStroke> later;  // the curve's later (refining) strokes, oldest first
  // While the second curve is wet: the 3D curves built from this one and it, replaced in place
  // as more strokes refine it (empty otherwise).
  std::vector<document::Id> built;

  bool operator==(const FirstStroke& o) const;
};

// Every stroke of the curve, oldest first: drawn, then later.
std::vector<document::DrawnStroke> strokesOf(const FirstStroke& curve);

// The default epipolar options with depthSmoothingPx = px.
inline view::EpipolarOptions withDepthSmoothing(double px) {
  view::EpipolarOptions o;
  o.depthSmoothingPx = px;
  return o;
}

// The model's view of the state: camera eye and target, sample count, fitted control points.
nlohmann::json toJson(const FirstStroke& first);

// How the two-curve methods fit their strokes: the ink service's fit, held closer (0.1 px over
// 4 px instead of 0.5 px over 20 px; the noise allowance is the same), because depth along the
// epipolar lines amplifies pixel deviations where the strokes run near the lines.
geometry::CurveFitOptions twoCurveFitOptions();

// The fitted curve as a pixel polyline within 0.25 px.
geometry::Polyline2 fittedPolyline(const geometry::BSpline2& fitted);

// What happened to the samples of a reconstruction, for the model's event detail:
// "<what>: N matched, N interpolated, N unmatched, N dropped".
std::string reconstructionDetail(const std::string& what, const view::ReconstructionStats& stats);

// The receding lines of a pending symmetric first stroke seen in its own camera `camera` (the
// epipolar lines towards the vanishing point of the plane normal through its end points),
// clipped to the viewport and placed on the view plane through the camera's target. Throws
// InputError like view::recedingLines (a view along the plane normal).
std::vector<Polyline3> recedingLinesInWorld(const view::Camera& camera, const FirstStroke& first,
                                            const geometry::Plane& plane);

// The epipolar lines in `camera` (another view) through the first stroke's end points, clipped
// and placed likewise. Throws InputError like view::epipolarGuideLines (the same view).
std::vector<Polyline3> epipolarLinesInWorld(const view::Camera& camera, const FirstStroke& first);

// What to show in `camera` while the second stroke of a pair is drawn: the first stroke (on the
// view plane through its camera's target), then in the first stroke's view the receding lines
// about `plane`, in any other view the epipolar lines. Never throws: lines that do not exist are
// left out.
std::vector<Polyline3> pendingPairGuides(const view::Camera& camera, const FirstStroke& first,
                                         const geometry::Plane& plane);

// A curve of `tool` and `type` through `points`, made of `strokes`.
document::Curve reconstructedCurve(Polyline3 points, std::vector<document::DrawnStroke> strokes,
                                   std::string_view tool, const std::string& type);

}  // namespace skein::tools::methods3d
