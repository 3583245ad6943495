#include "skein/geometry/min_skew_plane.h"

#include "skein/error.h"

#include <cmath>
#include <string>

namespace skein::geometry {

namespace {

Vec3 unitViewDirection(const Vec3& viewDirection, const char* what) {
  const double length = viewDirection.norm();
  if (!std::isfinite(length) || length < 1e-300) {
    throw InputError(std::string(what) +
                     ": expected a non-zero finite view direction, found length " +
                     std::to_string(length));
  }
  return viewDirection / length;
}

void requireFinite(const Vec3& v, const char* what) {
  if (!allFinite(v)) {
    throw InputError(std::string(what) + ": expected 3 finite numbers, found a NaN or infinity");
  }
}

}  // namespace

Plane minimumSkewPlane(const Vec3& point, const Vec3& direction, const Vec3& viewDirection) {
  requireFinite(point, "minimum-skew plane point");
  requireFinite(direction, "minimum-skew plane direction");
  const Vec3 r = unitViewDirection(viewDirection, "minimum-skew plane");
  const double length = direction.norm();
  if (length < 1e-300) {
    return Plane{point, r};
  }
  const Vec3 d = direction / length;
  // D x (R x D) = R - (R . D) D: the part of R orthogonal to D.
  const Vec3 normal = d.cross(r.cross(d));
  if (normal.norm() < 1e-9) {
    return Plane{point, r};
  }
  return Plane{point, normal.normalized()};
}

Plane minimumSkewPlaneThrough(const Vec3& a, const Vec3& b, const Vec3& viewDirection) {
  requireFinite(b, "minimum-skew plane second point");
  return minimumSkewPlane(a, b - a, viewDirection);
}

Plane leastForeshortenedAxisPlane(const Vec3& point, const Vec3& viewDirection) {
  requireFinite(point, "axis plane point");
  const Vec3 r = unitViewDirection(viewDirection, "axis plane");
  int best = 0;
  for (int axis = 1; axis < 3; ++axis) {
    if (std::abs(r[axis]) > std::abs(r[best])) {
      best = axis;
    }
  }
  return Plane{point, Vec3::Unit(best)};
}

std::array<Plane, 3> axisPlanes(const Vec3& point) {
  requireFinite(point, "axis plane point");
  return {Plane{point, Vec3::UnitX()}, Plane{point, Vec3::UnitY()}, Plane{point, Vec3::UnitZ()}};
}

}  // namespace skein::geometry
