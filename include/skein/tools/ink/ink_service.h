#pragma once
// Multi-stroke inking with drying ink (ILoveSketch, after Bae et al.), as a service every curve
// tool uses: each stroke is fitted by a fair cubic B-spline in the pixels of its camera; a stroke
// drawn along the wet curve, before it dries, refines it (weighted average, older strokes losing
// weight), replacing it in place; any other stroke dries the wet curve and then oversketches a dry
// curve it runs along (replacing the part drawn over, C1 blends), joins two tangent curves it
// repairs, or starts a new curve, which connects automatically, when it settles, to the curves it
// starts or ends tangentially at the end of (a second undo step, see settleWetCurve). The tool says
// how pixels reach its sketch surface (a Projector). See docs/ink.md.

#include "skein/document/edit.h"
#include "skein/geometry/curve_splice.h"
#include "skein/geometry/plane.h"
#include "skein/geometry/stroke_average.h"
#include "skein/tools/ink/curve_join.h"
#include "skein/tools/ink/drying.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/sketchbook/sketchbook.h"
#include "skein/tools/tool_context.h"

#include <functional>
#include <optional>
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
  JoinOptions join;                 // when a stroke oversketches, repairs or connects (pixels)
  // The C1 splice of oversketches, repairs and connections, in pixels of the stroke (the service
  // scales them to world units by the stroke's world length per pixel): the new part fades in
  // over 40 px at each junction (at most a third of it), so a stroke drawn 5 px off the curve
  // bends by at most 6 * 5 / 40^2 = 0.02 /px (a 50 px radius) there, and its sloppy ends (hooks
  // of a few px) weigh little; fitted with 20 px knot spans, within 0.25 px.
  geometry::CurveSpliceOptions splice{40.0, 1.0 / 3.0, 1.0, 20.0, 0.25, 400};
  double splicePartTolerance = 0.02;  // px: the stroke's curve is sampled this close for the
                                      // splice, so that its fit follows the curve, not chords
  double onSurfaceDistance = 1.0;  // px: a dry curve lies on the stroke's sketch surface when the
                                   // surface point under each of its pixels is this close to it
  // ms: while automatic paper rotation applies to a wet curve's first stroke
  // (sketchbook::autoRotationApplies: on, drawn in the paper camera), that stroke's lapse is this
  // pause plus the usual one (drying.firstLapseMs), so the curve is still wet when the paper has
  // turned (session::AutoRotationOptions::pauseMs has the same default, the designer's 3 s).
  double rotationPauseMs = sketchbook::kAutoRotationPauseMs;
  // degrees: on a sketch plane, a stroke drawn in another camera than the wet curve's refines it
  // (mapped into the wet curve's pixels through the plane) only when both cameras see the plane
  // at most this far from head-on at every point of the stroke. Farther, towards edge-on, the
  // plane is foreshortened by more than cos 70 = 0.34 (a pixel spans 3 of a head-on view's), so
  // a pixel's noise or the 25 px "along" distance would mean three times as much across the
  // plane in one view as in the other.
  double maxPlaneViewAngleDeg = 70.0;
  // Whether the curves get their world B-spline (ink.spline). Without it a curve is never
  // oversketched, repaired or connected to (the two-curve tools' 2D curves, which are not model
  // curves, turn it off; it also saves its fit).
  bool worldSpline = true;
};

// Maps stroke pixels to world points on the tool's sketch surface; throws InputError naming the
// first pixel whose ray misses it.
using Projector = std::function<Polyline3(const std::vector<Vec2>&)>;

// The edit of one inked stroke for `tool` on the sketch surface named `surface` (strokes refine
// only a wet curve of the same tool, surface and camera; they oversketch, repair and connect to
// dry curves of the same tool in the target layer that lie on the stroke's sketch surface, as
// `project` finds it). Curves get type `type`. A timed new curve is wet and names the curves it
// would connect to (WetCurve::connectable; each refinement names them again), and connects when it
// settles (settleWetCurve); an untimed one is dry at once, and its connection is a second edit,
// its own undo step, put in `request.outcome->followUps` (no connection without an outcome). Throws
// InputError when the stroke cannot be fitted or a pixel misses the surface. Deterministic.
document::Edit inkStroke(const ToolContext& context, const ToolRequest& request,
                         std::string_view tool, const std::string& surface, const std::string& type,
                         const Projector& project, const InkOptions& options = {});

// inkStroke() for a tool whose sketch surface is `plane` (`project` maps pixels onto it): the
// surface is the plane itself, compared as a plane (normal either way round, offset, to rounding),
// not by the camera or the point it was given by. A stroke drawn in another camera than the wet
// curve's, on the same plane, refines it when both cameras see the plane well
// (InkOptions::maxPlaneViewAngleDeg): its pixels are mapped into the wet curve's camera through
// the plane (view::transferPaperPixels between two paper cameras) and averaged there.
document::Edit inkStroke(const ToolContext& context, const ToolRequest& request,
                         std::string_view tool, const geometry::Plane& plane,
                         const std::string& type, const Projector& project,
                         const InkOptions& options = {});

// The drying rule of the document's wet curve `wet`: options.drying, and while automatic paper
// rotation applies to its first stroke (sketchbook::autoRotationApplies with its camera), a first
// stroke held rotationPauseMs longer.
DryingOptions wetCurveDrying(const document::Document& doc, const WetCurve& wet,
                             const InkOptions& options = {});

// The edit that dries the wet curve now (the tap gesture): its stroke curves go and the tool
// state is cleared. Empty when nothing is wet. It does not connect: see settleWetCurve.
document::Edit dryWetCurve(const document::Document& doc);

// A wet curve settling with its automatic connection (ILoveSketch connects a new curve when it
// settles): two edits, each its own undo step once the session has folded `dry` into the step
// that made the wet state (so one undo gives the unconnected result, dry, and a second the state
// before the curve's last stroke).
struct Settling {
  document::Edit dry;      // the wet curve dried, unconnected (dryWetCurve)
  document::Edit connect;  // the connection, for the document after `dry`: the dry curve(s) it
                           // starts or ends tangentially at the end of replaced by the C1 splice
                           // (keeping the first's id and direction), the new curve removed
  std::string detail;      // what it did: "settled: connected c2 to c1"
};
// The settling of the document's wet curve, when it connects (WetCurve::connectable, checked
// again in the pixels of its estimate's camera against the curves as they are now); nullopt when
// nothing is wet or it connects to nothing. Does not look at time: the session calls it when the
// wet curve dries (wetCurveDriedBy, editDriesWetCurve). Deterministic.
std::optional<Settling> settleWetCurve(const document::Document& doc,
                                       const InkOptions& options = {});

// Whether the document's wet curve has dried by `atMs` (session ms; nullopt: long after, dry).
// False when nothing is wet.
bool wetCurveDriedBy(const document::Document& doc, std::optional<double> atMs,
                     const InkOptions& options = {});

// Whether `edit` dries the document's wet curve: it clears the wet state or makes another curve
// wet, and does not remove the wet curve.
bool editDriesWetCurve(const document::Document& doc, const document::Edit& edit);

// How wet the document's wet curve is at `nowMs` (0 when none), for drawing (by wetCurveDrying).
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
