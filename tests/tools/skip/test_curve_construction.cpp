#include "skein/error.h"
#include "skein/tools/skip/curve_construction.h"

#include "support/polyline_distance.h"
#include "support/session_builders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::tools::skip {
namespace {

using skein::testing::distanceToPolyline;
using skein::testing::projectAll;

const Vec3 kCenter(0.0, 0.0, 0.0);
constexpr double kRadius = 1.0;

view::Camera frontCamera() {
  return view::Camera::lookAt({0.0, 0.0, 6.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 40.0, 800, 600);
}

// The exact distance to the sphere surface of radius kRadius about kCenter.
double sphereDistance(const Vec3& p) {
  return std::abs((p - kCenter).norm() - kRadius);
}

// A circle of radius r tilted 30 degrees about x, about the sphere's centre: on the offset
// surface at height r - kRadius. `turn` of a full turn, n samples.
std::vector<Vec3> tiltedCircle(double r, int n, double turn) {
  const double tilt = std::numbers::pi / 6.0;
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * turn * i / (turn < 1.0 ? n - 1 : n);
    const Vec3 flat(r * std::cos(a), r * std::sin(a), 0.0);
    out.emplace_back(flat.x(), std::cos(tilt) * flat.y(), std::sin(tilt) * flat.y());
  }
  return out;
}

TEST(CatmullRom, PassesThroughEveryPointAndFollowsACircle) {
  const std::vector<Vec3> circle = tiltedCircle(1.5, 24, 1.0);
  const int perSpan = 6;
  const Polyline3 open = catmullRom(circle, perSpan, false);
  ASSERT_EQ(open.size(), (circle.size() - 1) * perSpan + 1);
  for (std::size_t k = 0; k < circle.size(); ++k) {
    EXPECT_LT((open[k * perSpan] - circle[k]).norm(), 1e-12) << k;
  }
  const Polyline3 loop = catmullRom(circle, perSpan, true);
  ASSERT_EQ(loop.size(), circle.size() * perSpan);
  // Between the points it stays on the circle (radius 1.5 about the centre) to 0.1 %.
  for (const Vec3& p : loop) {
    EXPECT_NEAR(p.norm(), 1.5, 1.5e-3);
  }
}

TEST(CatmullRom, CoincidentPointsAndBadInput) {
  const Polyline3 pts = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)};
  for (const Vec3& p : catmullRom(pts, 4)) {
    EXPECT_TRUE(p.allFinite());
  }
  EXPECT_THROW(catmullRom({Vec3::Zero()}, 4), InputError);
  EXPECT_THROW(catmullRom(pts, 0), InputError);
}

// The largest pixel distance of the curve's projection from the sketch.
double pixelDeviation(const view::Camera& camera, const Polyline3& curve,
                      const std::vector<Vec2>& sketch) {
  double worst = 0.0;
  for (const Vec2& p : projectAll(camera, curve)) {
    worst = std::max(worst, distanceToPolyline<2>(p, sketch));
  }
  return worst;
}

// A path as the segment graph would give it: the true curve's points pushed along their own
// viewing rays by a zig-zag in depth (so the sketch is kept exactly and only depth is noisy).
struct NoisyPath {
  CurveConstructionInput input;
  std::vector<Vec3> truth;
};

NoisyPath noisyPath(const view::Camera& camera, double r, int n, double turn, double noise) {
  NoisyPath out;
  out.truth = tiltedCircle(r, n, turn);
  out.input.pixels = projectAll(camera, out.truth);
  for (std::size_t i = 0; i < out.truth.size(); ++i) {
    const Vec3 dir = (out.truth[i] - camera.eye).normalized();
    const double push = (i % 2 == 0 ? 1.0 : -1.0) * noise;
    out.input.points.emplace_back(out.truth[i] + push * dir);
    out.input.heights.push_back(r - kRadius);
  }
  return out;
}

