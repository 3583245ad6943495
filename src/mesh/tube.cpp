#include "skein/mesh/tube.h"

#include "skein/error.h"

#include <cmath>
#include <numbers>
#include <string>

namespace skein::mesh {

namespace {

// A unit vector perpendicular to unit `t`.
Vec3 anyPerpendicular(const Vec3& t) {
  const Vec3 axis = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return t.cross(axis).normalized();
}

}  // namespace

TriangleMesh tube(const Polyline3& centerline, const TubeOptions& options) {
  if (!std::isfinite(options.radius) || options.radius <= 0.0) {
    throw InputError("tube: radius: expected a finite value > 0, found " +
                     std::to_string(options.radius));
  }
  if (options.sides < 3) {
    throw InputError("tube: sides: expected >= 3, found " + std::to_string(options.sides));
  }
  Polyline3 pts;
  for (std::size_t i = 0; i < centerline.size(); ++i) {
    if (!centerline[i].allFinite()) {
      throw InputError("tube: point " + std::to_string(i) + ": expected finite coordinates");
    }
    if (pts.empty() || (centerline[i] - pts.back()).norm() > 1e-12) {
      pts.push_back(centerline[i]);
    }
  }
  const bool closed = options.closed && pts.size() >= 3;
  if (closed && (pts.front() - pts.back()).norm() <= 1e-12) {
    pts.pop_back();
  }
  if (pts.size() < 2) {
    throw InputError("tube: expected at least 2 distinct points, found " +
                     std::to_string(pts.size()));
  }
  const std::size_t n = pts.size();
  const auto sides = static_cast<std::size_t>(options.sides);
  // Tangents: the average of the neighbouring edge directions.
  std::vector<Vec3> tangents(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool hasPrev = closed || i > 0;
    const bool hasNext = closed || i + 1 < n;
    Vec3 t = Vec3::Zero();
    if (hasPrev) {
      t += (pts[i] - pts[(i + n - 1) % n]).normalized();
    }
    if (hasNext) {
      t += (pts[(i + 1) % n] - pts[i]).normalized();
    }
    if (t.norm() < 1e-9) {  // a reversal: use the incoming edge
      t = hasPrev ? Vec3(pts[i] - pts[(i + n - 1) % n]) : Vec3(pts[(i + 1) % n] - pts[i]);
    }
    tangents[i] = t.normalized();
  }
  // Parallel transport of the normal along the tangents.
  std::vector<Vec3> normals(n);
  normals[0] = anyPerpendicular(tangents[0]);
  for (std::size_t i = 1; i < n; ++i) {
    const Vec3 projected = normals[i - 1] - normals[i - 1].dot(tangents[i]) * tangents[i];
    normals[i] =
        projected.norm() > 1e-9 ? Vec3(projected.normalized()) : anyPerpendicular(tangents[i]);
  }
  TriangleMesh out;
  out.vertices.reserve(n * sides + 2);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 b = tangents[i].cross(normals[i]);
    for (std::size_t k = 0; k < sides; ++k) {
      const double a = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(sides);
      out.vertices.emplace_back(pts[i] +
                                options.radius * (std::cos(a) * normals[i] + std::sin(a) * b));
    }
  }
  const auto index = [&](std::size_t ring, std::size_t k) {
    return static_cast<int>((ring % n) * sides + (k % sides));
  };
  const std::size_t rings = closed ? n : n - 1;
  for (std::size_t i = 0; i < rings; ++i) {
    for (std::size_t k = 0; k < sides; ++k) {
      // (cos, sin) runs counter-clockwise about the tangent, so this winding faces outwards.
      out.triangles.emplace_back(index(i, k), index(i, k + 1), index(i + 1, k + 1));
      out.triangles.emplace_back(index(i, k), index(i + 1, k + 1), index(i + 1, k));
    }
  }
  if (!closed) {
    const int first = static_cast<int>(out.vertices.size());
    out.vertices.push_back(pts.front());
    const int last = static_cast<int>(out.vertices.size());
    out.vertices.push_back(pts.back());
    for (std::size_t k = 0; k < sides; ++k) {
      out.triangles.emplace_back(first, index(0, k + 1), index(0, k));
      out.triangles.emplace_back(last, index(n - 1, k), index(n - 1, k + 1));
    }
  }
  return out;
}

}  // namespace skein::mesh
