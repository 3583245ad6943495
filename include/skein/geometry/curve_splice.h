#pragma once
// Splicing curves with C1 blends (Baudel's oversketching, ILoveSketch's repair strokes and curve
// connection): the kept part of one cubic B-spline (the head), a new part (a polyline), and the
// kept part of another or the same cubic B-spline (the tail) become one cubic B-spline. The kept
// parts stay exactly as they were (knot insertion); the new part fades in from the kept curves
// over a blend length at each junction (smoothstep weights, the kept curve continued past its end
// along its end tangent where it stops), and is fitted with its first and last two control
// points fixed by the kept curves, so the result is C1 (position, tangent and speed) at both
// junctions. See docs/curves.md.

#include "skein/geometry/bspline.h"

#include <optional>

namespace skein::geometry {

// Lengths are in the curves' units (world units for ink curves; the ink service converts its
// pixel values).
struct CurveSpliceOptions {
  double blendLength = 40.0;         // arc length of the new part over which it fades in from the
                                     // kept curve at each junction (shortened by maxBlendShare)
  double maxBlendShare = 1.0 / 3.0;  // a junction's blend takes at most this share of the new
                                     // part's length, so two blends never overlap (<= 0.5)
  double sampleSpacing = 1.0;        // arc length between the blended points that are fitted
  double spanLength = 20.0;          // knot spacing of the fitted new part (halved, at most twice,
                                     // while the fit is farther than tolerance from the blend)
  double tolerance = 0.1;      // largest distance of the fitted new part from the blended points
  int maxControlPoints = 400;  // the new part has at most this many control points
};

// The kept part of a curve at one junction: for a head, the curve from its start up to
// `parameter`; for a tail, the curve from `parameter` to its end. `curve` is a valid cubic
// B-spline; `parameter` is clamped to its range.
template <int Dim>
struct KeptPart {
  const BSpline<Dim>* curve = nullptr;
  double parameter = 0.0;
};

// The cubic B-spline head ⊕ part ⊕ tail. `part` runs from near the head's junction to near the
// tail's (the head's curve direction); a missing head (tail) leaves the part's start (end) free.
// The result starts at the head curve's start (else the part's start) and ends at the tail curve's
// end (else the part's end); it is parameterised by the head's parameter, continued by the chord
// length of the new part, continued by the tail's parameter shifted to follow on. Throws
// InputError when the part has fewer than 2 distinct points or a non-finite point, a kept curve
// is invalid or not cubic, or an option is out of range. Deterministic.
template <int Dim>
BSpline<Dim> spliceCurves(const std::optional<KeptPart<Dim>>& head, const PolylineN<Dim>& part,
                          const std::optional<KeptPart<Dim>>& tail,
                          const CurveSpliceOptions& options = {});

// The cubic B-spline over [curve.startParameter, t] (`head`) or [t, curve.endParameter] (`tail`),
// the same curve there (knot t raised to multiplicity 3 by Boehm insertion). Precondition: a valid
// cubic spline, t strictly inside its range.
template <int Dim>
BSpline<Dim> splitHead(const BSpline<Dim>& curve, double t);
template <int Dim>
BSpline<Dim> splitTail(const BSpline<Dim>& curve, double t);

// The same curve run the other way: C'(t) = C(a + b - t) over the same range [a, b].
template <int Dim>
BSpline<Dim> reversed(const BSpline<Dim>& curve);

}  // namespace skein::geometry
