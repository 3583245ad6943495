#include "skein/view/navigation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skein::view {
namespace {

const Camera kCamera = Camera::lookAt({0, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40, 800, 600);

TEST(Navigation, OrbitKeepsTheDistanceAndStaysAwayFromThePoles) {
  const double distance = (kCamera.eye - kCamera.target).norm();
  Camera c = orbit(kCamera, 100.0, 0.0);
  EXPECT_NEAR((c.eye - c.target).norm(), distance, 1e-9);
  EXPECT_NEAR(c.eye.y(), kCamera.eye.y(), 1e-9);  // a horizontal drag is a turn about +y
  // 30 degrees about +y (0.3 deg/px): the eye's azimuth changes by exactly that.
  const double before = std::atan2(kCamera.eye.x(), kCamera.eye.z());
  const double after = std::atan2(c.eye.x(), c.eye.z());
  EXPECT_NEAR(std::abs(after - before), 30.0 * M_PI / 180.0, 1e-9);
  c = orbit(kCamera, 0.0, 10000.0);  // far past the pole
  EXPECT_NO_THROW(c.validate());
  const double pitch = std::asin((c.eye - c.target).normalized().y()) * 180.0 / M_PI;
  EXPECT_NEAR(std::abs(pitch), 89.0, 1e-6);
}

TEST(Navigation, PanMovesThePointUnderTheCursorWithIt) {
  const Camera c = pan(kCamera, 40.0, -25.0);
  // The target was at the viewport centre; it now appears 40 px right and 25 px up of it.
  const Vec3 seen = c.project(kCamera.target);
  EXPECT_NEAR(seen.x(), 400.0 + 40.0, 1e-9);
  EXPECT_NEAR(seen.y(), 300.0 - 25.0, 1e-9);
}

TEST(Navigation, DollyIsBoundedSoTheCameraNeverDegenerates) {
  const Camera in = dolly(kCamera, 1e6);
  EXPECT_NO_THROW(in.validate());
  EXPECT_GE((in.eye - in.target).norm(), 1e-6 * 0.999);
  const Camera out = dolly(kCamera, -1e6);
  EXPECT_NO_THROW(out.validate());
  EXPECT_NEAR((dolly(kCamera, 1.0).eye - kCamera.target).norm(),
              0.9 * (kCamera.eye - kCamera.target).norm(), 1e-12);
}

// Angle (radians) between two vectors, and the unit axis turning a into b.
double angleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(Trackball, PointsLieOnTheSphereInsideAndOnTheHyperbolaOutside) {
  // 800 x 600: the radius is 0.8 * 300 = 240 px about (400, 300).
  const Vec3 centre = trackballPoint(kCamera, {400, 300});
  EXPECT_NEAR((centre - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  const Vec3 half = trackballPoint(kCamera, {400 + 120, 300});  // d = 0.5: sphere
  EXPECT_NEAR(half.x(), 0.5, 1e-15);
  EXPECT_NEAR(half.z(), std::sqrt(0.75), 1e-15);
  const Vec3 far = trackballPoint(kCamera, {400, 300 - 480});  // d = 2 above: z = 1 / (2 * 2)
  EXPECT_NEAR(far.y(), 2.0, 1e-15);
  EXPECT_NEAR(far.z(), 0.25, 1e-15);
  // Continuous where the sheets meet, d = 1 / sqrt 2.
  const double edge = 240.0 / std::sqrt(2.0);
  EXPECT_NEAR(trackballPoint(kCamera, {400 + edge - 1e-7, 300}).z(),
              trackballPoint(kCamera, {400 + edge + 1e-7, 300}).z(), 1e-8);
}

TEST(Trackball, AHorizontalDragThroughTheCentreTurnsAboutTheScreenUpAxis) {
  // From 60 px left of the centre to 60 px right: points at x = -+0.25 of the radius on the
  // sphere, 2 asin(0.25) apart; the scene turns that much about screen up, so the camera turns
  // the other way about it, and up stays.
  const Camera c = trackball(kCamera, {340, 300}, {460, 300});
  const double expected = 2.0 * std::asin(0.25);
  const Vec3 before = kCamera.eye - kCamera.target;
  const Vec3 after = c.eye - c.target;
  EXPECT_NEAR(after.norm(), before.norm(), 1e-12);
  EXPECT_NEAR(angleBetween(before, after), expected, 1e-12);
  EXPECT_NEAR((before.cross(after).normalized() + kCamera.trueUp()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.trueUp() - kCamera.trueUp()).norm(), 0.0, 1e-12);
  EXPECT_EQ(c.target, kCamera.target);
  // The scene turned to the right: a point in front of the target now appears right of centre.
  const Vec3 front = kCamera.target - 0.5 * kCamera.forward();
  EXPECT_GT(c.project(front).x(), 400.0 + 1.0);
}

TEST(Trackball, AVerticalDragThroughTheCentreTurnsAboutTheScreenRightAxis) {
  // Up by 2 * 96 px (0.4 of the radius each side): the camera turns down about screen right.
  const Camera c = trackball(kCamera, {400, 396}, {400, 204});
  const double expected = 2.0 * std::asin(0.4);
  const Vec3 before = kCamera.eye - kCamera.target;
  const Vec3 after = c.eye - c.target;
  EXPECT_NEAR(angleBetween(before, after), expected, 1e-12);
  EXPECT_NEAR((before.cross(after).normalized() - kCamera.right()).norm(), 0.0, 1e-12);
  EXPECT_LT(c.eye.y(), kCamera.eye.y());
  // Up turned with the camera: still orthogonal to the view, the same angle away from before.
  EXPECT_NEAR(c.up.dot(c.forward()), 0.0, 1e-12);
  EXPECT_NEAR(angleBetween(kCamera.trueUp(), c.up), expected, 1e-12);
  EXPECT_NO_THROW(c.validate());
}

TEST(Trackball, TheReverseDragUndoesATurnAndAZeroDragIsNoTurn) {
  const Camera there = trackball(kCamera, {123, 456}, {610, 80});  // partly on the hyperbola
  EXPECT_GT((there.eye - kCamera.eye).norm(), 0.1);
  const Camera back = trackball(there, {610, 80}, {123, 456});
  EXPECT_NEAR((back.eye - kCamera.eye).norm(), 0.0, 1e-12);
  EXPECT_NEAR((back.trueUp() - kCamera.trueUp()).norm(), 0.0, 1e-12);
  EXPECT_EQ(trackball(kCamera, {200, 200}, {200, 200}), kCamera);
  // Many small drags in a circle far outside never make the camera degenerate.
  Camera c = kCamera;
  for (int i = 0; i < 360; ++i) {
    const double a0 = i * M_PI / 180.0;
    const double a1 = (i + 1) * M_PI / 180.0;
    c = trackball(c, {400 + 700 * std::cos(a0), 300 + 700 * std::sin(a0)},
                  {400 + 700 * std::cos(a1), 300 + 700 * std::sin(a1)});
  }
  EXPECT_NO_THROW(c.validate());
  EXPECT_NEAR((c.eye - c.target).norm(), (kCamera.eye - kCamera.target).norm(), 1e-9);
}

TEST(DollyZoom, KeepsTheTargetPlaneOnScreenWhileOtherPointsMove) {
  const Camera c = dollyZoom(kCamera, 60.0);
  EXPECT_DOUBLE_EQ(c.fovYDeg, 60.0);
  // distance * tan(fov / 2) is kept: sqrt(40) tan 20 deg = d' tan 30 deg.
  const double d0 = std::sqrt(40.0);
  const double expected = d0 * std::tan(20.0 * M_PI / 180.0) / std::tan(30.0 * M_PI / 180.0);
  EXPECT_NEAR((c.eye - c.target).norm(), expected, 1e-12);
  EXPECT_NEAR((c.forward() - kCamera.forward()).norm(), 0.0, 1e-15);
  EXPECT_EQ(c.target, kCamera.target);
  // Points on the plane through the target facing the camera stay on their pixel.
  for (const Vec2& offset : {Vec2(0.7, 0.3), Vec2(-1.1, 0.8), Vec2(0.0, -0.9)}) {
    const Vec3 p = kCamera.target + offset.x() * kCamera.right() + offset.y() * kCamera.trueUp();
    const Vec3 a = kCamera.project(p);
    const Vec3 b = c.project(p);
    EXPECT_NEAR(a.x(), b.x(), 1e-9);
    EXPECT_NEAR(a.y(), b.y(), 1e-9);
  }
  // A point in front of the plane grows away from the centre, one behind it shrinks.
  const Vec3 near = kCamera.target + 0.7 * kCamera.right() - 1.0 * kCamera.forward();
  const Vec3 far = kCamera.target + 0.7 * kCamera.right() + 1.0 * kCamera.forward();
  EXPECT_GT(c.project(near).x() - kCamera.project(near).x(), 1.0);
  EXPECT_LT(c.project(far).x() - kCamera.project(far).x(), -1.0);
}

TEST(DollyZoom, ClampsTheFovAndLeavesOrthographicCamerasAlone) {
  EXPECT_DOUBLE_EQ(dollyZoom(kCamera, 179.0).fovYDeg, 120.0);
  EXPECT_DOUBLE_EQ(dollyZoom(kCamera, 0.0).fovYDeg, 2.0);
  EXPECT_NO_THROW(dollyZoom(kCamera, 0.0).validate());
  EXPECT_EQ(dollyZoom(kCamera, std::nan("")), kCamera);
  Camera ortho = kCamera;
  ortho.projection = Projection::Orthographic;
  EXPECT_EQ(dollyZoom(ortho, 60.0), ortho);
  // A drag 200 px up multiplies the fov by exp(0.7); one down divides it.
  EXPECT_NEAR(dollyZoomDrag(kCamera, -200.0).fovYDeg, 40.0 * std::exp(0.7), 1e-12);
  EXPECT_NEAR(dollyZoomDrag(kCamera, 200.0).fovYDeg, 40.0 * std::exp(-0.7), 1e-12);
}

}  // namespace
}  // namespace skein::view
