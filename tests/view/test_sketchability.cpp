// Sketchability against values computed by hand from the Appendix's formula, and auto-tumble.

#include "methods3d_test_util.h"
#include "skein/error.h"
#include "skein/view/auto_tumble.h"
#include "skein/view/sketchability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::view {
namespace {

using namespace testing;

constexpr double kDeg = std::numbers::pi / 180.0;

// An orthographic camera looking at the origin from the unit direction `from`.
Camera orthoAlong(const Vec3& from, const Vec3& up = Vec3::UnitY()) {
  Camera c = Camera::lookAt(5.0 * from.normalized(), Vec3::Zero(), up, 40.0, 800, 800);
  c.projection = Projection::Orthographic;
  c.validate();
  return c;
}

TEST(Sketchability, OrthographicPlaneHeadOnEdgeOnAndAt45) {
  const geometry::Plane xy = geometry::Plane::fromPointNormal(Vec3::Zero(), Vec3::UnitZ());
  EXPECT_NEAR(orthoPlaneSketchability(orthoAlong({0, 0, 1}), xy), 1.0, 1e-12);
  EXPECT_NEAR(orthoPlaneSketchability(orthoAlong({0, 0, -1}), xy), 1.0, 1e-12);
  EXPECT_NEAR(orthoPlaneSketchability(orthoAlong({1, 0, 0}), xy), 0.0, 1e-12);
  // 45 degrees: |n . v| = cos 45.
  EXPECT_NEAR(orthoPlaneSketchability(orthoAlong({1, 0, 1}), xy), std::sqrt(0.5), 1e-12);
  // Perspective: v from the plane's point to the eye; eye (3, 0, 4) from point (0, 0, 0): 4/5.
  const Camera persp = Camera::lookAt({3, 0, 4}, {3, 0, 0}, Vec3::UnitY(), 40, 800, 600);
  EXPECT_NEAR(orthoPlaneSketchability(persp, xy), 0.8, 1e-12);
}

TEST(Sketchability, OrthographicExtrusionByHand) {
  // A curve along z with extents dx = 2, dy = 1 across it: dU = 2 (x), dV = 1 (y).
  const Polyline3 curve{{-1, 0, 0}, {0, 0.5, 0.3}, {1, -0.5, 0.6}};
  const double root5 = std::sqrt(5.0);
  const auto s = [&](const Vec3& from) {
    return orthoExtrudeSketchability(orthoAlong(from), curve, geometry::Axis::Z);
  };
  // S = (dV |x . v| + dU |y . v|) / sqrt(dU^2 + dV^2).
  EXPECT_NEAR(s({1, 0, 0}), 1.0 / root5, 1e-12);  // only the x face (area dV dW)
  EXPECT_NEAR(s({0, 1, 0.0001}), 2.0 / root5, 1e-6);
  EXPECT_NEAR(s({1, 2, 0}), 1.0, 1e-12);      // along the diagonal: the largest visible area
  EXPECT_NEAR(s({0, 0.0001, 1}), 0.0, 1e-3);  // along the extrusion
  EXPECT_NEAR(s({1, 0, 1}), std::sqrt(0.5) / root5, 1e-12);
  // Along x the box of an x extrusion is (y, z): dU = 1, dV = 0.6.
  EXPECT_NEAR(orthoExtrudeSketchability(orthoAlong({0, 1, 0.0001}), curve, geometry::Axis::X),
              0.6 / std::sqrt(1.36), 1e-4);
  EXPECT_THROW(
      orthoExtrudeSketchability(orthoAlong({1, 0, 0}), {{0, 0, 0}, {0, 0, 1}}, geometry::Axis::Z),
      InputError);
}

TEST(Sketchability, ObliqueExtrusionByHand) {
  // A straight curve along z extruded along (1, 1, 0)/sqrt 2: dU = 1 along z, dV = 0, so
  // S = |m . v| with m = d x z = (1, -1, 0)/sqrt 2.
  const Polyline3 curve{{0, 0, 0}, {0, 0, 0.5}, {0, 0, 1}};
  const Vec3 d(1, 1, 0);
  EXPECT_NEAR(obliqueExtrudeSketchability(orthoAlong({1, -1, 0}), curve, d), 1.0, 1e-12);
  EXPECT_NEAR(obliqueExtrudeSketchability(orthoAlong({1, 1, 0.0001}), curve, d), 0.0, 1e-4);
  EXPECT_NEAR(obliqueExtrudeSketchability(orthoAlong({0, 0.0001, 1}, Vec3::UnitY()), curve, d), 0.0,
              1e-4);
  // 60 degrees off m within the plane of m and z: cos 60.
  const Vec3 m = Vec3(1, -1, 0).normalized();
  EXPECT_NEAR(
      obliqueExtrudeSketchability(
          orthoAlong(std::cos(60 * kDeg) * m + std::sin(60 * kDeg) * Vec3::UnitZ()), curve, d),
      0.5, 1e-12);
}

TEST(Sketchability, TwoCurveMethodsByHand) {
  // First view: orthographic from +z; a horizontal stroke (along x) through the middle.
  const Camera front = orthoAlong({0, 0, 1});
  const geometry::Polyline2 horizontal{{200, 400}, {400, 400}, {600, 400}};
  const geometry::Polyline2 vertical{{400, 200}, {400, 400}, {400, 600}};
  // Its stroke surface is the plane y = 0 (extruded along z): best seen from above.
  EXPECT_NEAR(twoViewSketchability(orthoAlong({0, 1, 0}, Vec3::UnitZ()), front, horizontal), 1.0,
              1e-9);
  EXPECT_NEAR(twoViewSketchability(orthoAlong({1, 0, 0}), front, horizontal), 0.0, 1e-9);
  EXPECT_NEAR(twoViewSketchability(orthoAlong({0, 1, 1}), front, horizontal), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(twoViewSketchability(front, front, horizontal), 0.0, 1e-9);  // the same view
  // Symmetric about x = 0 from 45 degrees between +x and +z: the mirrored view looks from
  // 45 degrees between -x and +z, orthogonal to this one. A vertical stroke's mirrored surface
  // is seen head-on; a horizontal one's edge-on (it runs along the receding lines).
  const Camera diagonal = orthoAlong({1, 0, 1});
  const geometry::Plane mirror = geometry::Plane::fromPointNormal(Vec3::Zero(), Vec3::UnitX());
  EXPECT_NEAR(symmetricSketchability(diagonal, diagonal, vertical, mirror), 1.0, 1e-9);
  EXPECT_NEAR(symmetricSketchability(diagonal, diagonal, horizontal, mirror), 0.0, 1e-9);
  // Viewing along the plane (eye in it): no depth for any stroke.
  EXPECT_NEAR(symmetricSketchability(front, front, vertical, mirror), 0.0, 1e-9);
  // 30 degrees off the plane: the mirrored view is 60 degrees away; a vertical stroke's surface
  // normal m lies in the xz plane at 90 degrees from the mirrored view: |m . v| = sin 60.
  const Camera thirty = orthoAlong({std::sin(30 * kDeg), 0, std::cos(30 * kDeg)});
  EXPECT_NEAR(symmetricSketchability(thirty, thirty, vertical, mirror), std::sin(60 * kDeg), 1e-9);
}

TEST(Sketchability, AlwaysInTheUnitInterval) {
  const Polyline3 curve = sample3(helixPiece(), 50);
  for (int i = 0; i < 200; ++i) {
    const double a = 0.37 * i;
    const double b = 0.11 * i;
    const Vec3 from(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
    const Camera c = perspectiveFrom(6.0 * from + Vec3(0, 0, 0.001));
    for (const double s :
         {orthoExtrudeSketchability(c, curve, geometry::Axis::Y),
          obliqueExtrudeSketchability(c, curve, Vec3(0.3, 1, 0.2)),
          orthoPlaneSketchability(c, geometry::Plane{Vec3::Zero(), Vec3::UnitZ()})}) {
      EXPECT_GE(s, 0.0);
      EXPECT_LE(s, 1.0);
    }
  }
}

// The angle between two cameras' view directions, degrees.
double angleDeg(const Camera& a, const Camera& b) {
  return std::acos(std::clamp(a.forward().dot(b.forward()), -1.0, 1.0)) / kDeg;
}

TEST(AutoTumble, ClimbsFromPointThreeToAbovePointEight) {
  const geometry::Plane xy = geometry::Plane::fromPointNormal(Vec3::Zero(), Vec3::UnitZ());
  // A view whose |n . v| is 0.3: 72.5 degrees off the plane's normal.
  const double off = std::acos(0.3);
  const Camera start =
      perspectiveFrom(6.0 * Vec3(std::sin(off) * 0.6, std::sin(off) * 0.8, std::cos(off)));
  const auto f = [&](const Camera& c) { return orthoPlaneSketchability(c, xy); };
  EXPECT_NEAR(f(start), 0.3, 1e-9);
  const AutoTumblePath path = autoTumble(start, f);
  EXPECT_TRUE(path.reached);
  EXPECT_GT(path.finalSketchability, 0.8);
  EXPECT_NEAR(path.startSketchability, 0.3, 1e-9);
  ASSERT_FALSE(path.cameras.empty());
  // 0.3 -> 0.8 is acos(0.3) - acos(0.8) = 35.7 degrees: 12 steps of 3 degrees.
  EXPECT_EQ(path.cameras.size(), 12U);
  Camera previous = start;
  double s = f(start);
  for (const Camera& c : path.cameras) {
    c.validate();
    EXPECT_NEAR(angleDeg(previous, c), 3.0, 1e-6);
    EXPECT_NEAR((c.eye - c.target).norm(), (start.eye - start.target).norm(), 1e-9);
    EXPECT_EQ(c.target, start.target);
    EXPECT_GT(f(c), s);
    s = f(c);
    previous = c;
  }
  // Deterministic: the same path again, bit for bit.
  const AutoTumblePath again = autoTumble(start, f);
  ASSERT_EQ(again.cameras.size(), path.cameras.size());
  for (std::size_t k = 0; k < path.cameras.size(); ++k) {
    EXPECT_EQ(again.cameras[k], path.cameras[k]);
  }
}

TEST(AutoTumble, ExtrudedSurfaceAndEdgeOnStart) {
  const Polyline3 curve = sample3(sCurve(), 80);
  const auto f = [&](const Camera& c) {
    return orthoExtrudeSketchability(c, curve, geometry::Axis::Z);
  };
  // Looking along the extrusion (z): sketchability 0 and a flat gradient.
  const Camera alongZ = orthoAlong({0, 0, 1});
  EXPECT_NEAR(f(alongZ), 0.0, 1e-9);
  const AutoTumblePath path = autoTumble(alongZ, f);
  EXPECT_TRUE(path.reached);
  EXPECT_GT(path.finalSketchability, 0.8);
  // Already good: no path.
  const AutoTumblePath none = autoTumble(orthoAlong({1, 0.2, 0}), f);
  EXPECT_TRUE(none.cameras.empty());
  EXPECT_TRUE(none.reached);
}

TEST(AutoTumble, StopsAtALocalMaximumAndRejectsBadInput) {
  // A sketchability that peaks at 0.5: the path stops there without reaching 0.8.
  const geometry::Plane xy = geometry::Plane::fromPointNormal(Vec3::Zero(), Vec3::UnitZ());
  const auto capped = [&](const Camera& c) {
    const double s = orthoPlaneSketchability(c, xy);
    return s < 0.5 ? s : 1.0 - s;
  };
  const AutoTumblePath path = autoTumble(perspectiveFrom({5.0, 0.0, 0.5}), capped);
  EXPECT_FALSE(path.reached);
  EXPECT_NEAR(path.finalSketchability, 0.5, 0.03);
  const auto nan = [](const Camera&) { return std::nan(""); };
  EXPECT_THROW(autoTumble(perspectiveFrom({5.0, 0.0, 0.5}), nan), InputError);
  AutoTumbleOptions bad;
  bad.stepDeg = 0.0;
  EXPECT_THROW(autoTumble(perspectiveFrom({5.0, 0.0, 0.5}), capped, bad), InputError);
}

}  // namespace
}  // namespace skein::view
