#pragma once
// The smoothstep blend weight, shared by the curve blends (splices, stroke averages).

#include <algorithm>

namespace skein::geometry {

// 3x^2 - 2x^3 of x clamped to [0, 1]: 0 at 0, 1 at 1, flat at both ends.
inline double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace skein::geometry
