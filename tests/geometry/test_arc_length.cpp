// Arc length along polylines, against lengths worked out by hand.

#include "skein/geometry/arc_length.h"

#include <gtest/gtest.h>

namespace skein::geometry {
namespace {

TEST(ArcLength, CumulativeLengthsOfAThreeFourFivePath) {
  // (0,0) -> (3,4): 5; -> (3,4) again: 0; -> (3,10): 6.
  const Polyline2 p{{0, 0}, {3, 4}, {3, 4}, {3, 10}};
  const std::vector<double> arc = cumulativeArcLength(p);
  ASSERT_EQ(arc.size(), 4U);
  EXPECT_DOUBLE_EQ(arc[0], 0.0);
  EXPECT_DOUBLE_EQ(arc[1], 5.0);
  EXPECT_DOUBLE_EQ(arc[2], 5.0);
  EXPECT_DOUBLE_EQ(arc[3], 11.0);
  EXPECT_TRUE(cumulativeArcLength(Polyline2{}).empty());
}

TEST(ArcLength, PointsAtLengthsInterpolateAndClamp) {
  const Polyline3 p{{0, 0, 0}, {2, 0, 0}, {2, 0, 0}, {2, 0, 4}};
  const std::vector<double> arc = cumulativeArcLength(p);
  EXPECT_TRUE(pointAtArcLength(p, arc, 1.0).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(pointAtArcLength(p, arc, 2.0).isApprox(Vec3(2, 0, 0)));  // at the repeated vertex
  EXPECT_TRUE(pointAtArcLength(p, arc, 3.0).isApprox(Vec3(2, 0, 1)));
  EXPECT_EQ(pointAtArcLength(p, arc, -1.0), p.front());
  EXPECT_EQ(pointAtArcLength(p, arc, 99.0), p.back());
  const Polyline2 single{{7, 8}};
  EXPECT_EQ(pointAtArcLength(single, cumulativeArcLength(single), 0.5), single.front());
}

}  // namespace
}  // namespace skein::geometry

namespace skein::geometry {
namespace {

TEST(EquispacedSamples, SpacesPointsEvenlyByArcLength) {
  // An L of legs 3 and 1 (length 4): 5 samples every 1 unit: (0,0) (1,0) (2,0) (3,0) (3,1).
  const Polyline2 l = {Vec2(0, 0), Vec2(3, 0), Vec2(3, 1)};
  const Polyline2 s = equispacedSamples(l, 5);
  ASSERT_EQ(s.size(), 5U);
  EXPECT_NEAR((s[1] - Vec2(1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s[3] - Vec2(3, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(s[4], Vec2(3, 1));
  const Polyline2 still = equispacedSamples(Polyline2{Vec2(2, 2), Vec2(2, 2)}, 3);
  EXPECT_EQ(still[1], Vec2(2, 2));
}

}  // namespace
}  // namespace skein::geometry
