#include "skein/view/paper_view.h"

#include "skein/error.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace skein::view {
namespace {

// Screen coordinates with y up, relative to the viewport's centre.
Vec2 toMath(const PaperView& view, const Vec2& pixel) {
  return {pixel.x() - 0.5 * view.width, 0.5 * view.height - pixel.y()};
}

Vec2 fromMath(const PaperView& view, const Vec2& u) {
  return {0.5 * view.width + u.x(), 0.5 * view.height - u.y()};
}

Vec2 rotate(const Vec2& v, double radians) {
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// The view with `angle` and `scale` whose pixel `pixel` shows page point `page`.
PaperView placed(const PaperView& view, double angle, double scale, const Vec2& page,
                 const Vec2& pixel) {
  PaperView out = view;
  out.angle = wrapAngle(angle);
  out.scale = scale;
  out.centre = page - rotate(toMath(view, pixel), -out.angle) / scale;
  return out;
}

}  // namespace

double wrapAngle(double radians) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double a = std::fmod(radians, kTwoPi);
  if (a <= -std::numbers::pi) {
    a += kTwoPi;
  } else if (a > std::numbers::pi) {
    a -= kTwoPi;
  }
  return a;
}

void PaperView::validate() const {
  if (!centre.allFinite()) {
    throw InputError("paper view: centre: expected finite page coordinates");
  }
  if (!std::isfinite(scale) || scale <= 0.0) {
    throw InputError("paper view: scale: expected pixels per page unit > 0, found " +
                     std::to_string(scale));
  }
  if (!std::isfinite(angle)) {
    throw InputError("paper view: angle: expected a finite angle");
  }
  if (width <= 0 || height <= 0) {
    throw InputError("paper view: viewport: expected a non-empty viewport, found " +
                     std::to_string(width) + " x " + std::to_string(height));
  }
}

Camera paperCamera(const PaperView& view, const PaperNavigationOptions& options) {
  view.validate();
  Camera c;
  c.projection = Projection::Orthographic;
  c.eye = {view.centre.x(), view.centre.y(), options.eyeHeight};
  c.target = {view.centre.x(), view.centre.y(), 0.0};
  // The page direction that appears straight up: +y turned back by the page's angle.
  c.up = {std::sin(view.angle), std::cos(view.angle), 0.0};
  c.orthoHeight = view.height / view.scale;
  c.width = view.width;
  c.height = view.height;
  c.validate();
  return c;
}

bool isPaperCamera(const Camera& camera) {
  return camera.projection == Projection::Orthographic &&
         (camera.forward() - Vec3(0.0, 0.0, -1.0)).norm() < 1e-9;
}

PaperView paperViewOf(const Camera& camera) {
  camera.validate();
  if (!isPaperCamera(camera)) {
    throw InputError(
        "camera: expected an orthographic camera looking down -z at the page, found a " +
        std::string(camera.projection == Projection::Orthographic ? "orthographic"
                                                                  : "perspective") +
        " camera looking along (" + std::to_string(camera.forward().x()) + ", " +
        std::to_string(camera.forward().y()) + ", " + std::to_string(camera.forward().z()) + ")");
  }
  const Vec3 up = camera.trueUp();
  PaperView v;
  v.centre = {camera.eye.x(), camera.eye.y()};
  v.scale = camera.height / camera.orthoHeight;
  v.angle = std::atan2(up.x(), up.y());
  v.width = camera.width;
  v.height = camera.height;
  return v;
}

Vec2 pageToPixel(const PaperView& view, const Vec2& page) {
  return fromMath(view, view.scale * rotate(page - view.centre, view.angle));
}

Vec2 pixelToPage(const PaperView& view, const Vec2& pixel) {
  return view.centre + rotate(toMath(view, pixel), -view.angle) / view.scale;
}

Vec2 pinPixel(int width, int height, const PaperNavigationOptions& options) {
  return {options.pinFraction.x() * width, options.pinFraction.y() * height};
}

PaperView zoomRotateAboutPin(const PaperView& view, const Vec2& pinPx, const Vec2& fromPixel,
                             const Vec2& toPixel, const PaperNavigationOptions& options) {
  // Pointer offsets from the pin with y up, so that angles are counter-clockwise as seen.
  const Vec2 d0(fromPixel.x() - pinPx.x(), pinPx.y() - fromPixel.y());
  const Vec2 d1(toPixel.x() - pinPx.x(), pinPx.y() - toPixel.y());
  if (d0.norm() < options.minPinDistancePx || d1.norm() < options.minPinDistancePx) {
    return view;
  }
  const double swept = std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1));
  const double scale =
      std::clamp(view.scale * d1.norm() / d0.norm(), options.minScale, options.maxScale);
  return placed(view, view.angle + swept, scale, pixelToPage(view, pinPx), pinPx);
}

PaperView rotateAboutPixel(const PaperView& view, const Vec2& pivotPx, double radians) {
  return placed(view, view.angle + radians, view.scale, pixelToPage(view, pivotPx), pivotPx);
}

PaperView zoomAboutPixel(const PaperView& view, const Vec2& pivotPx, double factor,
                         const PaperNavigationOptions& options) {
  const double scale = std::clamp(view.scale * factor, options.minScale, options.maxScale);
  return placed(view, view.angle, scale, pixelToPage(view, pivotPx), pivotPx);
}

PaperView panPaper(const PaperView& view, double dxPixels, double dyPixels) {
  PaperView out = view;
  out.centre = view.centre - rotate(Vec2(dxPixels, -dyPixels), -view.angle) / view.scale;
  return out;
}

PaperView interpolatePaperView(const PaperView& a, const PaperView& b, const Vec2& pivotPx,
                               double t) {
  t = std::clamp(t, 0.0, 1.0);
  const Vec2 page = pixelToPage(b, pivotPx);
  const Vec2 start = pageToPixel(a, page);
  const double angle = a.angle + t * wrapAngle(b.angle - a.angle);
  const double scale = std::exp((1.0 - t) * std::log(a.scale) + t * std::log(b.scale));
  PaperView frame = b;
  return placed(frame, angle, scale, page, (1.0 - t) * start + t * pivotPx);
}

std::vector<Vec2> transferPaperPixels(const Camera& from, const Camera& to,
                                      const std::vector<Vec2>& pixels) {
  const PaperView a = paperViewOf(from);
  const PaperView b = paperViewOf(to);
  std::vector<Vec2> out;
  out.reserve(pixels.size());
  for (const Vec2& p : pixels) {
    out.push_back(pageToPixel(b, pixelToPage(a, p)));
  }
  return out;
}

std::array<Vec2, 3> orientationIndicator(const PaperView& view, const Vec2& centrePx,
                                         double sizePx) {
  // The page's +y on screen, in pixels (y down).
  const Vec2 up(-std::sin(view.angle), -std::cos(view.angle));
  const Vec2 side(-up.y(), up.x());
  return {centrePx + 0.6 * sizePx * up, centrePx - 0.4 * sizePx * up + 0.35 * sizePx * side,
          centrePx - 0.4 * sizePx * up - 0.35 * sizePx * side};
}

}  // namespace skein::view
