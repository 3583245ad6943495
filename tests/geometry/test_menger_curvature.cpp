// Menger curvature (menger_curvature.h) against hand-computed cases: three points on a circle of
// known radius, collinear and coincident points, the sign of a turn, and polyline means.

#include "skein/geometry/menger_curvature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::geometry {
namespace {

TEST(MengerCurvature, ThreePointsOnACircleGiveTheInverseRadius) {
  // Any three distinct points of a circle of radius 4 have circumradius 4.
  const double r = 4.0;
  const auto on = [r](double deg) {
    const double a = deg * std::numbers::pi / 180.0;
    return Vec2(2.0 + r * std::cos(a), -1.0 + r * std::sin(a));
  };
  EXPECT_NEAR(mengerCurvature<2>(on(10), on(75), on(200)), 0.25, 1e-12);
  EXPECT_NEAR(mengerCurvature<2>(on(0), on(1), on(2)), 0.25, 1e-9);
  // The right triangle (0,0), (3,0), (0,4): hypotenuse 5 is the diameter, curvature 2/5.
  EXPECT_NEAR(mengerCurvature<2>(Vec2(0, 0), Vec2(3, 0), Vec2(0, 4)), 0.4, 1e-12);
  // The same in 3D, in a tilted plane (a rotation keeps the circumradius).
  const Mat3 rot = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_NEAR(mengerCurvature<3>(rot * Vec3(0, 0, 0), rot * Vec3(3, 0, 0), rot * Vec3(0, 4, 0)),
              0.4, 1e-12);
}

TEST(MengerCurvature, CollinearOrCoincidentPointsHaveNone) {
  EXPECT_EQ(mengerCurvature<2>(Vec2(0, 0), Vec2(1, 1), Vec2(3, 3)), 0.0);
  EXPECT_EQ(mengerCurvature<2>(Vec2(1, 1), Vec2(1, 1), Vec2(3, 0)), 0.0);
  EXPECT_EQ(signedMengerCurvature(Vec2(0, 0), Vec2(0, 0), Vec2(0, 0)), 0.0);
}

TEST(MengerCurvature, SignFollowsTheTurn) {
  // (0,0) -> (1,0) -> (1,1) turns counter-clockwise in (x, y): positive; circumradius sqrt(2)/2.
  EXPECT_NEAR(signedMengerCurvature(Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(signedMengerCurvature(Vec2(1, 1), Vec2(1, 0), Vec2(0, 0)), -std::sqrt(2.0), 1e-12);
}

TEST(MengerCurvature, PolylineValuesAndMean) {
  // A square's corners: (0,0) (2,0) (2,2) (0,2): each interior vertex is a right angle with legs
  // 2, 2 and hypotenuse 2 sqrt 2: curvature 2 / (2 sqrt 2) = 1 / sqrt 2.
  const Polyline2 square = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(0, 2)};
  const std::vector<double> k = mengerCurvatures<2>(square);
  ASSERT_EQ(k.size(), 2U);
  EXPECT_NEAR(k[0], 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(meanMengerCurvature<2>(square), 1.0 / std::sqrt(2.0), 1e-12);
  // A straight polyline with one bend: mean = bend / 3 interior vertices.
  const Polyline2 bent = {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(3, 0), Vec2(3, 1)};
  EXPECT_NEAR(meanMengerCurvature<2>(bent), std::sqrt(2.0) / 3.0, 1e-12);
  EXPECT_EQ(meanMengerCurvature<2>(Polyline2{Vec2(0, 0), Vec2(1, 0)}), 0.0);
  EXPECT_TRUE(mengerCurvatures<2>(Polyline2{}).empty());
}

}  // namespace
}  // namespace skein::geometry
