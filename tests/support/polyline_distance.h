#pragma once
// Brute-force distances between points and polylines, for ground-truth checks in tests (built
// without the code under test).

#include "skein/geometry/bspline.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace skein::testing {

// The distance from p to the polyline (infinity when it has fewer than 2 points).
template <int Dim>
double distanceToPolyline(const geometry::VecN<Dim>& p, const geometry::PolylineN<Dim>& poly) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const geometry::VecN<Dim> ab = poly[i + 1] - poly[i];
    const double len2 = ab.squaredNorm();
    const double f = len2 > 0 ? std::clamp((p - poly[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (poly[i] + f * ab)).norm());
  }
  return best;
}

// The largest distance from a point of `a` to the polyline `b`.
template <int Dim>
double farthestFrom(const geometry::PolylineN<Dim>& a, const geometry::PolylineN<Dim>& b) {
  double worst = 0.0;
  for (const geometry::VecN<Dim>& p : a) {
    worst = std::max(worst, distanceToPolyline(p, b));
  }
  return worst;
}

// The root mean square distance from the points of `a` (not empty) to the polyline `b`.
template <int Dim>
double rmsFrom(const geometry::PolylineN<Dim>& a, const geometry::PolylineN<Dim>& b) {
  double sum = 0.0;
  for (const geometry::VecN<Dim>& p : a) {
    const double d = distanceToPolyline(p, b);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace skein::testing
