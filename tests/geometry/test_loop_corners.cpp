// Loop splitting and combining (SecondSkin 4.2) on known polygons.
#include "skein/error.h"
#include "skein/geometry/loop_corners.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::geometry {
namespace {

double length(const Polyline3& p) {
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    s += (p[i] - p[i - 1]).norm();
  }
  return s;
}

// The closed polygon's edges as curves, head to tail.
std::vector<Polyline3> edges(const std::vector<Vec3>& polygon) {
  std::vector<Polyline3> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    out.push_back({polygon[i], polygon[(i + 1) % polygon.size()]});
  }
  return out;
}

TEST(LoopCorners, FootprintAreaOfASquareAndOfAFoldedQuad) {
  const Vec3 z = Vec3::UnitZ();
  EXPECT_NEAR(footprintArea({0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, z), 4.0, 1e-12);
  // A square seen edge-on has no footprint.
  EXPECT_NEAR(footprintArea({0, 0, 0}, {2, 0, 0}, {2, 0, 2}, {0, 0, 2}, Vec3::UnitY()), 4.0, 1e-12);
  EXPECT_NEAR(footprintArea({0, 0, 0}, {2, 0, 0}, {2, 0, 2}, {0, 0, 2}, z), 0.0, 1e-12);
  // A dart (reflex corner c = (1, 0.5)), by hand: abc = 0.5 * |(2,0) x (1,0.5)| = 0.5 and
  // acd = 0.5 * |(1,0.5) x (1,2)| = 0.75 (1.25, its true area); abd = 0.5 * |(2,0) x (1,2)| = 2
  // and bcd = 0.5 * |(-1,0.5) x (-1,2)| = 0.75 (2.75, the larger).
  EXPECT_NEAR(footprintArea({0, 0, 0}, {2, 0, 0}, {1, 0.5, 0}, {1, 2, 0}, z), 2.75, 1e-12);
}

TEST(LoopCorners, BestFitNormalOfATiltedPlane) {
  const Vec3 n = Vec3(1, 2, 3).normalized();
  const Vec3 t1 = n.cross(Vec3::UnitX()).normalized();
  const Vec3 t2 = n.cross(t1);
  std::vector<Vec3> pts;
  for (int k = 0; k < 12; ++k) {
    pts.emplace_back(Vec3(5, 1, 2) + std::cos(k) * 3.0 * t1 + std::sin(2 * k) * t2);
  }
  EXPECT_LT((bestFitNormal(pts) - n).norm(), 1e-9);
}

TEST(LoopCorners, PentagonWithOneShortEdgeDropsTheCornerThatAddsLeast) {
  // A 4 x 2 rectangle with one corner cut by a tiny chamfer: the 5 junctions are the 3 other
  // corners and the chamfer's 2 ends; the largest quad keeps the 3 corners and the chamfer end
  // that cuts off less area. Chamfer at (4, 2): ends (3.9, 2) and (4, 1.8); the quad with
  // (4, 1.8) loses the triangle (4,1.8)-(3.9,2)-(0,2)... computed by hand below.
  const std::vector<Vec3> poly = {{0, 0, 0}, {4, 0, 0}, {4, 1.8, 0}, {3.9, 2, 0}, {0, 2, 0}};
  const auto best = largestFootprintCorners(poly, Vec3::UnitZ());
  // Quad without (3.9, 2): 0,1,2,4 -> area = 8 - 0.5 * 4 * 0.2 = 7.6.
  // Quad without (4, 1.8): 0,1,3,4 -> area = 8 - 0.5 * 2 * 0.1 = 7.9 (larger).
  EXPECT_EQ(best, (std::array<std::size_t, 4>{0, 1, 3, 4}));
  const std::vector<Polyline3> sides = loopSides(edges(poly));
  ASSERT_EQ(sides.size(), 4u);
  // The side from (4, 0) to (3.9, 2) runs through (4, 1.8).
  ASSERT_EQ(sides[1].size(), 3u);
  EXPECT_EQ(sides[1][1], Vec3(4, 1.8, 0));
  EXPECT_EQ(sides[3].back(), Vec3(0, 0, 0));
}

TEST(LoopCorners, HexagonKeepsTheLargestQuadOfItsCorners) {
  // A regular hexagon of radius 1 (area 3 sqrt(3) / 2): dropping two corners that are not
  // neighbours cuts off two ears of sqrt(3) / 4 each, leaving sqrt(3); dropping two neighbours
  // cuts off half of it. The maximum is sqrt(3), never two neighbours dropped.
  std::vector<Vec3> hex;
  const double pi = std::numbers::pi;
  for (int k = 0; k < 6; ++k) {
    hex.emplace_back(std::cos(k * pi / 3), std::sin(k * pi / 3), 0.0);
  }
  const auto best = largestFootprintCorners(hex, Vec3::UnitZ());
  const double area =
      footprintArea(hex[best[0]], hex[best[1]], hex[best[2]], hex[best[3]], Vec3::UnitZ());
  EXPECT_NEAR(area, std::sqrt(3.0), 1e-12);
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t gap = (best[(k + 1) % 4] + 6 - best[k]) % 6;
    EXPECT_LE(gap, 2u);  // at most one corner dropped between two chosen ones
  }
}

TEST(LoopCorners, OneCurveIsCutIntoFourOfEqualLength) {
  Polyline3 circle;
  const double pi = std::numbers::pi;
  for (int k = 0; k <= 64; ++k) {
    circle.emplace_back(std::cos(2 * pi * k / 64), std::sin(2 * pi * k / 64), 0.0);
  }
  const std::vector<Polyline3> sides = loopSides({circle});
  ASSERT_EQ(sides.size(), 4u);
  const double quarter = length(circle) / 4.0;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(length(sides[k]), quarter, 1e-12);
    EXPECT_LT((sides[k].back() - sides[(k + 1) % 4].front()).norm(), 1e-12);
  }
  EXPECT_LT((sides[1].front() - Vec3(0, 1, 0)).norm(), 1e-12);
}

TEST(LoopCorners, TwoCurvesAreEachCutInHalf) {
  const Polyline3 upper = {{1, 0, 0}, {1, 1, 0}, {-1, 1, 0}, {-1, 0, 0}};  // length 4
  const Polyline3 lower = {{-1, 0, 0}, {1, 0, 0}};                         // length 2
  const std::vector<Polyline3> sides = loopSides({upper, lower});
  ASSERT_EQ(sides.size(), 4u);
  EXPECT_NEAR(length(sides[0]), 2.0, 1e-12);
  EXPECT_NEAR(length(sides[1]), 2.0, 1e-12);
  EXPECT_NEAR(length(sides[2]), 1.0, 1e-12);
  EXPECT_LT((sides[0].back() - Vec3(0, 1, 0)).norm(), 1e-12);
  EXPECT_LT((sides[2].back() - Vec3(0, 0, 0)).norm(), 1e-12);
}

TEST(LoopCorners, ThreeAndFourCurvesStay) {
  const auto tri = edges({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  EXPECT_EQ(loopSides(tri), tri);
  const auto quad = edges({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  EXPECT_EQ(loopSides(quad), quad);
}

TEST(LoopCorners, RejectsEmptyAndDegenerateCurves) {
  EXPECT_THROW(loopSides({}), InputError);
  EXPECT_THROW(loopSides({{Vec3(0, 0, 0)}}), InputError);
  EXPECT_THROW(loopSides({{Vec3(0, 0, 0), Vec3(0, 0, 0)}}), InputError);
}

}  // namespace
}  // namespace skein::geometry
