#include "skein/tools/solid/surface_pick.h"

#include <cmath>
#include <limits>

namespace skein::tools::solid {
namespace {

// Moeller-Trumbore: the ray parameter where it crosses triangle abc, or a negative number.
double crossing(const geometry::Ray& ray, const Vec3& a, const Vec3& b, const Vec3& c) {
  constexpr double kParallel = 1e-14;
  const Vec3 e1 = b - a;
  const Vec3 e2 = c - a;
  const Vec3 p = ray.direction.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < kParallel) {
    return -1.0;
  }
  const Vec3 s = ray.origin - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) {
    return -1.0;
  }
  const Vec3 q = s.cross(e1);
  const double v = ray.direction.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) {
    return -1.0;
  }
  return e2.dot(q) / det;
}

}  // namespace

std::optional<SurfaceHit> surfaceHit(const document::Document& doc, const view::Camera& camera,
                                     const Vec2& pixel) {
  const geometry::Ray ray = camera.rayThroughPixel(pixel);
  std::optional<SurfaceHit> hit;
  for (const document::Layer& layer : doc.layers) {
    for (const document::Surface& s : layer.surfaces) {
      for (const Vec3i& t : s.triangles) {
        const Vec3& a = s.vertices[static_cast<std::size_t>(t[0])];
        const Vec3& b = s.vertices[static_cast<std::size_t>(t[1])];
        const Vec3& c = s.vertices[static_cast<std::size_t>(t[2])];
        const double at = crossing(ray, a, b, c);
        if (at >= 0.0 && (!hit || at < hit->t)) {
          hit = SurfaceHit{s.id, ray.at(at), (b - a).cross(c - a).normalized(), at};
        }
      }
    }
  }
  return hit;
}

std::optional<document::Id> surfaceAt(const document::Document& doc, const view::Camera& camera,
                                      const Vec2& pixel) {
  const std::optional<SurfaceHit> hit = surfaceHit(doc, camera, pixel);
  return hit ? std::optional<document::Id>(hit->id) : std::nullopt;
}

}  // namespace skein::tools::solid
