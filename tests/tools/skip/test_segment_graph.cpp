#include "skein/error.h"
#include "skein/tools/skip/segment_graph.h"

#include "support/polyline_distance.h"
#include "tools/skip/skip_test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace skein::tools::skip {
namespace {

using test::Ball;
using test::TestScene;

Polyline3 circle(const Vec3& e1, const Vec3& e2, double radius, std::size_t n, double from = 0.0,
                 double to = 2.0 * std::numbers::pi) {
  Polyline3 out;
  for (std::size_t k = 0; k <= n; ++k) {
    const double a = from + (to - from) * static_cast<double>(k) / static_cast<double>(n);
    out.push_back(radius * (std::cos(a) * e1 + std::sin(a) * e2));
  }
  return out;
}

// The distance from p to a densely sampled ground-truth polyline.
double distanceTo(const Polyline3& truth, const Vec3& p) {
  return skein::testing::distanceToPolyline<3>(p, truth);
}

TEST(SkipCurvature, VariationOfKnownCurves) {
  // A circle has constant curvature: no variation; a straight line neither.
  EXPECT_NEAR(curvatureVariation(circle(Vec3::UnitX(), Vec3::UnitY(), 2.0, 64)), 0.0, 1e-9);
  Polyline3 line;
  for (int k = 0; k < 10; ++k) {
    line.emplace_back(k, 0.0, 0.0);
  }
  EXPECT_NEAR(curvatureVariation(line), 0.0, 1e-12);
  // A straight line, then a quarter circle of radius 1 (curvature 0 -> 1 -> 0 at the ends):
  // about 2 in total (up by 1, down by 1).
  Polyline3 bend = {{-3.0, 0.0, 0.0}, {-2.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}};
  for (int k = 0; k <= 64; ++k) {
    const double a = 0.5 * std::numbers::pi * k / 64.0;
    bend.emplace_back(std::sin(a), 1.0 - std::cos(a), 0.0);
  }
  bend.emplace_back(1.0, 2.0, 0.0);
  bend.emplace_back(1.0, 3.0, 0.0);
  EXPECT_NEAR(curvatureVariation(bend), 2.0, 0.1);
}

TEST(SkipSegmentGraph, BadInput) {
  const TestScene scene(std::vector<Ball>{Ball{}});
  VertexEstimate tiny;
  tiny.samples.resize(1);
  EXPECT_THROW(buildSegmentGraph(scene.view(), test::orthoCamera(), tiny, {}), InputError);
  EXPECT_THROW(bestPath(SegmentGraph{}), InputError);
}

// Ground truth: a great circle of the offset sphere |p| = 1.3 around the unit sphere, tilted 60
// degrees out of the image plane, seen orthographically from +z: its projection is an ellipse
// that passes over the sphere twice, once in front (z > 0) and once behind (z < 0). The off rays
// reach 0.3 from the sphere at most, so the inferred height is the circle's.
struct TiltedCircle {
  TestScene scene{std::vector<Ball>{Ball{}}};
  view::Camera camera = test::orthoCamera();
  Vec3 e1 = Vec3::UnitX();
  Vec3 e2 = Vec3(0.0, std::cos(std::numbers::pi / 3.0), std::sin(std::numbers::pi / 3.0));
  Polyline3 truth = circle(e1, e2, 1.3, 2000, -0.5 * std::numbers::pi, 1.5 * std::numbers::pi);
  VertexEstimate estimate;
  SegmentGraph graph;

