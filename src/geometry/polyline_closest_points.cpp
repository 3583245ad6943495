#include "skein/geometry/polyline_closest_points.h"

#include "skein/error.h"

#include <algorithm>
#include <limits>
#include <string>

namespace skein::geometry {
namespace {

void check(const Polyline3& line, SegmentRange range, const char* name) {
  if (line.empty()) {
    throw InputError(std::string("closest points: polyline ") + name + " is empty");
  }
  for (const Vec3& p : line) {
    if (!p.allFinite()) {
      throw InputError(std::string("closest points: polyline ") + name + " has a non-finite point");
    }
  }
  const std::size_t segments = std::max<std::size_t>(line.size() - 1, 1);
  if (range.first >= range.last || range.last > segments) {
    throw InputError(std::string("closest points: segment range [") + std::to_string(range.first) +
                     ", " + std::to_string(range.last) + ") of polyline " + name +
                     " is empty or beyond its " + std::to_string(segments) + " segment(s)");
  }
}

// The end points of segment i (a one-point polyline: the point twice).
std::pair<Vec3, Vec3> segment(const Polyline3& line, std::size_t i) {
  return {line[i], line[std::min(i + 1, line.size() - 1)]};
}

}  // namespace

std::pair<double, double> closestSegmentParameters(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                                   const Vec3& q1) {
  // Ericson, Real-Time Collision Detection, 5.1.9.
  const Vec3 d1 = p1 - p0;
  const Vec3 d2 = q1 - q0;
  const Vec3 r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  constexpr double kTiny = 1e-300;
  if (a <= kTiny && e <= kTiny) {
    return {0.0, 0.0};
  }
  if (a <= kTiny) {
    return {0.0, std::clamp(f / e, 0.0, 1.0)};
  }
  const double c = d1.dot(r);
  if (e <= kTiny) {
    return {std::clamp(-c / a, 0.0, 1.0), 0.0};
  }
  const double b = d1.dot(d2);
  const double denom = a * e - b * b;
  double s = denom > 1e-15 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return {s, t};
}

PolylineClosest closestPointsBetween(const Polyline3& a, SegmentRange ra, const Polyline3& b,
                                     SegmentRange rb) {
  check(a, ra, "a");
  check(b, rb, "b");
  PolylineClosest best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = ra.first; i < ra.last; ++i) {
    const auto [p0, p1] = segment(a, i);
    for (std::size_t j = rb.first; j < rb.last; ++j) {
      const auto [q0, q1] = segment(b, j);
      const auto [s, t] = closestSegmentParameters(p0, p1, q0, q1);
      const Vec3 pa = p0 + s * (p1 - p0);
      const Vec3 pb = q0 + t * (q1 - q0);
      const double d = (pa - pb).norm();
      if (d < best.distance) {
        best = {{i, s, pa}, {j, t, pb}, d};
      }
    }
  }
  return best;
}

PolylineClosest closestPointsBetween(const Polyline3& a, const Polyline3& b) {
  return closestPointsBetween(a, {0, std::max<std::size_t>(a.size(), 2) - 1}, b,
                              {0, std::max<std::size_t>(b.size(), 2) - 1});
}

PolylinePoint closestPointOn(const Polyline3& line, SegmentRange range, const Vec3& p) {
  const Polyline3 point = {p};
  return closestPointsBetween(line, range, point, {0, 1}).a;
}

}  // namespace skein::geometry
