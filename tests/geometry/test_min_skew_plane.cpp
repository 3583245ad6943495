#include "skein/error.h"
#include "skein/geometry/min_skew_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace skein::geometry {
namespace {

// Among all planes containing the line (p, d), the minimum-skew one faces the view ray best:
// checked against a sweep of the pencil of planes about the line.
TEST(MinimumSkewPlane, FacesTheViewRayBestAmongThePlanesContainingTheLine) {
  const Vec3 p(0.3, -0.2, 1.0);
  const Vec3 d(1.0, 0.4, -0.7);
  const Vec3 r = Vec3(0.1, -0.3, -1.0).normalized();
  const Plane plane = minimumSkewPlane(p, d, r);
  EXPECT_NEAR(plane.normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(plane.signedDistance(p), 0.0, 1e-12);
  EXPECT_NEAR(plane.signedDistance(p + 2.5 * d), 0.0, 1e-12);
  const Vec3 e1 = d.unitOrthogonal();
  const Vec3 e2 = d.normalized().cross(e1);
  const double best = std::abs(plane.normal.dot(r));
  for (int i = 0; i < 3600; ++i) {
    const double angle = std::numbers::pi * i / 3600.0;
    const Vec3 n = std::cos(angle) * e1 + std::sin(angle) * e2;
    EXPECT_LE(std::abs(n.dot(r)), best + 1e-12);
  }
  // A line in the view plane gets the view plane itself.
  const Plane facing = minimumSkewPlane(p, Vec3(1, 2, 0), Vec3(0, 0, -1));
  EXPECT_NEAR(std::abs(facing.normal.z()), 1.0, 1e-12);
}

TEST(MinimumSkewPlane, ThroughTwoPointsContainsBoth) {
  const Vec3 a(1, 2, 3);
  const Vec3 b(-1, 0.5, 2);
  const Plane plane = minimumSkewPlaneThrough(a, b, a - Vec3(0, 0, 10));
  EXPECT_NEAR(plane.signedDistance(a), 0.0, 1e-12);
  EXPECT_NEAR(plane.signedDistance(b), 0.0, 1e-12);
}

TEST(MinimumSkewPlane, DegenerateDirectionsGiveTheViewPlane) {
  const Vec3 r(0, 0, -1);
  EXPECT_NEAR(std::abs(minimumSkewPlane(Vec3::Zero(), Vec3(0, 0, 3), r).normal.z()), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(minimumSkewPlane(Vec3::Zero(), Vec3::Zero(), r).normal.z()), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(minimumSkewPlaneThrough(Vec3::Ones(), Vec3::Ones(), r).normal.z()), 1.0,
              1e-12);
}

TEST(MinimumSkewPlane, BadInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(minimumSkewPlane(Vec3::Zero(), Vec3::UnitX(), Vec3::Zero()), InputError);
  EXPECT_THROW(minimumSkewPlane(Vec3(nan, 0, 0), Vec3::UnitX(), Vec3::UnitZ()), InputError);
  EXPECT_THROW(minimumSkewPlane(Vec3::Zero(), Vec3(0, nan, 0), Vec3::UnitZ()), InputError);
  EXPECT_THROW(leastForeshortenedAxisPlane(Vec3::Zero(), Vec3::Zero()), InputError);
  EXPECT_THROW(axisPlanes(Vec3(0, 0, nan)), InputError);
}

TEST(LeastForeshortenedAxisPlane, PicksTheAxisClosestToTheViewRay) {
  const Vec3 p(1, 2, 3);
  const Plane z = leastForeshortenedAxisPlane(p, Vec3(0.2, -0.3, -1.0));
  EXPECT_EQ(z.normal, Vec3::UnitZ());
  EXPECT_EQ(z.point, p);
  EXPECT_EQ(leastForeshortenedAxisPlane(p, Vec3(-0.9, 0.5, 0.1)).normal, Vec3::UnitX());
  EXPECT_EQ(leastForeshortenedAxisPlane(p, Vec3(0.5, -0.9, 0.1)).normal, Vec3::UnitY());
  EXPECT_EQ(leastForeshortenedAxisPlane(p, Vec3(1, 1, 1)).normal, Vec3::UnitX());  // tie: x
  const auto planes = axisPlanes(p);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(planes[axis].normal, Vec3::Unit(axis));
    EXPECT_EQ(planes[axis].point, p);
  }
}

}  // namespace
}  // namespace skein::geometry
