// Ground truth for the skip tool with two objects (issue 10, "Tests"): a curve that passes in
// front of one sphere and behind another, built analytically, projected into the view and
// replayed through the session.

#include "skein/session/session.h"
#include "skein/tools/skip/skip_tool.h"

#include "support/polyline_distance.h"
#include "support/session_builders.h"
#include "tools/skip/skip_test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace skein::tools::skip {
namespace {

using skein::testing::distanceToPolyline;
using skein::testing::projectAll;
using skein::testing::strokeThrough;
using test::lastCurve;
using test::orthoCamera;  // on +z, orthographic, 800 x 800 px over 4 world units

// Two spheres of radius 0.5 side by side on the x axis, 0.4 apart (centres at x = -0.7 and 0.7),
// seen orthographically from +z (800 x 800 px over 4 world units).
constexpr double kSphereRadius = 0.5;
constexpr double kHeight = 0.2;  // half the gap: the largest distance of a ray between them
constexpr double kCentre = kSphereRadius + kHeight;
constexpr double kOffset = kSphereRadius + kHeight;  // the offset spheres the curve lies on

session::Session twoSpheres(const view::Camera& camera) {
  session::SceneSpec scene;
  nlohmann::json left = {
      {"radius", kSphereRadius}, {"center", {-kCentre, 0.0, 0.0}}, {"resolution", 96}};
  nlohmann::json right = {
      {"radius", kSphereRadius}, {"center", {kCentre, 0.0, 0.0}}, {"resolution", 96}};
  scene.layers.push_back(
      {"base",
       {{"builtin:sphere", left, Mat4::Identity()}, {"builtin:sphere", right, Mat4::Identity()}}});
  session::Session s(std::move(scene));
  s.apply(session::CameraEvent{camera});
  return s;
}

// The analytic curve: over the left sphere on the `side` (+1 front, -1 back) of its offset sphere
// |p - cL| = 0.7, over the right sphere on the other side of its offset sphere, joined by the
// straight line between the last and first points seen over the spheres (x = -0.2 and 0.2). Its
// projection is the segment y = 0, x in [x0, x1].
Polyline3 weave(double side, double x0, double x1, int n) {
  const auto arc = [](double x, double centre) {
    const double d = x - centre;
    return std::sqrt(std::max(0.0, kOffset * kOffset - d * d));
  };
  const double zJoin = arc(-kHeight, -kCentre);  // the left sphere's silhouette, x = -0.2
  Polyline3 out;
  for (int i = 0; i < n; ++i) {
    const double x = x0 + (x1 - x0) * i / (n - 1);
    double z = 0.0;
    if (x <= -kHeight) {
      z = side * arc(x, -kCentre);
    } else if (x >= kHeight) {
      z = -side * arc(x, kCentre);
    } else {
      z = side * zJoin * (-x / kHeight);  // the line through (0, 0, 0)
    }
    out.emplace_back(x, 0.0, z);
  }
  return out;
}

// A straight stroke along y = 0 from x0 to x1, one point every 2 px.
std::vector<Vec2> strokeAlong(const view::Camera& camera, double x0, double x1) {
  const int n = static_cast<int>(std::round((x1 - x0) * 100.0)) + 1;
  Polyline3 line;
  for (int i = 0; i < n; ++i) {
    line.emplace_back(x0 + (x1 - x0) * i / (n - 1), 0.0, 0.0);
  }
  return projectAll(camera, line);
}

// The largest distance of the vertices of `curve` with x in [lo, hi] from `truth`.
double farthestBetween(const Polyline3& curve, const Polyline3& truth, double lo, double hi,
                       int* count) {
  double worst = 0.0;
  *count = 0;
  for (const Vec3& p : curve) {
    if (p.x() >= lo && p.x() <= hi) {
      worst = std::max(worst, distanceToPolyline<3>(p, truth));
      ++*count;
    }
  }
  return worst;
}

TEST(SkipGroundTruth, ACurveInFrontOfOneSphereAndBehindTheOther) {
  // Drawn from off the left sphere to off the right one (x from -1.4 to 1.4, where the rays pass
  // 0.2 from them). Every off sequence's largest ray distance is 0.2 (the ends and the gap's
  // middle), so the paper's heights put every on vertex on the offset spheres of radius 0.7. Over
  // round geometry the smoothest path wraps (Sec. 6, Fig. 10): in front of one sphere and behind
  // the other, never in front of or behind both. The first on sequence is in front (Sec. 4.2.1:
  // the user starts drawing off or in front of the geometry), which settles the mirror image
  // (z -> -z) that the orthographic view cannot tell from it.
  const view::Camera camera = orthoCamera();
  session::Session s = twoSpheres(camera);
  s.apply(strokeThrough(strokeAlong(camera, -1.4, 1.4), "skip", nlohmann::json::object()));
  s.document().validate();
  const document::Curve& curve = lastCurve(s);
  const auto* record = curve.data.get<SkipCurveRecord>("skip.inference");
  ASSERT_NE(record, nullptr);
  ASSERT_EQ(record->alternatives.size(), 2U);  // one on segment a sphere
  // Which side the left pass took.
  double leftZ = 0.0;
  double rightZ = 0.0;
  for (const Vec3& p : curve.points) {
    if (std::abs(p.x() + kCentre) < 0.4) {
      leftZ += p.z();
    }
    if (std::abs(p.x() - kCentre) < 0.4) {
      rightZ += p.z();
    }
  }
  EXPECT_GT(leftZ, 0.0) << "in front of the left sphere";
  EXPECT_LT(rightZ, 0.0) << "behind the right sphere";
  const Polyline3 truth = weave(1.0, -1.4, 1.4, 8000);
  // Where the rays meet the spheres (|x -/+ 0.7| < 0.5): within 2 % of a sphere's size (its
  // diameter, 1).
  int left = 0;
  int right = 0;
  const double leftError = farthestBetween(curve.points, truth, -1.2, -0.2, &left);
  const double rightError = farthestBetween(curve.points, truth, 0.2, 1.2, &right);
  EXPECT_LT(leftError, 0.02);
  EXPECT_LT(rightError, 0.02);
  RecordProperty("left_error", std::to_string(leftError));
  RecordProperty("right_error", std::to_string(rightError));
  EXPECT_GT(left, 10);
  EXPECT_GT(right, 10);
  // The off part between them interpolates depth between the two passes (Sec. 5.2): it crosses
  // the gap near the line of the truth, and passes between the spheres, touching neither.
  int middle = 0;
  const double middleError = farthestBetween(curve.points, truth, -0.2, 0.2, &middle);
  EXPECT_LT(middleError, 0.05);
  RecordProperty("middle_error", std::to_string(middleError));
  for (const Vec3& p : curve.points) {
    EXPECT_GT((p - Vec3(-kCentre, 0.0, 0.0)).norm(), kSphereRadius);
    EXPECT_GT((p - Vec3(kCentre, 0.0, 0.0)).norm(), kSphereRadius);
  }
}

TEST(SkipGroundTruth, AStrokeStartingOnASphereStartsInFrontAndWrapsBehindTheNext) {
  // Drawn from the middle of the left sphere: the paper's first on sequence is in front (Sec.
  // 4.2.1), which settles the mirror ambiguity; the curve then wraps behind the right sphere, on
  // its offset sphere (both neighbouring off sequences give height 0.2). Its start lies on the
  // left sphere (height 0 at a stroke end on a surface), rising in front of it.
  const view::Camera camera = orthoCamera();
  session::Session s = twoSpheres(camera);
  s.apply(strokeThrough(strokeAlong(camera, -kCentre, 1.4), "skip", nlohmann::json::object()));
  s.document().validate();
  const document::Curve& curve = lastCurve(s);
  for (const Vec3& p : curve.points) {
    if (p.x() < -0.3) {
      EXPECT_GT(p.z(), 0.0) << "in front of the left sphere at x " << p.x();
      EXPECT_GT((p - Vec3(-kCentre, 0.0, 0.0)).norm(), kSphereRadius - 0.01);
      EXPECT_LT((p - Vec3(-kCentre, 0.0, 0.0)).norm(), kOffset + 0.01);
    }
    if (p.x() > 0.3) {
      EXPECT_LT(p.z(), 0.0) << "behind the right sphere at x " << p.x();
    }
  }
  const Polyline3 truth = weave(1.0, -kCentre, 1.4, 8000);
  int right = 0;
  const double rightError = farthestBetween(curve.points, truth, 0.2, 1.2, &right);
  EXPECT_LT(rightError, 0.02);
  RecordProperty("right_error", std::to_string(rightError));
  EXPECT_GT(right, 10);
}

}  // namespace
}  // namespace skein::tools::skip