TEST(CurveConstruction, SmoothingKeepsProjectionAndHeightAndSettles) {
  const view::Camera camera = frontCamera();
  const NoisyPath path = noisyPath(camera, 1.4, 60, 0.75, 0.03);
  const ConstructedCurve curve =
      constructCurve(path.input, camera, sphereDistance, SmoothingOptions{}, false);
  ASSERT_EQ(curve.points.size(), path.input.points.size());
  EXPECT_TRUE(curve.settled);
  EXPECT_LE(curve.iterations, 512);
  // The projection stays on the sketch within a pixel.
  EXPECT_LT(pixelDeviation(camera, curve.points, path.input.pixels), 1.0);
  // The zig-zag in depth is smoothed away: away from the ends (two vertices each, held by one
  // neighbour only) to less than half the noise, and everywhere to less than it.
  double worst = 0.0;
  double worstInterior = 0.0;
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    const double d = distanceToPolyline<3>(curve.points[i], path.truth);
    worst = std::max(worst, d);
    if (i >= 2 && i + 2 < curve.points.size()) {
      worstInterior = std::max(worstInterior, d);
    }
  }
  EXPECT_LT(worstInterior, 0.5 * 0.03);
  EXPECT_LT(worst, 0.03);
  // The height (0.4 above the sphere) is kept to 2 % of the sphere's diameter.
  for (const Vec3& p : curve.points) {
    EXPECT_NEAR(sphereDistance(p), 0.4, 0.04);
  }
  // Nearly equal 3D spacing (the resampling's, kept by the continuity term): within 20 % of the
  // mean edge.
  double mean = 0.0;
  for (std::size_t i = 1; i < curve.points.size(); ++i) {
    mean += (curve.points[i] - curve.points[i - 1]).norm() /
            static_cast<double>(curve.points.size() - 1);
  }
  for (std::size_t i = 1; i < curve.points.size(); ++i) {
    EXPECT_NEAR((curve.points[i] - curve.points[i - 1]).norm(), mean, 0.2 * mean);
  }
}

TEST(CurveConstruction, HeightTermPullsTowardsTheHeight) {
  // A straight path across in front of the sphere at the wrong height: the height term moves it
  // towards the stroke's height along the sketch rays, never off them.
  const view::Camera camera = frontCamera();
  CurveConstructionInput input;
  for (int i = 0; i < 40; ++i) {
    const Vec3 p(-1.5 + 3.0 * i / 39.0, 0.2, 1.3);
    input.points.push_back(p);
    input.pixels.emplace_back(camera.project(p).head<2>());
    input.heights.push_back(0.45);
  }
  SmoothingOptions options;
  const ConstructedCurve curve = constructCurve(input, camera, sphereDistance, options, false);
  EXPECT_LT(pixelDeviation(camera, curve.points, input.pixels), 1.0);
  // Where the ray passes the sphere, the distance moved towards 0.45 from the start's.
  const std::size_t mid = input.points.size() / 2;
  EXPECT_LT(std::abs(sphereDistance(curve.points[mid]) - 0.45),
            std::abs(sphereDistance(input.points[mid]) - 0.45));
}

TEST(CurveConstruction, DrawingRunsThirtyTwoIterationsAndLoopsClose) {
  const view::Camera camera = frontCamera();
  NoisyPath path = noisyPath(camera, 1.3, 40, 1.0, 0.02);
  path.input.closed = true;
  SmoothingOptions descent;
  descent.solver = SmoothingSolver::GradientDescent;
  EXPECT_EQ(constructCurve(path.input, camera, sphereDistance, descent, true).iterations, 32);
  // The implicit flow covers the same 32 iterations in one frame.
  const ConstructedCurve drawing =
      constructCurve(path.input, camera, sphereDistance, SmoothingOptions{}, true);
  EXPECT_EQ(drawing.iterations, 32);
  EXPECT_LT(pixelDeviation(camera, drawing.points, path.input.pixels), 1.5);
  // A loop: the last vertex is one spacing from the first.
  EXPECT_NEAR((drawing.points.back() - drawing.points.front()).norm(), drawing.spacing,
              0.3 * drawing.spacing);
  // Deterministic.
  const ConstructedCurve again =
      constructCurve(path.input, camera, sphereDistance, SmoothingOptions{}, true);
  EXPECT_EQ(drawing.points, again.points);
}

// The largest distance between corresponding vertices of two curves, in spacings of the first.
double largestGap(const ConstructedCurve& a, const ConstructedCurve& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    worst = std::max(worst, (a.points[i] - b.points[i]).norm());
  }
  return worst / a.spacing;
}