  // Drawn once round from theta = 0 (off the sphere, right of it on the screen, where the ray
  // passes 0.3 from it): a closed stroke. `open` draws from -20 to 380 degrees instead.
  explicit TiltedCircle(bool open = false) {
    const Polyline3 drawn = open ? circle(e1, e2, 1.3, 400, -std::numbers::pi / 9.0,
                                          2.0 * std::numbers::pi + std::numbers::pi / 9.0)
                                 : circle(e1, e2, 1.3, 360);
    estimate = estimateVertices(scene.view(), camera, test::projectAll(camera, drawn), {});
    graph = buildSegmentGraph(scene.view(), camera, estimate, {});
  }
};

TEST(SkipSegmentGraph, TiltedCircleWrapsBehindTheSphere) {
  const TiltedCircle c;
  ASSERT_EQ(c.graph.segmentCount, 2U);
  const SkipPath path = bestPath(c.graph);
  ASSERT_EQ(path.points.size(), c.estimate.samples.size());
  ASSERT_EQ(path.alternatives.size(), 2U);
  EXPECT_GE(path.alternatives[0], 2U);
  EXPECT_GE(path.alternatives[1], 2U);
  // One pass in front, one behind, as the circle does (Fig. 10: the curve keeps turning).
  double zFirst = 0.0;
  double zSecond = 0.0;
  double worst = 0.0;
  double worstOn = 0.0;
  // Segment 0 passes in front in the truth (theta = 90 degrees: z > 0); the mirror circle (z
  // negated) projects to the same ellipse and is as good an answer.
  double zSegment0 = 0.0;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    zSegment0 += path.segment[i] == 0 ? path.points[i].z() : 0.0;
  }
  const bool mirrored = zSegment0 < 0.0;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    if (path.segment[i] == 0) {
      zFirst += path.points[i].z();
    }
    if (path.segment[i] == 1) {
      zSecond += path.points[i].z();
    }
    const Vec3& p = path.points[i];
    const Vec3 q = mirrored ? Vec3(p.x(), p.y(), -p.z()) : p;
    worst = std::max(worst, distanceTo(c.truth, q));
    if (path.segment[i] >= 0) {
      worstOn = std::max(worstOn, distanceTo(c.truth, q));
    }
  }
  EXPECT_TRUE((zFirst > 0.0) != (zSecond > 0.0)) << zFirst << " " << zSecond;
  // The on segments lie on the circle within 2 % of the sphere's size (diameter 2); the off
  // segments, linear in depth (Sec. 5.2) before any smoothing, within 4 %.
  EXPECT_LT(worstOn, 0.04) << worstOn;
  RecordProperty("worst_on", std::to_string(worstOn));
  RecordProperty("worst", std::to_string(worst));
  EXPECT_LT(worst, 0.08) << worst;
  EXPECT_TRUE(c.estimate.closed);
  EXPECT_FALSE(c.graph.wrapEdges.empty());
}

TEST(SkipSegmentGraph, OpenTiltedCircleWrapsToo) {
  const TiltedCircle c(true);
  EXPECT_FALSE(c.estimate.closed);
  const SkipPath path = bestPath(c.graph);
  ASSERT_EQ(path.chosen.size(), 2U);
  double zFirst = 0.0;
  double zSecond = 0.0;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    (path.segment[i] == 0 ? zFirst : zSecond) += path.segment[i] >= 0 ? path.points[i].z() : 0.0;
  }
  // One pass in front, one behind (the circle or its mirror, which project alike).
  EXPECT_TRUE((zFirst > 0.0) != (zSecond > 0.0)) << zFirst << " " << zSecond;
}

TEST(SkipSegmentGraph, ForcedChoiceMovesASegmentToTheOtherSide) {
  const TiltedCircle c(true);
  const SkipPath automatic = bestPath(c.graph);
  ASSERT_EQ(automatic.chosen.size(), 2U);
  for (int k = 0; k < 2; ++k) {
    std::vector<int> forced(2, -1);
    forced[static_cast<std::size_t>(k)] = automatic.chosen[static_cast<std::size_t>(k)] + 1;
    const SkipPath moved = bestPath(c.graph, forced);
    EXPECT_NE(moved.chosen[static_cast<std::size_t>(k)],
              automatic.chosen[static_cast<std::size_t>(k)]);
    // The segment's vertices switch sides of the sphere.
    for (std::size_t i = 0; i < moved.points.size(); ++i) {
      if (moved.segment[i] == k) {
        EXPECT_LT(moved.points[i].z() * automatic.points[i].z(), 0.0) << k << " " << i;
      }
    }
  }
}

