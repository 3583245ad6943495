#pragma once
// Fitting a fair cubic B-spline to a noisy polyline (a pen stroke in pixels, or a 3D polyline):
// corners split the curve (C0 there), a fairness energy keeps it fair where the residual is
// noise, and is lowered, or knots added, where the locally averaged error exceeds what the
// estimated noise explains. See docs/curves.md.

#include "skein/geometry/bspline.h"

#include <vector>

namespace skein::geometry {

// Lengths are in the input's units (pixels for a pen stroke).
struct CurveFitOptions {
  double tolerance = 0.5;      // largest allowed error once averaged over errorWindow, beyond what
                               // the estimated sample noise explains (input units)
  double errorWindow = 20.0;   // arc length over which residuals are averaged, so that pen noise
                               // is not fitted (input units)
  double smoothing = 1e-9;     // weight of the fairness energy int |C'''(u)|^2 du (the change of
                               // curvature; u in [0, 1] the normalised length) against the mean
                               // squared error (dimensionless); lowered span by span where the
                               // fit misses by more than the estimated noise explains
  int maxControlPoints = 48;   // at most this many control points (>= 4)
  double cornerAngle = 60.0;   // degrees: a turn above this over +-cornerWindow is a corner
  double cornerWindow = 10.0;  // arc length on each side of a corner candidate (input units)
  double duplicateDistance = 1e-6;  // a sample this close to the previous kept one is dropped
  int parameterPasses = 0;  // Gauss-Newton corrections of the sample parameters towards their
                            // closest curve points after each solve (they follow pen noise, so
                            // none by default: chord length is kept)
};

// A corner found in the samples.
template <int Dim>
struct CurveCorner {
  int sample = 0;          // index into the input samples
  double parameter = 0.0;  // the spline parameter there (a knot of multiplicity 3)
  VecN<Dim> point;         // the input sample
};

// A fitted curve and how well it fits. The spline's parameter is the chord length of the
// (lightly smoothed) samples, from 0 to about the stroke's length (input units).
template <int Dim>
struct CurveFit {
  BSpline<Dim> curve;
  double maxError = 0.0;          // largest distance from a kept sample to its curve point
  double rmsError = 0.0;          // root mean square of those distances
  double maxAveragedError = 0.0;  // largest residual averaged over errorWindow
  double noise = 0.0;             // estimated sample noise (standard deviation of a coordinate)
  int controlPointCount = 0;
  std::vector<CurveCorner<Dim>> corners;  // in stroke order
  int iterations = 0;                     // solves done
};

// Fits a cubic B-spline to `samples` in stroke order. Throws InputError when a sample is not
// finite, fewer than 2 distinct samples remain, or an option is out of range (tolerance,
// errorWindow, cornerWindow > 0; smoothing >= 0; maxControlPoints >= 4). Deterministic.
template <int Dim>
CurveFit<Dim> fitCurve(const PolylineN<Dim>& samples, const CurveFitOptions& options = {});

// The corner sample indices of a polyline, in order: where the turn between the chords to the
// points cornerWindow before and after exceeds cornerAngle, one per turn (non-maximum
// suppression within cornerWindow), none closer than cornerWindow to an end.
template <int Dim>
std::vector<int> findCorners(const PolylineN<Dim>& samples, const CurveFitOptions& options = {});

}  // namespace skein::geometry
