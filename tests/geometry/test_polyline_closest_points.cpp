// Closest points of 3D polylines and the smooth local displacement curve tightening uses, against
// hand-computed cases and brute-force sampling.
#include "skein/error.h"
#include "skein/geometry/local_displacement.h"
#include "skein/geometry/polyline_closest_points.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace skein::geometry {
namespace {

TEST(PolylineClosestPoints, SkewAndParallelSegmentsByHand) {
  // The x axis from -1 to 1 at z = 0 and the y axis from -1 to 1 at z = 2: closest at the origins.
  const auto [s, t] = closestSegmentParameters({-1, 0, 0}, {1, 0, 0}, {0, -1, 2}, {0, 1, 2});
  EXPECT_NEAR(s, 0.5, 1e-15);
  EXPECT_NEAR(t, 0.5, 1e-15);
  // Segments whose closest points of the carrying lines lie outside: clamped to an end.
  const auto [s2, t2] = closestSegmentParameters({0, 0, 0}, {1, 0, 0}, {3, -1, 1}, {3, 1, 1});
  EXPECT_NEAR(s2, 1.0, 1e-15);
  EXPECT_NEAR(t2, 0.5, 1e-15);
  // Parallel, overlapping: the distance is right whatever pair is taken.
  const auto [s3, t3] = closestSegmentParameters({0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {3, 1, 0});
  const Vec3 a = Vec3(0, 0, 0) + s3 * Vec3(2, 0, 0);
  const Vec3 b = Vec3(1, 1, 0) + t3 * Vec3(2, 0, 0);
  EXPECT_NEAR((a - b).norm(), 1.0, 1e-15);
  // A point and a segment.
  const auto [s4, t4] = closestSegmentParameters({0.5, 3, 0}, {0.5, 3, 0}, {0, 0, 0}, {1, 0, 0});
  EXPECT_EQ(s4, 0.0);
  EXPECT_NEAR(t4, 0.5, 1e-15);
}

// The closest pair of points of a and b sampled every `step` of each segment (brute force).
double bruteForceDistance(const Polyline3& a, const Polyline3& b, int steps) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    for (int u = 0; u <= steps; ++u) {
      const Vec3 p = a[i] + (u / double(steps)) * (a[i + 1] - a[i]);
      for (std::size_t j = 0; j + 1 < b.size(); ++j) {
        for (int v = 0; v <= steps; ++v) {
          const Vec3 q = b[j] + (v / double(steps)) * (b[j + 1] - b[j]);
          best = std::min(best, (p - q).norm());
        }
      }
    }
  }
  return best;
}

TEST(PolylineClosestPoints, MatchesBruteForceOnRandomPolylines) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Polyline3 a;
    Polyline3 b;
    for (int k = 0; k < 6; ++k) {
      a.emplace_back(u(rng), u(rng), u(rng));
      b.emplace_back(u(rng), u(rng), u(rng) + 0.5);
    }
    const PolylineClosest c = closestPointsBetween(a, b);
    const double brute = bruteForceDistance(a, b, 200);
    EXPECT_LE(c.distance, brute + 1e-12);
    EXPECT_GT(c.distance, brute - 0.02);  // the sampling's resolution
    EXPECT_NEAR((c.a.point - c.b.point).norm(), c.distance, 1e-12);
    // The reported points are where the segments and parameters say.
    EXPECT_LT((a[c.a.segment] + c.a.t * (a[c.a.segment + 1] - a[c.a.segment]) - c.a.point).norm(),
              1e-12);
    EXPECT_LT((b[c.b.segment] + c.b.t * (b[c.b.segment + 1] - b[c.b.segment]) - c.b.point).norm(),
              1e-12);
  }
}

TEST(PolylineClosestPoints, RangesPointsAndBadInput) {
  // Two crossings of a zigzag with a line: the range picks the one asked for.
  const Polyline3 zig = {{0, 0, 1}, {1, 0, -1}, {2, 0, 1}, {3, 0, -1}};
  const Polyline3 line = {{-1, 0, 0}, {4, 0, 0}};
  const PolylineClosest first = closestPointsBetween(zig, {0, 1}, line, {0, 1});
  EXPECT_NEAR(first.a.point.x(), 0.5, 1e-12);
  EXPECT_NEAR(first.distance, 0.0, 1e-12);
  const PolylineClosest last = closestPointsBetween(zig, {2, 3}, line, {0, 1});
  EXPECT_NEAR(last.a.point.x(), 2.5, 1e-12);
  const PolylinePoint p = closestPointOn(zig, {0, 3}, {1, 0, -3});
  EXPECT_EQ(p.segment, 0U);  // the vertex (1, 0, -1): segment 0 at t = 1 (ties: first)
  EXPECT_NEAR(p.t, 1.0, 1e-12);
  // A one-point polyline is a point.
  EXPECT_NEAR(closestPointsBetween({{0, 5, 0}}, line).distance, 5.0, 1e-12);
  EXPECT_THROW(closestPointsBetween({}, line), InputError);
  EXPECT_THROW(closestPointsBetween(zig, {2, 2}, line, {0, 1}), InputError);
  EXPECT_THROW(closestPointsBetween(zig, {0, 4}, line, {0, 1}), InputError);
  EXPECT_THROW(closestPointsBetween({{0, std::nan(""), 0}, {1, 0, 0}}, line), InputError);
}

