#pragma once
// Pulling one end of a curve (a polyline or a clamped B-spline) to a point smoothly: the end moves
// exactly onto the point, and the rest of the curve follows with a weight that fades from 1 at
// the end to 0 over a falloff length of arc, so the curve is unchanged beyond it. Used to snap a
// sketched curve's end to where it meets another curve (tools/methods3d/crossing_snap.h).

#include "skein/geometry/bspline.h"

namespace skein::geometry {

// Which end of a curve: its first point (parameter start) or its last.
enum class CurveEnd { Start, End };

// The weight of the pull at arc length s from the pulled end: 1 - smoothstep(s / falloff) for
// s < falloff, 0 beyond. Its slope is 0 at both ends, so the pulled end keeps its tangent and the
// curve has no kink where the pull fades out. Precondition: falloff > 0.
double endPullWeight(double s, double falloff);

// The polyline with the point at `end` moved exactly onto `target`, and the vertex at arc length
// s from that end (measured on the input) moved by endPullWeight(s, falloff) times the end's
// displacement. Throws InputError when there are fewer than 2 points, a point or the target is
// not finite, or falloff is not > 0. Deterministic.
template <int Dim>
PolylineN<Dim> pullPolylineEnd(const PolylineN<Dim>& points, CurveEnd end, const VecN<Dim>& target,
                               double falloff);

// The clamped B-spline (same degree and knots) with its `end` exactly at `target`: each control
// point moves by endPullWeight of the arc length from that end to the curve point at the control
// point's Greville abscissa, times the end's displacement (the spline counterpart of
// pullPolylineEnd; control points beyond the falloff stay, so the curve is unchanged from the
// falloff plus the support of one control point on). Throws InputError when the spline is invalid,
// the target is not finite, or falloff is not > 0. Deterministic.
template <int Dim>
BSpline<Dim> pullSplineEnd(const BSpline<Dim>& curve, CurveEnd end, const VecN<Dim>& target,
                           double falloff);

}  // namespace skein::geometry
