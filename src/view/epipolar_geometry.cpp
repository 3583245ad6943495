#include "skein/view/epipolar_geometry.h"

#include "skein/error.h"
#include "skein/geometry/slab_clip.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace skein::view {

Mat34 pixelProjection(const Camera& camera) {
  const Vec3 f = camera.forward();
  const Vec3 r = camera.right();
  const Vec3 u = r.cross(f);
  const double halfW = 0.5 * camera.width;
  const double halfH = 0.5 * camera.height;
  Mat34 p = Mat34::Zero();
  if (camera.projection == Projection::Perspective) {
    const double ty = std::tan(0.5 * camera.fovYDeg * std::numbers::pi / 180.0);
    const Vec3 row0 = halfW * (r / (ty * camera.aspect()) + f);
    const Vec3 row1 = halfH * (f - u / ty);
    p.block<1, 3>(0, 0) = row0.transpose();
    p.block<1, 3>(1, 0) = row1.transpose();
    p.block<1, 3>(2, 0) = f.transpose();
    p(0, 3) = -row0.dot(camera.eye);
    p(1, 3) = -row1.dot(camera.eye);
    p(2, 3) = -f.dot(camera.eye);
  } else {
    const double halfHeight = 0.5 * camera.orthoHeight;
    const Vec3 row0 = halfW * r / (halfHeight * camera.aspect());
    const Vec3 row1 = -halfH * u / halfHeight;
    p.block<1, 3>(0, 0) = row0.transpose();
    p.block<1, 3>(1, 0) = row1.transpose();
    p(0, 3) = halfW - row0.dot(camera.eye);
    p(1, 3) = halfH - row1.dot(camera.eye);
    p(2, 3) = 1.0;
  }
  return p;
}

Vec4 cameraCentre(const Camera& camera) {
  if (camera.projection == Projection::Perspective) {
    return {camera.eye.x(), camera.eye.y(), camera.eye.z(), 1.0};
  }
  const Vec3 f = camera.forward();
  return {f.x(), f.y(), f.z(), 0.0};
}

Vec3 ImageLine::coefficients() const {
  const Vec2 n(-direction.y(), direction.x());
  return {n.x(), n.y(), -n.dot(point)};
}

std::optional<ImageLine> lineThrough(const Vec3& p, const Vec3& q) {
  const Vec3 l = p.cross(q);
  const double nl = l.head<2>().norm();
  if (!(nl > 1e-12 * std::max(1e-300, p.norm() * q.norm()))) {
    return std::nullopt;
  }
  const Vec3 unit = l / nl;
  ImageLine line;
  line.direction = Vec2(unit.y(), -unit.x());
  line.point = -unit.z() * unit.head<2>();
  return line;
}

std::optional<Vec2> vanishingPoint(const Camera& camera, const Vec3& direction) {
  const Vec3 v = pixelProjection(camera) * Vec4(direction.x(), direction.y(), direction.z(), 0.0);
  // At infinity when w is negligible next to the pixel coordinates it would divide.
  if (!(std::abs(v.z()) * 1e9 > v.head<2>().norm())) {
    return std::nullopt;
  }
  return Vec2(v.x() / v.z(), v.y() / v.z());
}

ImageLine imageOfLine(const Camera& camera, const geometry::Ray& ray) {
  const Mat34 p = pixelProjection(camera);
  const Vec3 a = p * Vec4(ray.origin.x(), ray.origin.y(), ray.origin.z(), 1.0);
  const Vec3 b = p * Vec4(ray.direction.x(), ray.direction.y(), ray.direction.z(), 0.0);
  const auto line = lineThrough(a, b);
  if (!line) {
    throw InputError(
        "image of a 3D line: expected a line, found a single point (the line passes through the "
        "eye or runs along the orthographic view direction)");
  }
  return *line;
}

std::optional<std::array<Vec2, 2>> clipToViewport(const ImageLine& line, int width, int height) {
  const auto inside = geometry::clipLineToBox<2>(
      line.point, line.direction, Vec2::Zero(),
      Vec2(static_cast<double>(width), static_cast<double>(height)),
      -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  if (!inside) {
    return std::nullopt;
  }
  return std::array<Vec2, 2>{line.point + inside->first * line.direction,
                             line.point + inside->second * line.direction};
}

}  // namespace skein::view
