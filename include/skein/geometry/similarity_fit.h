#pragma once
// The similarity transform (rotation, uniform scale, translation; no reflection) that best maps
// one equally sampled 2D polyline onto another in the least-squares sense (Umeyama 1991), and how
// far the points stay apart after it: SecondSkin's shape matching of a stroke to a contour.

#include "skein/geometry/bspline.h"
#include "skein/types.h"

namespace skein::geometry {

// x -> scale * R(angle) x + translation.
struct Similarity2 {
  double scale = 1.0;
  double angle = 0.0;  // radians, counter-clockwise in (x, y)
  Vec2 translation = Vec2::Zero();

  // The transformed point.
  Vec2 apply(const Vec2& x) const;
};

struct SimilarityFit {
  Similarity2 transform;
  double meanResidual = 0.0;  // mean |T(source_i) - target_i|, the inputs' units
  double rmsResidual = 0.0;   // root mean square of the same
};

// The similarity T minimizing sum |T(source_i) - target_i|^2 over pairs of the same index.
// Throws InputError unless both have the same number (>= 1) of finite points. When source is a
// single point (or all its points coincide) the scale is 1 and the angle 0: T translates.
SimilarityFit fitSimilarity(const Polyline2& source, const Polyline2& target);

}  // namespace skein::geometry