// Fig. 8: a small ball in front of a large one; the row crosses the large one, the small one and
// the large one again. A bridge skips the small ball's sequence, behind it.
TEST(SkipSegmentGraph, BridgesDepthDiscontinuities) {
  const TestScene scene({{{0.0, 0.0, 1.5}, 0.3}, {{0.0, 0.0, -1.0}, 1.0}});
  const view::Camera cam = test::orthoCamera();
  const std::vector<Vec2> stroke = {{160.0, 380.0}, {640.0, 380.0}};
  const VertexEstimate est = estimateVertices(scene.view(), cam, stroke, {});
  const SegmentGraph graph = buildSegmentGraph(scene.view(), cam, est, {});
  ASSERT_EQ(graph.segmentCount, 3U);
  bool bridge = false;
  for (const SegmentEdge& e : graph.edges) {
    bridge = bridge || e.bridge;
    if (e.bridge) {
      for (const Vec3& p : e.points) {
        EXPECT_LT(p.z(), 1.5 - 0.3);  // behind the small ball
      }
    }
  }
  EXPECT_TRUE(bridge);
  const SkipPath path = bestPath(graph);
  for (const Vec3& p : path.points) {
    EXPECT_TRUE(std::isfinite(p.z()));
  }
}

TEST(SkipSegmentGraph, StaysBoundedOnADenseScene) {
  // 3 layers of 6 x 6 small balls: rays meet up to three of them.
  std::vector<Ball> balls;
  for (int z = 0; z < 3; ++z) {
    for (int y = 0; y < 6; ++y) {
      for (int x = 0; x < 6; ++x) {
        balls.push_back({{-1.25 + 0.5 * x + 0.17 * z, -1.25 + 0.5 * y + 0.11 * z, -1.0 * z}, 0.18});
      }
    }
  }
  const TestScene scene(balls, true);
  const view::Camera cam = test::orthoCamera();
  std::vector<Vec2> zigzag;
  for (int k = 0; k <= 12; ++k) {
    zigzag.emplace_back(120.0 + 45.0 * k, k % 2 == 0 ? 150.0 : 650.0);
  }
  SkipOptions options;
  options.maxNodes = 300;
  options.maxEdges = 1500;
  const VertexEstimate est = estimateVertices(scene.view(), cam, zigzag, options);
  const SegmentGraph graph = buildSegmentGraph(scene.view(), cam, est, options);
  EXPECT_GT(graph.segmentCount, 20U);
  EXPECT_LE(graph.nodes.size(), options.maxNodes);
  EXPECT_LE(graph.edges.size(), options.maxEdges);
  const SkipPath path = bestPath(graph);
  EXPECT_EQ(path.points.size(), est.samples.size());
  // With the default limits it is bounded too.
  const SegmentGraph full = buildSegmentGraph(scene.view(), cam, est, {});
  EXPECT_LE(full.nodes.size(), SkipOptions{}.maxNodes);
  EXPECT_LE(full.edges.size(), SkipOptions{}.maxEdges);
}

TEST(SkipSegmentGraph, NoIntersectGivesAPlanarStroke) {
  const TestScene scene(std::vector<Ball>{Ball{}});
  const view::Camera cam = test::orthoCamera();
  SkipOptions options;
  options.noIntersect = true;
  const VertexEstimate est = estimateVertices(
      scene.view(), cam, std::vector<Vec2>{{100.0, 400.0}, {700.0, 420.0}}, options);
  const SkipPath path = bestPath(buildSegmentGraph(scene.view(), cam, est, options));
  ASSERT_EQ(path.points.size(), est.samples.size());
  for (const Vec3& p : path.points) {
    EXPECT_NEAR(cam.viewDepth(p), cam.viewDepth(path.points.front()), 1e-9);
    EXPECT_LT(std::abs(p.z()), 1.0);  // at the depth of the sphere
  }
}

}  // namespace
}  // namespace skein::tools::skip
