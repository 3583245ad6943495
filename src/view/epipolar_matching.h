#pragma once
// Private to the two-curve reconstructions: strokes as arc-length polylines, matching a pencil of
// epipolar lines against a stroke, and filling ill-conditioned samples.

#include "skein/geometry/bspline.h"
#include "skein/geometry/ray.h"
#include "skein/types.h"
#include "skein/view/epipolar_geometry.h"

#include <string>
#include <vector>

namespace skein::view::detail {

// A stroke with its cumulative arc length (pixels).
struct ArcStroke {
  const geometry::Polyline2* points = nullptr;
  std::vector<double> arc;  // arc[i]: length from the first sample to sample i

  double length() const { return arc.back(); }
  // The point at arc length s (clamped to the stroke).
  Vec2 at(double s) const;
  // The unit chord from at(s - window) to at(s + window); zero when it degenerates.
  Vec2 tangent(double s, double window) const;
};

// Throws InputError naming `what` when the stroke has fewer than 2 samples, a non-finite sample,
// or no length.
ArcStroke arcStroke(const geometry::Polyline2& stroke, const std::string& what);

// The point of a target stroke chosen on one epipolar line.
struct LineMatch {
  bool found = false;
  Vec2 pixel = Vec2::Zero();
  double arc = 0;        // arc length along the target
  double sinTarget = 0;  // |sin| of the angle between the target's tangent and the line
  bool inside = false;   // not found, but between found lines (out of order or no crossing)
};

// For each line (a, b, c) with (a, b) unit, its crossing of the target in the longest chain of
// crossings whose arc length along the target is monotone in the line index (either way;
// forward on ties): the strokes trace one curve in order. Lines left out are not found.
std::vector<LineMatch> matchLines(const std::vector<Vec3>& lines, const ArcStroke& target,
                                  double tangentWindowPx);

// The stroke smoothed by a Gaussian of sigmaPx in arc length, the window shrunk near the ends
// so they stay put (sigmaPx <= 0: a copy).
geometry::Polyline2 smoothStroke(const geometry::Polyline2& stroke, double sigmaPx);

// One query sample's triangulation.
struct DepthCandidate {
  bool found = false;   // has a partner
  bool inside = false;  // no partner, but between samples that have one
  double depth = 0;     // ray parameter of the triangulated point
  double weight = 0;    // conditioning in [0, 1]: 1 well conditioned, 0 unusable
};

// Fates and final depths: samples with a partner get the Gaussian (sigmaPx of query arc length)
// weight-averaged depth of their neighbours with weight > 0 (Matched when their own weight is 1,
// else Interpolated); weight-0 and inside samples get a depth interpolated linearly in arc length
// between the nearest such samples on both sides (Interpolated), or are Dropped at the ends of a
// run; samples without a partner outside are Unmatched.
void resolveDepths(const std::vector<DepthCandidate>& candidates,
                   const std::vector<double>& queryArc, double sigmaPx,
                   std::vector<SampleFate>& fates, std::vector<double>& depth);

// The conditioning weight from the sines of the smaller stroke/epipolar-line angle and of the
// ray angle: 1 at or above the options' angles, 0 below a fifth of them, quadratic between.
double conditioningWeight(double sinTangent, double sinRays, const EpipolarOptions& options);

// Fills candidate c's depth (along `query`) and weight from the closest points of the query ray
// and its partner's ray; leaves c's weight 0 when they meet behind either origin. sinTangent is
// the smaller sine of the strokes' angles to their epipolar lines.
void triangulate(const geometry::Ray& query, const geometry::Ray& partner, double sinTangent,
                 const EpipolarOptions& options, DepthCandidate& c);

// Counts the fates.
ReconstructionStats countFates(const std::vector<SampleFate>& fates);

// The message for too few reconstructed samples.
std::string tooFewMessage(const std::string& method, const ReconstructionStats& stats, int samples,
                          int required);

}  // namespace skein::view::detail
