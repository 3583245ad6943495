#pragma once
// Multi-stroke inking with drying ink (ILoveSketch, after Bae et al.), as a service every curve
// tool uses: each stroke is fitted by a fair cubic B-spline in the pixels of its camera; a stroke
// drawn along the wet curve, before it dries, refines it (weighted average, older strokes losing
// weight), replacing it in place; any other stroke dries the wet curve and starts a new one. The
// tool says how pixels reach its sketch surface (a Projector). One stroke event, one edit: undo
// steps back one stroke.

#include "skein/document/edit.h"
#include "skein/geometry/stroke_average.h"
#include "skein/tools/ink/drying.h"
#include "skein/tools/tool_context.h"

#include <functional>
#include <string>
#include <string_view>

namespace skein::tools::ink {

struct InkOptions {
  DryingOptions drying;
  geometry::StrokeAverageOptions average;  // fitting and averaging, in pixels
  double alongDistance = 25.0;      // px: a stroke refines the wet curve when the mean distance
                                    // between them over their overlap is below this
  double polylineTolerance = 0.25;  // px: the curve's polyline stays this close to the spline
  double splineTolerance = 1e-3;    // of the curve's size: the world B-spline's fit
};

// Maps stroke pixels to world points on the tool's sketch surface; throws InputError naming the
// first pixel whose ray misses it.
using Projector = std::function<Polyline3(const std::vector<Vec2>&)>;

// The edit of one inked stroke for `tool` on the sketch surface named `surface` (strokes refine
// only a wet curve of the same tool, surface and camera). Curves get type `type`. Throws
// InputError when the stroke cannot be fitted or a pixel misses the surface. Deterministic.
document::Edit inkStroke(const ToolContext& context, const ToolRequest& request,
                         std::string_view tool, const std::string& surface, const std::string& type,
                         const Projector& project, const InkOptions& options = {});

// The edit that dries the wet curve now (the tap gesture): its stroke curves go and the tool
// state is cleared. Empty when nothing is wet.
document::Edit dryWetCurve(const document::Document& doc);

// How wet the document's wet curve is at `nowMs` (0 when none), for drawing.
double wetCurveWetness(const document::Document& doc, std::optional<double> nowMs,
                       const InkOptions& options = {});

// What the app draws for the wet curve at `nowMs`: the curve (in a colour from pale violet-red,
// wetness 1, to the ink colour, 0) and its faint stroke curves.
struct WetCurveDisplay {
  Polyline3 curve;
  std::vector<Polyline3> strokeCurves;
  double wetness = 0.0;
};
// The display of the wet curve, or nullopt when nothing is wet at `nowMs` (dried by then: the
// stroke curves are no longer shown, as when a later event dries it).
std::optional<WetCurveDisplay> wetCurveDisplay(const document::Document& doc,
                                               std::optional<double> nowMs,
                                               const InkOptions& options = {});

}  // namespace skein::tools::ink
