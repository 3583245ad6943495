// Paper navigation against hand-computed cases: the page mapping, the camera round trip, the pin
// under combined zoom-and-rotation, pan, and the comfortable rotation of strokes.
#include "skein/error.h"
#include "skein/view/paper_rotation.h"
#include "skein/view/paper_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::view {
namespace {

constexpr double kPi = std::numbers::pi;

void expectNear(const Vec2& a, const Vec2& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x(), b.x(), tol) << a.transpose() << " vs " << b.transpose();
  EXPECT_NEAR(a.y(), b.y(), tol) << a.transpose() << " vs " << b.transpose();
}

PaperView view800(Vec2 centre = {0, 0}, double scale = 100, double angle = 0) {
  PaperView v;
  v.centre = centre;
  v.scale = scale;
  v.angle = angle;
  v.width = 800;
  v.height = 600;
  return v;
}

TEST(PaperView, MapsPagePointsToPixelsByHand) {
  // Upright: page (1, 2) is 100 px right of and 200 px above the centre (400, 300).
  expectNear(pageToPixel(view800(), {1, 2}), {500, 100});
  // Centre (1, 1): the same point is 100 px above the viewport's centre.
  expectNear(pageToPixel(view800({1, 1}), {1, 2}), {400, 200});
  // Turned 90 degrees counter-clockwise: the page's +x points up on screen, +y to the left.
  expectNear(pageToPixel(view800({0, 0}, 100, kPi / 2), {1, 0}), {400, 200});
  expectNear(pageToPixel(view800({0, 0}, 100, kPi / 2), {0, 1}), {300, 300});
  // And back.
  const PaperView v = view800({0.3, -2}, 37, 0.7);
  expectNear(pixelToPage(v, pageToPixel(v, {5, 6})), {5, 6});
}

TEST(PaperView, CameraRoundTripAndProjection) {
  const PaperView v = view800({0.5, -1.5}, 250, 0.6);
  const Camera c = paperCamera(v);
  EXPECT_TRUE(isPaperCamera(c));
  EXPECT_EQ(c.projection, Projection::Orthographic);
  EXPECT_NEAR(c.orthoHeight, 600.0 / 250.0, 1e-12);
  const PaperView back = paperViewOf(c);
  expectNear(back.centre, v.centre, 1e-12);
  EXPECT_NEAR(back.scale, v.scale, 1e-9);
  EXPECT_NEAR(back.angle, v.angle, 1e-12);
  // The camera projects page points where the paper view says they are.
  for (const Vec2& p : {Vec2(0, 0), Vec2(1, 2), Vec2(-3, 0.25)}) {
    const Vec3 px = c.project({p.x(), p.y(), 0.0});
    expectNear(px.head<2>(), pageToPixel(v, p), 1e-7);
  }
}

TEST(PaperView, RefusesCamerasThatDoNotLookAtThePage) {
  Camera persp = Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40, 800, 600);
  EXPECT_FALSE(isPaperCamera(persp));
  EXPECT_THROW(paperViewOf(persp), InputError);
  Camera side = persp;
  side.projection = Projection::Orthographic;
  side.eye = {5, 0, 0};
  EXPECT_THROW(paperViewOf(side), InputError);
  PaperView bad = view800();
  bad.scale = 0;
  EXPECT_THROW(paperCamera(bad), InputError);
}

TEST(PaperView, ZoomRotateKeepsThePinFixedAndFollowsThePointer) {
  const PaperView v = view800({0.2, 0.1}, 100, 0.3);
  const Vec2 pin = pinPixel(v.width, v.height);
  expectNear(pin, {80, 72});
  const Vec2 underPin = pixelToPage(v, pin);
  // The pointer moves from 100 px right of the pin to 200 px above it: zoom x2, turn +90 deg.
  const PaperView z = zoomRotateAboutPin(v, pin, pin + Vec2(100, 0), pin + Vec2(0, -200));
  EXPECT_NEAR(z.scale, 200.0, 1e-9);
  EXPECT_NEAR(z.angle, 0.3 + kPi / 2, 1e-12);
  expectNear(pageToPixel(z, underPin), pin, 1e-9);
  // The page point that was under the pointer is under it again.
  expectNear(pageToPixel(z, pixelToPage(v, pin + Vec2(100, 0))), pin + Vec2(0, -200), 1e-9);
  // Clockwise: from above the pin to its right, same distance: -90 deg, no zoom.
  const PaperView cw = zoomRotateAboutPin(v, pin, pin + Vec2(0, -50), pin + Vec2(50, 0));
  EXPECT_NEAR(cw.scale, 100.0, 1e-9);
  EXPECT_NEAR(cw.angle, 0.3 - kPi / 2, 1e-12);
  // At the pin: nothing changes.
  EXPECT_EQ(zoomRotateAboutPin(v, pin, pin + Vec2(2, 1), pin + Vec2(100, 0)), v);
}

