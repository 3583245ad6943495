#include "skein/tools/gestures/axis_widget.h"

#include "skein/error.h"
#include "skein/geometry/plane.h"
#include "skein/view/sketchability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace skein::tools::gestures {
namespace {

std::string formatNumbers(const char* format, double a, double b = 0.0, double c = 0.0) {
  std::array<char, 160> buffer{};
  std::snprintf(buffer.data(), buffer.size(), format, a, b, c);
  return buffer.data();
}

// Distance from p to the segment a-b.
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

bool inFront(const view::Camera& camera, const Vec3& p) {
  return camera.projection == view::Projection::Orthographic || camera.viewDepth(p) > 0.0;
}

}  // namespace

AxisWidgetImage axisWidgetImage(const view::Camera& camera, const Vec3& origin,
                                const AxisWidgetOptions& options) {
  if (!origin.allFinite()) {
    throw InputError("axis widget: the origin is not finite");
  }
  if (!(options.axisLengthPx > 0.0) || !(options.originRadiusPx > 0.0) ||
      !(options.minAxisImagePx >= 0.0)) {
    throw InputError("axis widget: axisLengthPx and originRadiusPx must be positive");
  }
  AxisWidgetImage w;
  w.origin = origin;
  for (int k = 0; k < 3; ++k) {
    w.axes.at(k).axis = static_cast<geometry::Axis>(k);
  }
  if (!inFront(camera, origin)) {
    return w;  // not visible
  }
  w.visible = true;
  w.originPx = camera.project(origin).head<2>();
  w.worldLength = options.axisLengthPx * camera.pixelSizeAt(camera.viewDepth(origin));
  for (AxisImage& a : w.axes) {
    const Vec3 tip = origin + w.worldLength * geometry::axisVector(a.axis);
    a.start = w.originPx;
    a.visible = inFront(camera, tip);
    a.end = a.visible ? Vec2(camera.project(tip).head<2>()) : w.originPx;
  }
  return w;
}

std::array<std::pair<Vec3, Vec3>, 3> axisWidgetSegments(const AxisWidgetImage& widget) {
  std::array<std::pair<Vec3, Vec3>, 3> out;
  for (int k = 0; k < 3; ++k) {
    const Vec3 d = geometry::axisVector(static_cast<geometry::Axis>(k));
    out.at(k) = {widget.origin, widget.origin + widget.worldLength * d};
  }
  return out;
}

std::optional<std::pair<double, double>> segmentCrossing(const Vec2& a0, const Vec2& a1,
                                                         const Vec2& b0, const Vec2& b1) {
  const Vec2 r = a1 - a0;
  const Vec2 s = b1 - b0;
  const double denom = r.x() * s.y() - r.y() * s.x();
  if (std::abs(denom) <= 1e-12 * r.norm() * s.norm() || denom == 0.0) {
    return std::nullopt;
  }
  const Vec2 q = b0 - a0;
  const double t = (q.x() * s.y() - q.y() * s.x()) / denom;  // on a
  const double u = (q.x() * r.y() - q.y() * r.x()) / denom;  // on b
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) {
    return std::nullopt;
  }
  return std::pair{t, u};
}