TEST(CurveConstruction, ImplicitFlowFollowsThePapersGradientDescent) {
  // The implicit frames integrate the same flow as the paper's explicit descent (512 iterations
  // of step 8), so both end near the same curve, with the same or lower energy, open or closed,
  // pinned or not; the descent's own result is the reference.
  const view::Camera camera = frontCamera();
  SmoothingOptions descent;
  descent.solver = SmoothingSolver::GradientDescent;
  SmoothingOptions none;
  none.maxIterations = 0;
  NoisyPath open = noisyPath(camera, 1.4, 60, 0.75, 0.03);
  NoisyPath loop = noisyPath(camera, 1.3, 40, 1.0, 0.02);
  loop.input.closed = true;
  NoisyPath pinned = noisyPath(camera, 1.4, 30, 0.5, 0.03);
  pinned.input.pinFirst = true;
  pinned.input.pinLast = true;
  for (const NoisyPath* path : {&open, &loop, &pinned}) {
    const CurveConstructionInput& in = path->input;
    const ConstructedCurve flow = constructCurve(in, camera, sphereDistance, {}, false);
    const ConstructedCurve reference = constructCurve(in, camera, sphereDistance, descent, false);
    const ConstructedCurve start = constructCurve(in, camera, sphereDistance, none, false);
    EXPECT_EQ(start.iterations, 0);
    EXPECT_LE(flow.iterations, 512);
    const double gap = largestGap(reference, flow);
    const double e0 = smoothingEnergy(start, in, camera, sphereDistance, {});
    const double eFlow = smoothingEnergy(flow, in, camera, sphereDistance, {});
    const double eRef = smoothingEnergy(reference, in, camera, sphereDistance, {});
    // Measured 0.09, 0.01 and 0.06 spacings (the descent settles after 32 to 64 iterations, the
    // flow after its first 128-iteration frame or two); the unsmoothed path is ~0.2 away.
    EXPECT_LT(gap, 0.15);
    EXPECT_LT(eFlow, e0);
    EXPECT_LT(eFlow, eRef * 1.01);
    if (in.pinFirst) {
      EXPECT_EQ(flow.points.front(), in.points.front());
      EXPECT_EQ(flow.points.back(), in.points.back());
    }
  }
}

TEST(CurveConstruction, PinnedEndsStayAndEmptyDistanceWorks) {
  const view::Camera camera = frontCamera();
  NoisyPath path = noisyPath(camera, 1.4, 30, 0.5, 0.03);
  path.input.pinFirst = true;
  path.input.pinLast = true;
  const ConstructedCurve curve = constructCurve(path.input, camera, {}, SmoothingOptions{}, false);
  EXPECT_EQ(curve.points.front(), path.input.points.front());
  EXPECT_EQ(curve.points.back(), path.input.points.back());
  EXPECT_LT(pixelDeviation(camera, curve.points, path.input.pixels), 1.0);
}

TEST(CurveConstruction, BadInput) {
  const view::Camera camera = frontCamera();
  CurveConstructionInput one;
  one.points = {Vec3::Zero()};
  one.pixels = {Vec2::Zero()};
  one.heights = {0.0};
  EXPECT_THROW(constructCurve(one, camera, {}, {}, false), InputError);
  CurveConstructionInput mismatched;
  mismatched.points = {Vec3::Zero(), Vec3::UnitX()};
  mismatched.pixels = {Vec2::Zero()};
  mismatched.heights = {0.0, 0.0};
  EXPECT_THROW(constructCurve(mismatched, camera, {}, {}, false), InputError);
  CurveConstructionInput nan = mismatched;
  nan.pixels = {Vec2::Zero(), Vec2::Zero()};
  nan.points[1].x() = std::nan("");
  EXPECT_THROW(constructCurve(nan, camera, {}, {}, false), InputError);
  // Coincident points: no crash, no hang, finite output.
  CurveConstructionInput same;
  same.points = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  same.pixels = {Vec2(400, 300), Vec2(400, 300), Vec2(400, 300)};
  same.heights = {0.0, 0.0, 0.0};
  const ConstructedCurve curve = constructCurve(same, camera, sphereDistance, {}, false);
  for (const Vec3& p : curve.points) {
    EXPECT_TRUE(p.allFinite());
  }
}

}  // namespace
}  // namespace skein::tools::skip
