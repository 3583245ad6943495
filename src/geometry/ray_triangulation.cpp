#include "skein/geometry/ray_triangulation.h"

#include <cmath>

namespace skein::geometry {

std::optional<RayPairClosest> closestPoints(const Ray& a, const Ray& b) {
  const double sinAngle = a.direction.cross(b.direction).norm();
  if (!(sinAngle >= 1e-9)) {
    return std::nullopt;
  }
  const Vec3 w = a.origin - b.origin;
  const double cosAB = a.direction.dot(b.direction);
  const double da = a.direction.dot(w);
  const double db = b.direction.dot(w);
  const double den = 1.0 - cosAB * cosAB;
  RayPairClosest r;
  r.ta = (cosAB * db - da) / den;
  r.tb = (db - cosAB * da) / den;
  const Vec3 pa = a.at(r.ta);
  const Vec3 pb = b.at(r.tb);
  r.midpoint = 0.5 * (pa + pb);
  r.gap = (pa - pb).norm();
  r.sinAngle = std::min(1.0, sinAngle);
  return r;
}

}  // namespace skein::geometry