TEST(PaperView, PanMovesThePageWithThePointer) {
  const PaperView v = view800({1, 1}, 50, kPi / 2);
  const Vec2 grabbed = pixelToPage(v, {300, 250});
  const PaperView p = panPaper(v, 40, -30);
  expectNear(pageToPixel(p, grabbed), {340, 220}, 1e-9);
  EXPECT_EQ(p.scale, v.scale);
  EXPECT_EQ(p.angle, v.angle);
  // By hand: turned 90 deg ccw, screen right is page -y. The page moves 50 px = 1 unit right, so
  // the centre shows what was 1 unit to its left: (1, 1) - (0, -1) = (1, 2).
  expectNear(panPaper(v, 50, 0).centre, {1, 2}, 1e-12);
}

TEST(PaperView, RotateZoomAboutAPixelAndInterpolate) {
  const PaperView v = view800({0, 0}, 100, 0);
  const Vec2 pivot(600, 100);
  const Vec2 page = pixelToPage(v, pivot);  // (2, 2)
  expectNear(page, {2, 2});
  const PaperView r = rotateAboutPixel(v, pivot, kPi);
  expectNear(pageToPixel(r, page), pivot, 1e-9);
  // Half a turn about (2, 2): the page origin lands at (4, 4) - i.e. pixel of page (4,4) before.
  expectNear(pageToPixel(r, {0, 0}), pageToPixel(v, {4, 4}), 1e-9);
  const PaperView zoomed = zoomAboutPixel(v, pivot, 3.0);
  EXPECT_NEAR(zoomed.scale, 300, 1e-9);
  expectNear(pageToPixel(zoomed, page), pivot, 1e-9);
  // Halfway: a quarter turn, the pivot's page point still under the pivot.
  const PaperView half = interpolatePaperView(v, r, pivot, 0.5);
  EXPECT_NEAR(std::abs(half.angle), kPi / 2, 1e-12);
  expectNear(pageToPixel(half, page), pivot, 1e-9);
  EXPECT_EQ(interpolatePaperView(v, r, pivot, 1.0).angle, r.angle);
}

TEST(PaperView, OrientationIndicatorPointsAlongThePagesUp) {
  const Vec2 c(700, 60);
  auto tipDirection = [&c](const PaperView& v) {
    return Vec2((orientationIndicator(v, c, 40)[0] - c).normalized());
  };
  expectNear(tipDirection(view800()), {0, -1});                    // upright: straight up
  expectNear(tipDirection(view800({0, 0}, 1, kPi / 2)), {-1, 0});  // quarter turn ccw: left
  expectNear(tipDirection(view800({0, 0}, 1, -kPi / 2)), {1, 0});
}

TEST(PaperView, TransfersPixelsBetweenPaperCameras) {
  const Camera a = paperCamera(view800({0, 0}, 100, 0));
  const Camera b = paperCamera(view800({1, 0}, 200, std::numbers::pi / 2));
  // Page (1, 1): pixel (500, 200) in a; in b it is 200 px above... turned 90 deg ccw, page +y
  // points left on screen: 200 px left of the centre, (200, 300).
  const std::vector<Vec2> moved = transferPaperPixels(a, b, {{500, 200}, {400, 300}});
  expectNear(moved[0], {200, 300}, 1e-9);
  expectNear(moved[1], pageToPixel(view800({1, 0}, 200, std::numbers::pi / 2), {0, 0}), 1e-9);
  EXPECT_THROW(transferPaperPixels(a, Camera{}, {{1, 1}}), InputError);
}

TEST(PaperView, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);
}

