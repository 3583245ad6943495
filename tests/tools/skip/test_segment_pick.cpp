// Editing a skip curve from the app: picking the on segment under a pixel (Fig. 11), depth steps
// given to a stroke while it is drawn (the wheel), and scaling a transient.

#include "skein/error.h"
#include "skein/session/session.h"
#include "skein/tools/skip/scaffolds.h"
#include "skein/tools/skip/segment_pick.h"
#include "skein/tools/skip/skip_tool.h"

#include "support/session_builders.h"
#include "tools/skip/skip_test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <span>

namespace skein::tools::skip {
namespace {

using skein::testing::projectAll;
using skein::testing::strokeThrough;
using test::lastCurve;
using test::orthoCamera;  // on +z, orthographic, 800 x 800 px over 4 world units

session::Session unitSphere(const view::Camera& camera) {
  session::SceneSpec scene;
  scene.layers.push_back(
      {"base", {{"builtin:sphere", {{"radius", 1.0}, {"resolution", 96}}, Mat4::Identity()}}});
  session::Session s(std::move(scene));
  s.apply(session::CameraEvent{camera});
  return s;
}

// The tilted circle of test_skip_tool: a great circle of the offset sphere |p| = 1.3, tilted 60
// degrees; its upper pass (around theta = 90 degrees) and its lower pass (270) cross the sphere.
Vec3 tilted(double theta) {
  const Vec3 e1 = Vec3::UnitX();
  const Vec3 e2(0.0, std::cos(std::numbers::pi / 3.0), std::sin(std::numbers::pi / 3.0));
  return 1.3 * (std::cos(theta) * e1 + std::sin(theta) * e2);
}

std::vector<Vec2> tiltedStroke(const view::Camera& camera) {
  Polyline3 pts;
  for (int i = 0; i < 300; ++i) {
    pts.push_back(tilted((-20.0 + 390.0 * i / 299.0) / 180.0 * std::numbers::pi));
  }
  return projectAll(camera, pts);
}

// The sum of z over the curve's vertices with screen y above (upper) or below the sphere's middle.
double passZ(const Polyline3& points, bool upper) {
  double z = 0.0;
  for (const Vec3& p : points) {
    z += (upper ? p.y() > 0.3 : p.y() < -0.3) ? p.z() : 0.0;
  }
  return z;
}

TEST(SegmentPick, FindsTheSegmentUnderAPixelInFrontOrBehind) {
  const view::Camera camera = orthoCamera();
  session::Session s = unitSphere(camera);
  s.apply(strokeThrough(tiltedStroke(camera), "skip", nlohmann::json::object()));
  const document::Curve& curve = lastCurve(s);
  // The stroke draws the upper pass first: on segment 0; the lower pass is segment 1. One of
  // them is behind the sphere: a click on the sphere over it picks it all the same.
  const Vec2 upper = camera.project(tilted(std::numbers::pi / 2.0)).head<2>();
  const Vec2 lower = camera.project(tilted(1.5 * std::numbers::pi)).head<2>();
  const std::optional<SegmentPick> a = pickSegment(s.document(), camera, upper + Vec2(0.0, 4.0));
  const std::optional<SegmentPick> b = pickSegment(s.document(), camera, lower + Vec2(3.0, 0.0));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->curve, curve.id);
  EXPECT_EQ(a->segment, 0);
  EXPECT_EQ(b->segment, 1);
  EXPECT_LT(a->distancePx, 10.0);
  // Far from the curve (the sphere's centre, the corner of the view), nothing.
  EXPECT_FALSE(pickSegment(s.document(), camera, camera.project(Vec3::Zero()).head<2>()));
  EXPECT_FALSE(pickSegment(s.document(), camera, {5.0, 5.0}));
  // The off parts (beside the sphere) are no segment.
  EXPECT_FALSE(pickSegment(s.document(), camera, camera.project(tilted(0.0)).head<2>(), 6.0));
  // A click on the upper pass cycles it (skip_depth on the picked segment): it moves to the
  // other side of the sphere and the lower pass stays.
  const double upperBefore = passZ(curve.points, true);
  const double lowerBefore = passZ(curve.points, false);
  s.apply(session::CommandEvent{"skip_depth",
                                {{"curve", a->curve}, {"segment", a->segment}, {"step", 1}}});
  EXPECT_LT(passZ(lastCurve(s).points, true) * upperBefore, 0.0);
  EXPECT_GT(passZ(lastCurve(s).points, false) * lowerBefore, 0.0);
  // After the edit the same pixel still picks that segment (the record follows the curve).
  const std::optional<SegmentPick> again = pickSegment(s.document(), camera, upper);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->segment, 0);
  // Seen from another side (the camera turned 90 degrees about y), the pick projects in it.
  const view::Camera side =
      view::Camera::lookAt({10.0, 0.0, 0.0}, Vec3::Zero(), Vec3::UnitY(), 40.0, 800, 800);
  const Vec3 top = lastCurve(s).points[lastCurve(s).points.size() / 4];
  const std::optional<SegmentPick> fromSide =
      pickSegment(s.document(), side, side.project(top).head<2>());
  EXPECT_TRUE(fromSide.has_value());
}

