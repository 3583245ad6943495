#pragma once
// The part of a line inside an axis-aligned box (the slab method), in any dimension: for rays
// against a scene's box (3D) and image lines against the viewport (2D).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace skein::geometry {

// The parameter interval [a, b] within [t0, t1] where point + t * direction lies in the box
// [lo, hi] (closed), or nullopt when there is none. A direction component below 1e-15 in
// magnitude counts as parallel to that axis's slab (inside it or not at all).
template <int N>
std::optional<std::pair<double, double>> clipLineToBox(const Eigen::Matrix<double, N, 1>& point,
                                                       const Eigen::Matrix<double, N, 1>& direction,
                                                       const Eigen::Matrix<double, N, 1>& lo,
                                                       const Eigen::Matrix<double, N, 1>& hi,
                                                       double t0, double t1) {
  for (int k = 0; k < N; ++k) {
    const double p = point[k];
    const double d = direction[k];
    if (std::abs(d) < 1e-15) {
      if (p < lo[k] || p > hi[k]) {
        return std::nullopt;
      }
      continue;
    }
    double a = (lo[k] - p) / d;
    double b = (hi[k] - p) / d;
    if (a > b) {
      std::swap(a, b);
    }
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (!(t0 <= t1)) {
    return std::nullopt;
  }
  return std::pair<double, double>(t0, t1);
}

}  // namespace skein::geometry