// A stroke of n samples along a circular arc (pixels, y down): centre, radius, from/to angles in
// degrees counter-clockwise as seen (screen y up).
std::vector<Vec2> arcPx(const Vec2& centre, double radius, double fromDeg, double toDeg,
                        int n = 60) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double a = (fromDeg + (toDeg - fromDeg) * i / (n - 1)) * kPi / 180;
    out.emplace_back(centre.x() + radius * std::cos(a), centre.y() - radius * std::sin(a));
  }
  return out;
}

std::vector<Vec2> linePx(const Vec2& a, const Vec2& b, int n = 40) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    out.emplace_back(a + (b - a) * i / (n - 1.0));
  }
  return out;
}

double deg(double radians) {
  return radians * 180 / kPi;
}

TEST(PaperRotation, LinesTurnTheLeastWayToTheComfortableAxis) {
  // A horizontal line (0 deg): turn +30 deg to the comfortable 30 deg axis, about its middle.
  const PaperRotation h = comfortableRotation(linePx({100, 500}, {500, 500}));
  EXPECT_TRUE(h.rotate);
  EXPECT_EQ(h.shape, StrokeShape::Line);
  EXPECT_NEAR(deg(h.radians), 30, 1e-9);
  expectNear(h.pivotPx, {300, 500});
  EXPECT_NEAR(h.lengthPx, 400, 1e-9);
  // Drawn the other way, the same axis: the same turn.
  EXPECT_NEAR(deg(comfortableRotation(linePx({500, 500}, {100, 500})).radians), 30, 1e-9);
  // A vertical line (90 deg): -60 deg, not +120.
  EXPECT_NEAR(deg(comfortableRotation(linePx({300, 600}, {300, 100})).radians), -60, 1e-9);
  // At 135 deg (upper left to lower right seen as "\"): 30 - 135 = -105 == +75.
  EXPECT_NEAR(deg(comfortableRotation(linePx({100, 100}, {400, 400})).radians), 75, 1e-9);
  // Within 5 degrees of comfortable: left alone.
  const Vec2 a(100, 500);
  const Vec2 b = a + 300 * Vec2(std::cos(33 * kPi / 180), -std::sin(33 * kPi / 180));
  EXPECT_FALSE(comfortableRotation(linePx(a, b)).rotate);
  // Left-handed: the mirror axis, 150 deg; a horizontal line turns -30 deg.
  ComfortOptions left;
  left.leftHanded = true;
  EXPECT_NEAR(deg(comfortableRotation(linePx({100, 500}, {500, 500}), left).radians), -30, 1e-9);
}

TEST(PaperRotation, ArcsTurnTheirBulgeToTheirComfortableDirection) {
  // A medium arc (chord ~566 px) bulging straight up (90 deg): to 135 deg, +45.
  const PaperRotation up = comfortableRotation(arcPx({400, 600}, 400, 45, 135));
  EXPECT_EQ(up.shape, StrokeShape::MediumArc);
  EXPECT_NEAR(up.directionDeg, 90, 1e-6);
  EXPECT_NEAR(deg(up.radians), 45, 1e-6);
  // The same arc bulging down (-90 deg): 135 - (-90) = 225 == -135.
  const PaperRotation down = comfortableRotation(arcPx({400, 100}, 400, -45, -135));
  EXPECT_NEAR(down.directionDeg, -90, 1e-6);
  EXPECT_NEAR(deg(down.radians), -135, 1e-6);
  // A small arc (chord ~141 px) bulging right (0 deg): to 90 deg, +90.
  const PaperRotation small = comfortableRotation(arcPx({300, 300}, 100, -45, 45));
  EXPECT_EQ(small.shape, StrokeShape::SmallArc);
  EXPECT_NEAR(deg(small.radians), 90, 1e-6);
  // Drawing direction does not matter for an arc's bulge.
  EXPECT_NEAR(deg(comfortableRotation(arcPx({300, 300}, 100, 45, -45)).radians), 90, 1e-6);
}

TEST(PaperRotation, NoDirectionNoTurn) {
  EXPECT_FALSE(comfortableRotation({}).rotate);
  EXPECT_FALSE(comfortableRotation({{1, 1}}).rotate);
  EXPECT_FALSE(comfortableRotation(linePx({100, 100}, {110, 100})).rotate);  // a tick
  EXPECT_FALSE(comfortableRotation(arcPx({300, 300}, 100, 0, 350)).rotate);  // nearly closed
}

}  // namespace
}  // namespace skein::view
