#pragma once
// Paper navigation (ILoveSketch, Fig. 7): the 2D view of a sheet of paper on the page plane
// (world z = 0, page x and y = world x and y, y up), seen by an orthographic camera looking down
// -z. A PaperView is pure 2D: which page point is at the viewport's centre, how many pixels a
// page unit takes, and how far the page is turned on screen. It converts to and from the
// orthographic camera of a camera event. Combined zoom-and-rotation turns and scales the page
// about a pin near the viewport's upper-left corner; pan moves it like a sheet on a desk.
#include "skein/types.h"
#include "skein/view/camera.h"

#include <array>
#include <vector>

namespace skein::view {

struct PaperView {
  Vec2 centre{0.0, 0.0};  // the page point (page units, y up) at the viewport's centre
  double scale = 400.0;   // pixels per page unit, > 0
  double angle = 0.0;     // radians: the page's turn on screen, counter-clockwise as seen
  int width = 1280;       // viewport width, pixels, > 0
  int height = 800;       // viewport height, pixels, > 0
  bool operator==(const PaperView&) const = default;

  // Throws InputError naming the field when a value is not finite, the scale is not positive or
  // the viewport is empty.
  void validate() const;
};

struct PaperNavigationOptions {
  Vec2 pinFraction{0.1, 0.12};    // the pin, as a fraction of the viewport (near the upper left)
  double minPinDistancePx = 8.0;  // drags closer to the pin than this change nothing
  double minScale = 1e-3;         // pixels per page unit: the farthest zoom out
  double maxScale = 1e7;          // the closest zoom in
  double eyeHeight = 100.0;       // world z of the camera's eye above the page (drawing only)
};

// The orthographic camera of a paper view: eye above the page centre at options.eyeHeight,
// looking down -z, its up axis the page direction shown upright, orthoHeight = height / scale.
Camera paperCamera(const PaperView& view, const PaperNavigationOptions& options = {});

// Whether `camera` looks at the page: orthographic, looking down -z (within 1e-9).
bool isPaperCamera(const Camera& camera);

// The paper view of a paper camera (the inverse of paperCamera()). Throws InputError when the
// camera is not orthographic or does not look down -z.
PaperView paperViewOf(const Camera& camera);

// The pixel (y down) at which page point `page` appears.
Vec2 pageToPixel(const PaperView& view, const Vec2& page);

// The page point seen at `pixel`; inverse of pageToPixel().
Vec2 pixelToPage(const PaperView& view, const Vec2& pixel);

// The pin of combined zoom-and-rotation for a viewport, in pixels.
Vec2 pinPixel(int width, int height, const PaperNavigationOptions& options = {});

// Combined zoom-and-rotation (Fig. 7e) for a pointer moving from `fromPixel` to `toPixel`: the
// page is scaled by d1/d0 (the pointer's distances from the pin after and before) within
// [minScale, maxScale] and turned by the angle the pointer swept about the pin, so that the page
// point under the pin stays under it. A pointer within minPinDistancePx of the pin changes
// nothing.
PaperView zoomRotateAboutPin(const PaperView& view, const Vec2& pinPx, const Vec2& fromPixel,
                             const Vec2& toPixel, const PaperNavigationOptions& options = {});

// Turns the page by `radians` (counter-clockwise as seen) about the page point under `pivotPx`,
// which stays where it is.
PaperView rotateAboutPixel(const PaperView& view, const Vec2& pivotPx, double radians);

// Scales the page by `factor` (> 0) about the page point under `pivotPx`, within the options'
// scale limits.
PaperView zoomAboutPixel(const PaperView& view, const Vec2& pivotPx, double factor,
                         const PaperNavigationOptions& options = {});

// Pan (Fig. 7f): the page moves with the pointer by (dx, dy) pixels (y down).
PaperView panPaper(const PaperView& view, double dxPixels, double dyPixels);

// The view `t` of the way (0..1) from `a` to `b` turning about the page point that `pivotPx`
// shows in `b`: angle and log-scale interpolate, and that point moves linearly on screen, so
// an animated turn (the automatic rotation) keeps it still when `a` and `b` share it.
PaperView interpolatePaperView(const PaperView& a, const PaperView& b, const Vec2& pivotPx,
                               double t);

// The paper orientation indicator (Fig. 7e): a triangle centred at `centrePx` of size `sizePx`
// whose tip points where the page's up (+y) points on screen; pixels, tip first.
std::array<Vec2, 3> orientationIndicator(const PaperView& view, const Vec2& centrePx,
                                         double sizePx);

// Pixels of a stroke drawn in paper camera `from` as paper camera `to` sees the same page points
// (for inking across a paper rotation: a wet curve's estimate lives in its camera's pixels).
// Throws InputError when either camera is not a paper camera.
std::vector<Vec2> transferPaperPixels(const Camera& from, const Camera& to,
                                      const std::vector<Vec2>& pixels);

// `radians` wrapped into (-pi, pi].
double wrapAngle(double radians);

}  // namespace skein::view