TEST(LocalDisplacement, FalloffIsSmoothAndLocal) {
  EXPECT_EQ(displacementFalloff(0.0), 1.0);
  EXPECT_DOUBLE_EQ(displacementFalloff(0.5), 0.5625);  // (1 - 1/4)^2
  EXPECT_EQ(displacementFalloff(1.0), 0.0);
  EXPECT_EQ(displacementFalloff(3.0), 0.0);
  // Slopes at both ends vanish (central differences).
  const double h = 1e-6;
  EXPECT_NEAR((displacementFalloff(h) - displacementFalloff(-h)) / (2 * h), 0.0, 1e-6);
  EXPECT_NEAR((displacementFalloff(1.0) - displacementFalloff(1.0 - h)) / h, 0.0, 1e-5);
  for (double x = 0.0; x < 1.0; x += 0.01) {
    EXPECT_GE(displacementFalloff(x), displacementFalloff(x + 0.01));
  }
}

TEST(LocalDisplacement, MovesTheAnchorExactlyAndLeavesFarPointsAlone) {
  Polyline3 line;
  for (int i = 0; i <= 100; ++i) {
    line.emplace_back(0.01 * i, std::sin(0.03 * i), 0.0);
  }
  const Vec3 offset(0.0, 0.0, 0.05);
  const Polyline3 moved = displaceLocally(line, 40, offset, 0.2);
  EXPECT_EQ(moved.size(), line.size());
  EXPECT_LT((moved[40] - (line[40] + offset)).norm(), 1e-15);
  double arcBefore = 0.0;
  double arcAfter = 0.0;
  for (int i = 39; i >= 0; --i) {
    arcBefore += (line[i + 1] - line[i]).norm();
    if (arcBefore >= 0.2) {
      EXPECT_EQ(moved[i], line[i]) << i;  // bit for bit
    } else {
      EXPECT_GT(moved[i].z(), 0.0);
      EXPECT_LT(moved[i].z(), offset.z());
    }
  }
  for (int i = 41; i <= 100; ++i) {
    arcAfter += (line[i] - line[i - 1]).norm();
    if (arcAfter >= 0.2) {
      EXPECT_EQ(moved[i], line[i]) << i;
    }
  }
  // Only along the offset.
  for (std::size_t i = 0; i < line.size(); ++i) {
    EXPECT_EQ(moved[i].x(), line[i].x());
  }
  EXPECT_THROW(displaceLocally(line, 101, offset, 0.2), InputError);
  EXPECT_THROW(displaceLocally(line, 4, offset, 0.0), InputError);
  EXPECT_THROW(displaceLocally(line, 4, Vec3(std::nan(""), 0, 0), 0.1), InputError);
}

TEST(LocalDisplacement, InsertsAVertexWhereAsked) {
  const Polyline3 line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const auto [inserted, at] = withVertexAt(line, {1, 0.25, {1.25, 0, 0}});
  ASSERT_EQ(inserted.size(), 4U);
  EXPECT_EQ(at, 2U);
  EXPECT_EQ(inserted[2], Vec3(1.25, 0, 0));
  EXPECT_EQ(withVertexAt(line, {1, 0.0, {}}).second, 1U);  // at a vertex: no new one
  EXPECT_EQ(withVertexAt(line, {1, 1.0, {}}).second, 2U);
  EXPECT_EQ(withVertexAt(line, {1, 1.0, {}}).first.size(), 3U);
}

TEST(LocalDisplacement, SubdividesOnlyNearTheAnchor) {
  const Polyline3 line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  const auto [cut, anchor] = subdividedNear(line, 2, 0.5, 0.25);
  // The two segments touching vertex 2 are cut in four; the others are kept.
  ASSERT_EQ(cut.size(), 5U + 3U + 3U);
  EXPECT_EQ(cut[anchor], line[2]);
  EXPECT_EQ(anchor, 5U);
  EXPECT_EQ(cut.front(), line[0]);
  EXPECT_EQ(cut[1], line[1]);
  EXPECT_EQ(cut.back(), line[4]);
  for (std::size_t i = 1; i < 9; ++i) {
    EXPECT_LE((cut[i + 1] - cut[i]).norm(), 1.0 + 1e-12);
  }
  EXPECT_NEAR((cut[2] - cut[1]).norm(), 0.25, 1e-12);
  EXPECT_THROW(subdividedNear(line, 5, 0.5, 0.25), InputError);
  EXPECT_THROW(subdividedNear(line, 1, 0.5, 0.0), InputError);
}

}  // namespace
}  // namespace skein::geometry
