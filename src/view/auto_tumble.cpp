#include "skein/view/auto_tumble.h"

#include "skein/error.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace skein::view {
namespace {

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

double evaluate(const std::function<double(const Camera&)>& f, const Camera& c) {
  const double s = f(c);
  if (!std::isfinite(s)) {
    throw InputError("auto-tumble: expected a finite sketchability, found " + std::to_string(s));
  }
  return s;
}

}  // namespace

Camera tumbleAboutTarget(const Camera& camera, const Vec3& axis, double angleDeg) {
  const Eigen::AngleAxisd turn(radians(angleDeg), axis.normalized());
  Camera out = camera;
  out.eye = camera.target + turn * (camera.eye - camera.target);
  out.up = turn * camera.up;
  return out;
}

AutoTumblePath autoTumble(const Camera& start,
                          const std::function<double(const Camera&)>& sketchability,
                          const AutoTumbleOptions& options) {
  start.validate();
  if (!(options.stepDeg > 0.0) || !(options.probeDeg > 0.0) || options.maxSteps < 0) {
    throw InputError("auto-tumble: expected positive stepDeg and probeDeg and maxSteps >= 0");
  }
  AutoTumblePath path;
  Camera current = start;
  double s = evaluate(sketchability, current);
  path.startSketchability = s;
  for (int step = 0; step < options.maxSteps && !(s > options.targetSketchability); ++step) {
    const Vec3 up = current.trueUp();
    const Vec3 right = current.right();
    // Sketchability at +-probe turns about each axis.
    const std::array<Vec3, 2> axes{up, right};
    std::array<double, 4> probes{};
    for (std::size_t k = 0; k < 2; ++k) {
      probes[2 * k] =
          evaluate(sketchability, tumbleAboutTarget(current, axes[k], options.probeDeg));
      probes[2 * k + 1] =
          evaluate(sketchability, tumbleAboutTarget(current, axes[k], -options.probeDeg));
    }
    const Vec2 gradient(probes[0] - probes[1], probes[2] - probes[3]);
    Vec3 axis;
    if (gradient.norm() > 1e-12) {
      axis = gradient.x() * up + gradient.y() * right;
    } else {
      // A flat (symmetric) point: take the best single probe, first in order on ties.
      std::size_t best = 0;
      for (std::size_t k = 1; k < 4; ++k) {
        if (probes[k] > probes[best]) {
          best = k;
        }
      }
      axis = (best % 2 == 0 ? 1.0 : -1.0) * axes[best / 2];
    }
    const Camera next = tumbleAboutTarget(current, axis, options.stepDeg);
    const double sNext = evaluate(sketchability, next);
    if (!(sNext > s + options.minGain)) {
      break;  // no progress: a local maximum within one step
    }
    path.cameras.push_back(next);
    current = next;
    s = sNext;
  }
  path.finalSketchability = s;
  path.reached = s > options.targetSketchability;
  return path;
}

}  // namespace skein::view
