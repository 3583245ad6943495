#include "skein/view/navigation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skein::view {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Camera coordinates (x right, y true up, z towards the viewer) to a world direction.
Vec3 cameraToWorld(const Camera& camera, const Vec3& v) {
  return v.x() * camera.right() + v.y() * camera.trueUp() - v.z() * camera.forward();
}

}  // namespace

Camera orbit(const Camera& camera, double dxPixels, double dyPixels,
             const NavigationOptions& options) {
  const Vec3 up = camera.up.normalized();
  Vec3 offset = camera.eye - camera.target;
  // Yaw about the world up axis; dragging right turns the scene right (the eye moves left).
  offset = Eigen::AngleAxisd(-dxPixels * options.orbitDegreesPerPixel * kDegree, up) * offset;
  // Pitch about the camera's right axis, clamped away from the poles.
  const double radius = offset.norm();
  const double pitch = std::asin(std::clamp(offset.normalized().dot(up), -1.0, 1.0));
  const double limit = (90.0 - options.minPitchDegrees) * kDegree;
  const double target =
      std::clamp(pitch + dyPixels * options.orbitDegreesPerPixel * kDegree, -limit, limit);
  const Vec3 right = up.cross(offset).normalized();
  offset = Eigen::AngleAxisd(-(target - pitch), right) * offset;
  Camera out = camera;
  out.eye = camera.target + offset.normalized() * radius;
  return out;
}

Vec3 trackballPoint(const Camera& camera, const Vec2& pixel, const NavigationOptions& options) {
  const double radius =
      std::max(options.trackballRadius, 1e-6) * 0.5 * std::min(camera.width, camera.height);
  const double x = (pixel.x() - 0.5 * camera.width) / radius;
  const double y = -(pixel.y() - 0.5 * camera.height) / radius;
  const double d2 = x * x + y * y;
  const double z = d2 <= 0.5 ? std::sqrt(1.0 - d2) : 0.5 / std::sqrt(d2);
  return {x, y, z};
}

Camera trackball(const Camera& camera, const Vec2& fromPixel, const Vec2& toPixel,
                 const NavigationOptions& options) {
  const Vec3 p0 = trackballPoint(camera, fromPixel, options);
  const Vec3 p1 = trackballPoint(camera, toPixel, options);
  const Vec3 axis = p0.cross(p1);
  const double angle = std::atan2(axis.norm(), p0.dot(p1));
  if (!(axis.norm() > 1e-15) || !std::isfinite(angle)) {
    return camera;
  }
  // The scene turns by +angle about the axis; the camera by -angle about the target.
  const Eigen::AngleAxisd turn(-angle, cameraToWorld(camera, axis.normalized()));
  Camera out = camera;
  out.eye = camera.target + turn * (camera.eye - camera.target);
  out.up = turn * camera.trueUp();
  return out;
}

Camera dollyZoom(const Camera& camera, double fovYDeg, const NavigationOptions& options) {
  if (camera.projection == Projection::Orthographic || !std::isfinite(fovYDeg)) {
    return camera;
  }
  const double fov = std::clamp(fovYDeg, options.minFovDeg, options.maxFovDeg);
  const double distance = (camera.target - camera.eye).norm();
  const double kept = distance * std::tan(0.5 * camera.fovYDeg * kDegree);
  Camera out = camera;
  out.fovYDeg = fov;
  out.eye = camera.target - camera.forward() * (kept / std::tan(0.5 * fov * kDegree));
  return out;
}

Camera dollyZoomDrag(const Camera& camera, double dyPixels, const NavigationOptions& options) {
  return dollyZoom(camera, camera.fovYDeg * std::exp(-options.dollyZoomPerPixel * dyPixels),
                   options);
}

Camera pan(const Camera& camera, double dxPixels, double dyPixels) {
  const double size = camera.pixelSizeAt((camera.target - camera.eye).norm());
  const Vec3 shift = (-dxPixels * camera.right() + dyPixels * camera.trueUp()) * size;
  Camera out = camera;
  out.eye += shift;
  out.target += shift;
  return out;
}

Camera dolly(const Camera& camera, double steps, const NavigationOptions& options) {
  // Bounded, so that no amount of scrolling makes the camera degenerate.
  const double factor = std::clamp(std::pow(options.zoomPerStep, steps), 1e-3, 1e3);
  Camera out = camera;
  if (camera.projection == Projection::Orthographic) {
    out.orthoHeight = std::clamp(camera.orthoHeight * factor, 1e-6, 1e9);
  } else {
    const Vec3 offset = camera.eye - camera.target;
    const double distance = std::clamp(offset.norm() * factor, 1e-6, 1e9);
    out.eye = camera.target + offset.normalized() * distance;
  }
  return out;
}

}  // namespace skein::view