TEST(SegmentPick, DepthStepsGivenWhileDrawingShowAtOnceAndReplayTheSame) {
  const view::Camera camera = orthoCamera();
  const std::vector<Vec2> pixels = tiltedStroke(camera);
  session::Session live = unitSphere(camera);
  const session::StrokeEvent header = strokeThrough(pixels, "skip", nlohmann::json::object());
  const auto stroke = live.beginStroke(header, camera);
  // Up to theta = 165 degrees (point 141): past the upper pass, off the sphere.
  const std::size_t part = 141;
  stroke->extend(std::span(header.stroke.points).first(part));
  const std::vector<Polyline3> before = stroke->preview().curvesOf(PreviewRole::Result);
  ASSERT_FALSE(before.empty());
  // The wheel: one step at the last point drawn.
  const nlohmann::json stepped = {{"depth_steps", {{part - 1, 1}}}};
  ASSERT_TRUE(stroke->setOptions(stepped));
  EXPECT_EQ(stroke->event().options, stepped);
  const std::vector<Polyline3> after = stroke->preview().curvesOf(PreviewRole::Result);
  ASSERT_FALSE(after.empty());
  EXPECT_LT(passZ(after.front(), true) * passZ(before.front(), true), 0.0)
      << "the upper pass moved to the other side in the preview";
  // Bad options are refused and change nothing.
  EXPECT_THROW(stroke->setOptions({{"depth_steps", {{0, 0}}}}), InputError);
  EXPECT_EQ(stroke->event().options, stepped);
  stroke->extend(std::span(header.stroke.points).subspan(part));
  live.apply(stroke->event(), stroke.get());
  ASSERT_TRUE(live.timings().back().reusedLiveStroke);
  // Replay of the recorded event gives the same document.
  session::Session replayed = unitSphere(camera);
  replayed.apply(strokeThrough(pixels, "skip", stepped));
  EXPECT_EQ(live.document(), replayed.document());
  session::Session plain = unitSphere(camera);
  plain.apply(strokeThrough(pixels, "skip", nlohmann::json::object()));
  EXPECT_LT(passZ(lastCurve(live).points, true) * passZ(lastCurve(plain).points, true), 0.0);
}

TEST(SegmentPick, OtherToolsTakeNoOptionsWhileDrawing) {
  const view::Camera camera = orthoCamera();
  session::Session s = unitSphere(camera);
  const session::StrokeEvent header =
      strokeThrough(tiltedStroke(camera), "ink", nlohmann::json::object());
  const auto stroke = s.beginStroke(header, camera);
  stroke->extend(std::span(header.stroke.points).first(20));
  EXPECT_FALSE(stroke->setOptions(nlohmann::json::object()));
}

TEST(ScaleTransient, ScalesAboutThePointItRestsOn) {
  const view::Camera camera = orthoCamera();
  session::Session s = unitSphere(camera);
  const Vec2 front = camera.project(Vec3(0.0, 0.0, 1.0)).head<2>();
  s.apply(session::CommandEvent{"add_transient", {{"at", {front.x(), front.y()}}, {"scale", 0.2}}});
  const document::Volume placed = s.document().layers.back().volumes.back();
  // The transient (a sphere of radius 0.2 resting on (0, 0, 1), axis +z) scaled by 2.
  s.apply(session::CommandEvent{"scale_transient", {{"id", placed.id}, {"factor", 2.0}}});
  s.document().validate();
  const document::Volume& scaled = s.document().layers.back().volumes.back();
  EXPECT_EQ(scaled.id, placed.id);
  ASSERT_EQ(scaled.vertices.size(), placed.vertices.size());
  double zMin = 1e9;
  double zMax = -1e9;
  for (const Vec3& p : scaled.vertices) {
    zMin = std::min(zMin, p.z());
    zMax = std::max(zMax, p.z());
  }
  EXPECT_NEAR(zMin, 1.0, 0.01);  // still resting on the sphere
  EXPECT_NEAR(zMax, 1.8, 0.01);  // twice as tall
  // By pixel: the wheel over it.
  s.apply(
      session::CommandEvent{"scale_transient", {{"at", {front.x(), front.y()}}, {"factor", 0.5}}});
  for (std::size_t i = 0; i < placed.vertices.size(); ++i) {
    EXPECT_LT((s.document().layers.back().volumes.back().vertices[i] - placed.vertices[i]).norm(),
              1e-9);
  }
  EXPECT_EQ(scaffoldAt(s.toolContext(camera), front), placed.id);
  EXPECT_FALSE(scaffoldAt(s.toolContext(camera), {5.0, 5.0}));
  // Bad input changes nothing.
  const document::Document kept = s.document();
  EXPECT_THROW(
      s.apply(session::CommandEvent{"scale_transient", {{"id", placed.id}, {"factor", 0.0}}}),
      InputError);
  EXPECT_THROW(s.apply(session::CommandEvent{"scale_transient", {{"factor", 2.0}}}), InputError);
  EXPECT_THROW(
      s.apply(session::CommandEvent{"scale_transient", {{"at", {5.0, 5.0}}, {"factor", 2.0}}}),
      InputError);
  EXPECT_THROW(s.apply(session::CommandEvent{"scale_transient", {{"id", "v999"}, {"factor", 2.0}}}),
               InputError);
  EXPECT_EQ(s.document(), kept);
}

}  // namespace
}  // namespace skein::tools::skip
