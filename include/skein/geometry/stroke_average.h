#pragma once
// Multi-stroke curve refinement (Bae et al., ILoveSketch 2008): every stroke is fitted by a cubic
// B-spline; the estimate is a weighted average of the strokes' curves in which older strokes lose
// weight. A new stroke is first aligned with the estimate (direction, and which part of it the
// stroke covers); it may extend the estimate past an end. See docs/curves.md.

#include "skein/geometry/bspline.h"
#include "skein/geometry/curve_fit.h"

#include <vector>

namespace skein::geometry {

// Lengths are in the input's units (pixels for pen strokes).
struct StrokeAverageOptions {
  double decay = 0.5;  // each new stroke multiplies the weight of the earlier ones by this, so
                       // stroke i of n weighs decay^(n - 1 - i); 1 gives the plain mean; (0, 1]
  double blendLength = 20.0;   // an end of one curve inside the other is blended in over this
                               // arc length (smoothstep), shortened to a third of the overlap
  double endSnap = 5.0;        // ends closer than this along the curves are the same end (averaged,
                               // not blended or extended)
  double maxDistance = 20.0;   // a stroke farther than this on average from the estimate over
                               // the overlap does not overlap it
  double sampleSpacing = 1.0;  // arc length between the averaged points that are refitted
  CurveFitOptions fit;         // fits each stroke
  double refitTolerance = 0.25;  // tolerance of the refit of the averaged points (replaces
                                 // fit.tolerance there; corners are found again)
};

// How a stroke's curve lies along the estimate. Arc lengths are along each curve from its start
// (the stroke's after reversal).
struct StrokeAlignment {
  bool reversed = false;        // the stroke runs from the estimate's end towards its start
  double estimateLength = 0.0;  // arc length of the estimate
  double strokeLength = 0.0;    // arc length of the stroke's curve
  double estimateStart = 0.0;   // the overlap on the estimate [estimateStart, estimateEnd]
  double estimateEnd = 0.0;
  double strokeStart = 0.0;  // the overlap on the stroke [strokeStart, strokeEnd]
  double strokeEnd = 0.0;
  bool extendsStart = false;  // the stroke goes on past the estimate's start
  bool extendsEnd = false;    // the stroke goes on past the estimate's end
  double meanDistance = 0.0;  // mean distance between corresponding points of the overlap
  // True when the overlap has a positive length on both curves.
  bool overlaps() const { return estimateEnd > estimateStart && strokeEnd > strokeStart; }
};

// The current estimate: the averaged curve and the accumulated stroke weight along it.
template <int Dim>
struct StrokeEstimate {
  BSpline<Dim> curve;
  // The sum of the (decayed) stroke weights at evenly spaced arc lengths along the curve, from
  // its start to its end (at least 2 values, each > 0).
  std::vector<double> weights;
  int strokeCount = 0;
};

// Aligns `stroke` with `estimate`: the direction (from where several points of the stroke fall
// on the estimate) and the overlap (from the projections of each curve's ends onto the other).
// Precondition: both curves valid.
template <int Dim>
StrokeAlignment alignStroke(const BSpline<Dim>& estimate, const BSpline<Dim>& stroke,
                            const StrokeAverageOptions& options = {});

// The estimate made of one stroke (its fit, weight 1). Throws InputError as fitCurve does.
template <int Dim>
StrokeEstimate<Dim> startEstimate(const PolylineN<Dim>& stroke,
                                  const StrokeAverageOptions& options = {});

// The estimate after one more stroke: the stroke is fitted, aligned (reversed when it runs back
// to front), and averaged with the estimate over the overlap, with weight 1 against the
// estimate's accumulated weight times decay; where it goes past an end it extends the estimate.
// The result is refitted. Throws InputError when the stroke does not overlap the estimate (no
// common extent, or farther than maxDistance on average), or as fitCurve does. Deterministic.
template <int Dim>
StrokeEstimate<Dim> refineEstimate(const StrokeEstimate<Dim>& estimate,
                                   const PolylineN<Dim>& stroke,
                                   const StrokeAverageOptions& options = {});

// refineEstimate with the stroke already fitted: `strokeCurve` is fitCurve(stroke, options.fit)
// of the stroke's samples (a caller that has fitted them passes that fit, not fitting them again;
// the result is the same bit for bit). Throws InputError as refineEstimate does. Precondition:
// strokeCurve valid.
template <int Dim>
StrokeEstimate<Dim> refineEstimateWithCurve(const StrokeEstimate<Dim>& estimate,
                                            const BSpline<Dim>& strokeCurve,
                                            const StrokeAverageOptions& options = {});

// The estimate of strokes given oldest first: startEstimate of the first, then refineEstimate
// with each of the others. Throws InputError when `strokes` is empty, or as refineEstimate does.
template <int Dim>
StrokeEstimate<Dim> averageStrokes(const std::vector<PolylineN<Dim>>& strokes,
                                   const StrokeAverageOptions& options = {});

}  // namespace skein::geometry
