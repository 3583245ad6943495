#include "skein/error.h"
#include "skein/tools/skip/vertex_estimation.h"

#include "tools/skip/skip_test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace skein::tools::skip {
namespace {

using test::Ball;
using test::TestScene;

// A horizontal pixel stroke at row y from x0 to x1.
std::vector<Vec2> row(double y, double x0, double x1) {
  return {{x0, y}, {x1, y}};
}

TEST(SkipResample, EquidistantSamplesFromTheFirstPoint) {
  const auto s = resampleStroke({{0.0, 0.0}, {30.0, 0.0}, {30.0, 70.0}}, 10.0);
  ASSERT_EQ(s.size(), 11U);  // 100 px of arc length
  for (std::size_t i = 1; i < s.size(); ++i) {
    // Equal arc-length steps (the corner sample lies exactly on it).
    const double step = std::abs(s[i].x() - s[i - 1].x()) + std::abs(s[i].y() - s[i - 1].y());
    EXPECT_NEAR(step, 10.0, 1e-9) << i;
  }
  EXPECT_TRUE(s.back().isApprox(Vec2(30.0, 70.0)));
  // A remainder shorter than half a step moves the last sample onto the last point.
  const auto t = resampleStroke({{0.0, 0.0}, {23.0, 0.0}}, 10.0);
  ASSERT_EQ(t.size(), 3U);
  EXPECT_DOUBLE_EQ(t.back().x(), 23.0);
}

TEST(SkipResample, BadInput) {
  EXPECT_THROW(resampleStroke({{1.0, 1.0}}, 10.0), InputError);
  EXPECT_THROW(resampleStroke({{1.0, 1.0}, {1.0, 1.0}}, 10.0), InputError);
  EXPECT_THROW(resampleStroke({{0.0, 0.0}, {std::nan(""), 1.0}}, 10.0), InputError);
  EXPECT_THROW(resampleStroke({{0.0, 0.0}, {10.0, 1.0}}, 0.0), InputError);
  SkipOptions bad;
  bad.midpointRelativeDepth = -1.0;
  EXPECT_THROW(bad.validate(), InputError);
  const TestScene scene(std::vector<Ball>{Ball{}});
  EXPECT_THROW(
      estimateVertices(scene.view(), test::orthoCamera(), std::vector<RaySample>(1), SkipOptions{}),
      InputError);
}

// Ground truth: with an orthographic camera on +z, the ray through pixel (x, y) is the line
// parallel to z through world (x, y); it hits the unit sphere when x^2 + y^2 < 1.
TEST(SkipVertexEstimation, OnAndOffSequencesOfASphere) {
  const TestScene scene(std::vector<Ball>{Ball{}});
  const view::Camera cam = test::orthoCamera();
  const VertexEstimate est = estimateVertices(scene.view(), cam, row(400.0, 100.0, 700.0), {});
  ASSERT_EQ(est.sequences.size(), 3U);
  EXPECT_FALSE(est.sequences[0].on);
  EXPECT_TRUE(est.sequences[1].on);
  EXPECT_FALSE(est.sequences[2].on);
  EXPECT_FALSE(est.sequences[1].discontinuityBefore || est.sequences[1].discontinuityAfter);
  for (std::size_t i = 0; i < est.samples.size(); ++i) {
    const double r = test::lineDistance(est.samples[i].ray, Vec3::Zero());
    if (std::abs(r - 1.0) > 0.01) {
      EXPECT_EQ(est.on[i], r < 1.0) << i;
    }
  }
}

TEST(SkipVertexEstimation, OffHeightIsTheLargestRayDistance) {
  const TestScene scene(std::vector<Ball>{Ball{}});
  const view::Camera cam = test::perspectiveCamera();
  // A stroke above the sphere whose rays pass 0.15-0.6 from it.
  const std::vector<Vec2> stroke = {{150.0, 150.0}, {400.0, 100.0}, {650.0, 150.0}};
  const VertexEstimate est = estimateVertices(scene.view(), cam, stroke, {});
  ASSERT_EQ(est.sequences.size(), 1U);
  double expected = 0.0;
  for (const RaySample& s : est.samples) {
    const double d = test::lineDistance(s.ray, Vec3::Zero()) - 1.0;  // line to centre - r
    EXPECT_NEAR(s.rayDistance, d, 2e-3 + 5e-3 * d);
    expected = std::max(expected, d);
  }
  EXPECT_NEAR(est.sequences[0].height, expected, 2e-3 + 5e-3 * expected);
  for (double h : est.heights) {
    EXPECT_DOUBLE_EQ(h, est.sequences[0].height);
  }
}

TEST(SkipVertexEstimation, RayDistancesOverTheWholeViewMatchTheLinesDistances) {
  // Ground truth: two balls far apart in a wide view; each ray's distance is its line's distance
  // to the nearer centre minus that radius (both balls lie ahead of the camera). Rays through
  // every part of the image: past the workspace's corners (where the nearest point of a ray
  // lies outside the box), between the balls, and far beyond both far bands (exact queries).
  const std::vector<Ball> balls = {Ball{{-3.0, 0.0, 0.0}, 0.5}, Ball{{3.0, 1.0, -2.0}, 0.8}};
  const TestScene scene(balls);
  const view::Camera cam =
      view::Camera::lookAt({0.0, 0.0, 12.0}, Vec3::Zero(), Vec3::UnitY(), 70.0, 800, 800);
  std::vector<Vec2> pixels;
  for (double y = 10.0; y < 800.0; y += 40.0) {
    for (double x = 10.0; x < 800.0; x += 40.0) {
      pixels.emplace_back(x, y);
    }
  }
  const std::vector<RaySample> samples = castRays(scene.view(), cam, pixels, SkipOptions{});
  ASSERT_EQ(samples.size(), pixels.size());
  int missed = 0;
  double largest = 0.0;
  for (const RaySample& s : samples) {
    if (!s.hitT.empty()) {
      continue;
    }
    ++missed;
    double d = std::numeric_limits<double>::max();
    for (const Ball& b : balls) {
      d = std::min(d, test::lineDistance(s.ray, b.center) - b.radius);
    }
    largest = std::max(largest, d);
    // The search's tolerance (2 % of the value, 10^-3 of the workspace) and the fields' error.
    EXPECT_NEAR(s.rayDistance, d, 0.01 + 0.025 * d) << s.pixel.transpose();
    double atClosest = std::numeric_limits<double>::max();  // the distance where it was found
    for (const Ball& b : balls) {
      atClosest = std::min(atClosest, (s.ray.at(s.closestT) - b.center).norm() - b.radius);
    }
    EXPECT_NEAR(atClosest, s.rayDistance, 0.01 + 0.025 * d);
  }
  EXPECT_GT(missed, 300);
  EXPECT_GT(largest, 3.0);  // far beyond the far bands (half a ball's box diagonal)
}

TEST(SkipVertexEstimation, CandidatesLieOnTheOffsetSphere) {
  const TestScene scene(std::vector<Ball>{Ball{}});
  const view::Camera cam = test::orthoCamera();
  // Off on the left (its rays reach 0.3 from the sphere at x = -1.3), across, off on the right
  // (0.2 at x = 1.2): the on heights interpolate from 0.3 to 0.2.
  const VertexEstimate est = estimateVertices(scene.view(), cam, row(400.0, 140.0, 640.0), {});
  ASSERT_EQ(est.sequences.size(), 3U);
  EXPECT_NEAR(est.sequences[0].height, 0.3, 2e-3);
  EXPECT_NEAR(est.sequences[2].height, 0.2, 2e-3);
  const Sequence& on = est.sequences[1];
  double previous = 0.31;
  for (std::size_t i = on.begin; i < on.end; ++i) {
    const double h = est.heights[i];
    EXPECT_LE(h, previous + 1e-12);
    EXPECT_GE(h, 0.2 - 2e-3);
    previous = h;
    // Exactly the front and the back crossing of |p| = 1 + h.
    ASSERT_EQ(est.candidates[i].size(), 2U) << i;
    const CandidateVertex& front = est.candidates[i][0];
    const CandidateVertex& back = est.candidates[i][1];
    EXPECT_TRUE(front.entering);
    EXPECT_FALSE(back.entering);
    EXPECT_FALSE(front.discarded || back.discarded);
    EXPECT_GT(front.point.z(), 0.0);
    EXPECT_LT(back.point.z(), 0.0);
    EXPECT_NEAR(front.point.norm(), 1.0 + h, 4e-3) << i;
    EXPECT_NEAR(back.point.norm(), 1.0 + h, 4e-3) << i;
    EXPECT_GT(front.gradient.dot(front.point.normalized()), 0.95);
  }
}

// Two balls one behind the other: the exit of the first before the entry of the second is the
// in-between vertex near a back face: discarded, but kept.
TEST(SkipVertexEstimation, InBetweenVertexIsDiscardedButKept) {
  const TestScene scene({{{0.0, 0.0, 2.0}, 0.6}, {{0.0, 0.0, -1.0}, 1.0}});
  const view::Camera cam = test::orthoCamera();
  const VertexEstimate est = estimateVertices(scene.view(), cam, row(400.0, 180.0, 620.0), {});
  bool sawFour = false;
  for (std::size_t i = 0; i < est.samples.size(); ++i) {
    const auto& c = est.candidates[i];
    if (c.size() != 4) {
      continue;
    }
    sawFour = true;
    EXPECT_FALSE(c[0].discarded);
    EXPECT_TRUE(c[1].discarded);  // behind the front ball, near its back face
    EXPECT_FALSE(c[2].discarded);
    EXPECT_FALSE(c[3].discarded);
    EXPECT_LT(c[1].point.z(), 2.0);  // behind the front ball's centre, before the back ball
    EXPECT_GT(c[1].point.z(), c[2].point.z());
  }
  EXPECT_TRUE(sawFour);
}

// Ground truth of Fig. 4: a small ball in front of a large one; a row across both is on all the
// way but jumps in depth at the small ball's silhouette: three on sequences.
TEST(SkipVertexEstimation, SplitsOnSequencesAtDepthDiscontinuities) {
  const TestScene scene({{{0.0, 0.0, 1.0}, 0.4}, {{0.0, 0.0, -1.0}, 1.0}});
  const view::Camera cam = test::orthoCamera();
  const VertexEstimate est = estimateVertices(scene.view(), cam, row(400.0, 260.0, 540.0), {});
  ASSERT_EQ(est.sequences.size(), 3U);
  for (const Sequence& s : est.sequences) {
    EXPECT_TRUE(s.on);
  }
  EXPECT_TRUE(est.sequences[0].discontinuityAfter);
  EXPECT_TRUE(est.sequences[1].discontinuityBefore);
  EXPECT_TRUE(est.sequences[1].discontinuityAfter);
  EXPECT_TRUE(est.sequences[2].discontinuityBefore);
  // The middle one is the small ball (x within +-0.4).
  for (std::size_t i = est.sequences[1].begin; i < est.sequences[1].end; ++i) {
    EXPECT_LT(std::abs(est.samples[i].ray.origin.x()), 0.41);
  }
  // A stroke that starts and ends on a surface has height zero there.
  EXPECT_DOUBLE_EQ(est.heights.front(), 0.0);
  EXPECT_DOUBLE_EQ(est.heights.back(), 0.0);
  // It starts in front: only the front vertices of the first sequence stay in the graph.
  for (std::size_t i = est.sequences[0].begin; i < est.sequences[0].end; ++i) {
    for (const CandidateVertex& c : est.candidates[i]) {
      EXPECT_EQ(c.discarded, c.order != 0);
    }
  }
}

TEST(SkipVertexEstimation, SteepButContinuousDepthIsNotSplit) {
  // Across the whole unit sphere, silhouette to silhouette: steep near the rim, continuous.
  const TestScene scene(std::vector<Ball>{Ball{}});
  const VertexEstimate est =
      estimateVertices(scene.view(), test::perspectiveCamera(), row(400.0, 150.0, 650.0), {});
  std::size_t onCount = 0;
  for (const Sequence& s : est.sequences) {
    onCount += s.on ? 1 : 0;
  }
  EXPECT_EQ(onCount, 1U);
}

TEST(SkipVertexEstimation, TinyGeometryAndNoIntersect) {
  // A ball 3 px across: one ray at most hits it, and one ray is ignored by default.
  const TestScene scene({{{0.0, 0.0, 0.0}, 0.008}, {{1.5, 1.5, 0.0}, 0.3}});
  const view::Camera cam = test::orthoCamera();
  const VertexEstimate est = estimateVertices(scene.view(), cam, row(400.0, 300.0, 500.0), {});
  ASSERT_EQ(est.sequences.size(), 1U);
  EXPECT_FALSE(est.sequences[0].on);
  SkipOptions keep;
  keep.ignoredRays = 0;
  const VertexEstimate kept = estimateVertices(scene.view(), cam, row(400.0, 300.0, 500.0), keep);
  EXPECT_EQ(kept.sequences.size(), 3U);
  // no_intersect: a row across the unit sphere is all off.
  const TestScene ball(std::vector<Ball>{Ball{}});
  SkipOptions none;
  none.noIntersect = true;
  const VertexEstimate off = estimateVertices(ball.view(), cam, row(400.0, 100.0, 700.0), none);
  ASSERT_EQ(off.sequences.size(), 1U);
  EXPECT_FALSE(off.sequences[0].on);
}

}  // namespace
}  // namespace skein::tools::skip
