#include "skein/geometry/extruded_surface.h"

#include "skein/error.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace skein::geometry {
namespace {

// Two unit vectors completing direction d (unit) to an orthonormal frame.
std::pair<Vec3, Vec3> frameAround(const Vec3& d) {
  const Vec3 seed = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 b1 = d.cross(seed).normalized();
  return {b1, d.cross(b1)};
}

}  // namespace

ExtrudedSurface ExtrudedSurface::fromCurve(Polyline3 generator, const Vec3& direction) {
  const double length = direction.norm();
  if (!std::isfinite(length) || length < 1e-12) {
    throw InputError(
        "extruded surface direction: expected a non-zero finite vector, found length " +
        std::to_string(length));
  }
  ExtrudedSurface s{std::move(generator), direction / length};
  s.validate();
  return s;
}

void ExtrudedSurface::validate() const {
  if (generator.size() < 2) {
    throw InputError("extruded surface generator: expected at least 2 points, found " +
                     std::to_string(generator.size()));
  }
  for (std::size_t i = 0; i < generator.size(); ++i) {
    if (!allFinite(generator[i])) {
      throw InputError("extruded surface generator point " + std::to_string(i) +
                       ": expected finite coordinates, found NaN or infinity");
    }
  }
  const double length = direction.norm();
  if (!std::isfinite(length) || std::abs(length - 1.0) > 1e-9) {
    throw InputError("extruded surface direction: expected a unit vector, found length " +
                     std::to_string(length));
  }
  double width = 0;
  for (const Vec3& p : generator) {
    const Vec3 offset = p - generator.front();
    width = std::max(width, (offset - offset.dot(direction) * direction).norm());
  }
  double extent = 0;
  for (const Vec3& p : generator) {
    extent = std::max(extent, (p - generator.front()).norm());
  }
  if (!(width > 1e-9 * std::max(1.0, extent))) {
    throw InputError(
        "extruded surface: the generator runs parallel to the extrusion direction (it has no "
        "width across it); expected a curve that leaves the direction's line");
  }
}

std::optional<SurfaceHit> intersect(const Ray& ray, const ExtrudedSurface& surface) {
  const std::pair<Vec3, Vec3> frame = frameAround(surface.direction);
  const Vec3 b1 = frame.first;
  const Vec3 b2 = frame.second;
  const auto flat = [&](const Vec3& p) { return Vec2(b1.dot(p), b2.dot(p)); };
  const Vec2 o = flat(ray.origin);
  const Vec2 d = flat(ray.direction);
  if (d.norm() < 1e-12) {
    return std::nullopt;  // the ray runs along the extrusion direction
  }
  std::optional<SurfaceHit> best;
  for (std::size_t i = 0; i + 1 < surface.generator.size(); ++i) {
    const Vec2 a = flat(surface.generator[i]);
    const Vec2 ab = flat(surface.generator[i + 1]) - a;
    // o + t d = a + s ab.
    const double det = cross2(ab, d);
    if (std::abs(det) < 1e-14 * std::max(1.0, ab.norm())) {
      continue;  // the segment's strip is parallel to the ray
    }
    const Vec2 ao = a - o;
    const double t = cross2(ab, ao) / det;
    const double s = cross2(d, ao) / det;
    if (!(t >= 0.0) || s < 0.0 || s > 1.0) {
      continue;
    }
    if (!best || t < best->t) {
      const Vec3 point = ray.at(t);
      const Vec3 g = surface.generator[i] + s * (surface.generator[i + 1] - surface.generator[i]);
      best = SurfaceHit{t, static_cast<int>(i), s, surface.direction.dot(point - g), point};
    }
  }
  return best;
}

}  // namespace skein::geometry
