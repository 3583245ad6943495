#include "skein/geometry/surface_crossings.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace skein::geometry {
namespace {

void addCrossing(std::vector<CurveCrossing>& out, int curve, int segment, double u,
                 const Polyline3& poly) {
  const auto i = static_cast<std::size_t>(segment);
  const Vec3 p = poly[i] + u * (poly[i + 1] - poly[i]);
  if (!out.empty() && out.back().curve == curve && (out.back().point - p).norm() < 1e-12) {
    return;  // the same point from the next segment
  }
  out.push_back({curve, segment, u, p});
}

// The plane orthogonal to unit d: coordinates along two unit vectors orthogonal to it.
struct AcrossDirection {
  Vec3 b1;
  Vec3 b2;
  explicit AcrossDirection(const Vec3& d) {
    const Vec3 seed = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    b1 = d.cross(seed).normalized();
    b2 = d.cross(b1);
  }
  Vec2 operator()(const Vec3& p) const { return {b1.dot(p), b2.dot(p)}; }
};

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

bool liesOn(const Polyline3& curve, const Plane& plane, double tolerance) {
  return !curve.empty() && std::all_of(curve.begin(), curve.end(), [&](const Vec3& p) {
    return std::abs(plane.signedDistance(p)) <= tolerance;
  });
}

bool liesOn(const Polyline3& curve, const ExtrudedSurface& surface, double tolerance) {
  const AcrossDirection flat(surface.direction);
  std::vector<Vec2> gen;
  gen.reserve(surface.generator.size());
  for (const Vec3& p : surface.generator) {
    gen.push_back(flat(p));
  }
  return !curve.empty() && std::all_of(curve.begin(), curve.end(), [&](const Vec3& p) {
    const Vec2 q = flat(p);
    for (std::size_t k = 0; k + 1 < gen.size(); ++k) {
      if (distanceToSegment(q, gen[k], gen[k + 1]) <= tolerance) {
        return true;
      }
    }
    return gen.size() == 1 && (q - gen[0]).norm() <= tolerance;
  });
}

std::vector<CurveCrossing> crossings(const std::vector<Polyline3>& curves, const Plane& plane) {
  std::vector<CurveCrossing> out;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const Polyline3& poly = curves[c];
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
      const double d0 = plane.signedDistance(poly[i]);
      const double d1 = plane.signedDistance(poly[i + 1]);
      // Zero counts as negative: a pass through a vertex on the plane is one crossing.
      if ((d0 > 0.0) == (d1 > 0.0)) {
        continue;
      }
      const double u = d0 == d1 ? 0.0 : std::clamp(d0 / (d0 - d1), 0.0, 1.0);
      addCrossing(out, static_cast<int>(c), static_cast<int>(i), u, poly);
    }
  }
  return out;
}

std::vector<CurveCrossing> crossings(const std::vector<Polyline3>& curves,
                                     const ExtrudedSurface& surface) {
  const Vec3& d = surface.direction;
  const Vec3 seed = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 b1 = d.cross(seed).normalized();
  const Vec3 b2 = d.cross(b1);
  const auto flat = [&](const Vec3& p) { return Vec2(b1.dot(p), b2.dot(p)); };
  std::vector<Vec2> gen;
  gen.reserve(surface.generator.size());
  for (const Vec3& p : surface.generator) {
    gen.push_back(flat(p));
  }
  std::vector<CurveCrossing> out;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const Polyline3& poly = curves[c];
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
      const Vec2 p = flat(poly[i]);
      const Vec2 pq = flat(poly[i + 1]) - p;
      const bool lastSegment = i + 2 == poly.size();
      std::vector<double> hits;
      for (std::size_t k = 0; k + 1 < gen.size(); ++k) {
        const Vec2 ab = gen[k + 1] - gen[k];
        const double det = cross2(pq, ab);
        if (std::abs(det) < 1e-14 * std::max(1.0, pq.norm() * ab.norm())) {
          continue;  // parallel or degenerate: runs inside the surface or never meets it
        }
        const Vec2 pa = gen[k] - p;
        const double u = cross2(pa, ab) / det;  // along the curve segment
        const double s = cross2(pa, pq) / det;  // along the generator segment
        // Half-open along the curve (the next segment reports its start) except at its end.
        if (u < 0.0 || u > 1.0 || (u == 1.0 && !lastSegment) || s < 0.0 || s > 1.0) {
          continue;
        }
        hits.push_back(u);
      }
      std::sort(hits.begin(), hits.end());
      for (const double u : hits) {
        addCrossing(out, static_cast<int>(c), static_cast<int>(i), u, poly);
      }
    }
  }
  return out;
}

}  // namespace skein::geometry