WidgetChoice classifySpan(const view::Camera& camera, const AxisWidgetImage& widget,
                          const Vec2& start, const Vec2& end,
                          const AxisWidgetOptions& /*options*/) {
  WidgetChoice c;
  if (!widget.visible) {
    c.reason = "the widget is behind the eye";
    return c;
  }
  std::vector<geometry::Axis> crossed;
  for (const AxisImage& a : widget.axes) {
    if (a.visible && a.lengthPx() > 0.0 && segmentCrossing(start, end, a.start, a.end)) {
      crossed.push_back(a.axis);
    }
  }
  if (crossed.size() < 2) {
    c.reason = "the span crosses " + std::to_string(crossed.size()) + " of the widget's axes";
    return c;
  }
  c.kind = WidgetChoiceKind::OrthoPlane;
  if (crossed.size() == 2) {
    // The normal is the axis not crossed: 0 + 1 + 2 = 3.
    c.axis = static_cast<geometry::Axis>(3 - static_cast<int>(crossed[0]) -
                                         static_cast<int>(crossed[1]));
    c.reason = "the span crosses the " + geometry::axisName(crossed[0]) + " and " +
               geometry::axisName(crossed[1]) + " axes";
    return c;
  }
  // All three: the plane that faces the view most.
  double best = -1.0;
  for (int k = 0; k < 3; ++k) {
    const auto axis = static_cast<geometry::Axis>(k);
    const double s = view::orthoPlaneSketchability(
        camera, geometry::Plane{widget.origin, geometry::axisVector(axis)});
    if (s > best) {
      best = s;
      c.axis = axis;
    }
  }
  c.reason = "the span crosses all three axes: the plane normal to " + geometry::axisName(c.axis) +
             formatNumbers(" faces the view most (sketchability %.2f)", best);
  return c;
}

WidgetChoice classifyFlick(const view::Camera& camera, const AxisWidgetImage& widget,
                           const Vec2& start, const Vec2& end, const AxisWidgetOptions& options) {
  WidgetChoice c;
  if (!widget.visible) {
    c.reason = "the widget is behind the eye";
    return c;
  }
  const Vec2 chord = end - start;
  if (!(chord.norm() > 0.0)) {
    c.reason = "the flick has no direction";
    return c;
  }
  const double reach = distanceToSegment(widget.originPx, start, end);
  if (reach > options.axisLengthPx) {
    c.reason = formatNumbers("the flick passes %.1f px from the widget (at most %.1f)", reach,
                             options.axisLengthPx);
    return c;
  }
  const Vec2 u = chord.normalized();
  double bestDeg = 180.0;
  std::optional<geometry::Axis> along;
  for (const AxisImage& a : widget.axes) {
    if (!a.visible || a.lengthPx() < options.minAxisImagePx) {
      continue;  // seen end-on: its image has no reliable direction
    }
    const double cosine = std::min(1.0, std::abs(u.dot((a.end - a.start).normalized())));
    const double deg = std::acos(cosine) * 180.0 / std::numbers::pi;
    if (deg < bestDeg) {
      bestDeg = deg;
      along = a.axis;
    }
  }
  if (along && bestDeg <= options.flickAxisToleranceDeg) {
    c.kind = WidgetChoiceKind::OrthoExtrude;
    c.axis = *along;
    c.reason =
        "the flick is along the " + geometry::axisName(*along) +
        formatNumbers(" axis (%.1f deg off, at most %.1f)", bestDeg, options.flickAxisToleranceDeg);
    return c;
  }
  const double fromOrigin = (start - widget.originPx).norm();
  if (fromOrigin <= options.originRadiusPx) {
    c.kind = WidgetChoiceKind::ObliqueExtrude;
    c.direction = liftedDirection(camera, start, end, widget.origin);
    c.reason = formatNumbers(
        "the flick starts at the widget's origin (%.1f px) and is %.1f deg off the "
        "nearest axis",
        fromOrigin, bestDeg);
    return c;
  }
  c.reason = formatNumbers(
      "the flick is %.1f deg off the nearest axis (at most %.1f) and starts %.1f px "
      "from the origin",
      bestDeg, options.flickAxisToleranceDeg, fromOrigin);
  return c;
}

Vec3 liftedDirection(const view::Camera& camera, const Vec2& start, const Vec2& end,
                     const Vec3& depthPoint) {
  if (!((end - start).norm() > 0.0)) {
    throw InputError("lifted direction: the motion has no length");
  }
  if (!inFront(camera, depthPoint)) {
    throw InputError("lifted direction: the depth point is behind the eye");
  }
  const double depth = camera.viewDepth(depthPoint);
  return (camera.unproject(end, depth) - camera.unproject(start, depth)).normalized();
}

}  // namespace skein::tools::gestures
