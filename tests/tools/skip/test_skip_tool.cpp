// The skip tool through the session: ground-truth curves projected into the view and replayed,
// skip_depth, redraw, transients and tubes, the live operation against replay, bad input.

#include "skein/error.h"
#include "skein/session/session.h"
#include "skein/tools/skip/scaffolds.h"
#include "skein/tools/skip/skip_tool.h"

#include "support/polyline_distance.h"
#include "support/session_builders.h"
#include "tools/skip/skip_test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <span>

namespace skein::tools::skip {
namespace {

using skein::testing::distanceToPolyline;
using skein::testing::strokeThrough;
using test::lastCurve;
using test::orthoCamera;  // on +z, orthographic, 800 x 800 px over 4 world units

session::SceneSpec sphereScene(double radius = 1.0, const Vec3& center = Vec3::Zero()) {
  session::SceneSpec scene;
  scene.layers.push_back(
      {"base",
       {{"builtin:sphere",
         {{"radius", radius}, {"center", {center.x(), center.y(), center.z()}}, {"resolution", 96}},
         Mat4::Identity()}}});
  return scene;
}

session::Session sessionOn(session::SceneSpec scene, const view::Camera& camera) {
  session::Session s(std::move(scene));
  s.apply(session::CameraEvent{camera});
  return s;
}

Polyline3 circle(const Vec3& e1, const Vec3& e2, double r, int n, double a0, double a1) {
  Polyline3 out;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    out.push_back(r * (std::cos(a) * e1 + std::sin(a) * e2));
  }
  return out;
}

// The largest distance of the curve's vertices from the truth.
double farthest(const Polyline3& curve, const Polyline3& truth) {
  double worst = 0.0;
  for (const Vec3& p : curve) {
    worst = std::max(worst, distanceToPolyline<3>(p, truth));
  }
  return worst;
}

// The tilted circle of the segment graph's test: a great circle of the offset sphere |p| = 1.3
// about the unit sphere, tilted 60 degrees out of the image plane; it passes over the sphere once
// in front (theta in 47.5..132.5 degrees) and once behind (227.5..312.5). Drawn from -40 to 330
// degrees: it starts and ends off the sphere, and does not close.
struct TiltedCircleStroke {
  Vec3 e1 = Vec3::UnitX();
  Vec3 e2 = Vec3(0.0, std::cos(std::numbers::pi / 3.0), std::sin(std::numbers::pi / 3.0));
  Polyline3 truth = circle(e1, e2, 1.3, 4000, -0.5 * std::numbers::pi, 2.5 * std::numbers::pi);
  Polyline3 drawn =
      circle(e1, e2, 1.3, 300, -20.0 / 180.0 * std::numbers::pi, 370.0 / 180.0 * std::numbers::pi);
};

TEST(SkipTool, TiltedCircleAboutASphereWrapsBehindIt) {
  const view::Camera camera = orthoCamera();
  session::Session s = sessionOn(sphereScene(), camera);
  const TiltedCircleStroke c;
  s.apply(
      strokeThrough(skein::testing::projectAll(camera, c.drawn), "skip", nlohmann::json::object()));
  s.document().validate();
  const document::Curve& curve = lastCurve(s);
  EXPECT_EQ(curve.tool, "skip");
  // Within 2 % of the sphere's size (diameter 2), the front pass in front and the back behind,
  // from 30 degrees on to 330 (the stroke's ends, off the sphere, are extrapolated).
  Polyline3 interior;
  for (const Vec3& p : curve.points) {
    if (std::abs(std::atan2(p.y() / std::cos(std::numbers::pi / 3.0), p.x())) >=
        std::numbers::pi / 6.0) {
      interior.push_back(p);
    }
  }
  EXPECT_GT(interior.size(), curve.points.size() / 2);
  // In this orthographic view the circle and its mirror image in the image plane (z -> -z: the
  // front pass behind and the back pass in front) draw the same ellipse over a sphere that is its
  // own mirror image, so both readings wrap and neither is favoured: either is right.
  Polyline3 mirrored = c.truth;
  for (Vec3& p : mirrored) {
    p.z() = -p.z();
  }
  EXPECT_LT(std::min(farthest(interior, c.truth), farthest(interior, mirrored)), 0.04);
  // The three stages were timed.
  const tools::StageTimes& stages = s.timings().back().stages;
  ASSERT_EQ(stages.size(), 3U);
  EXPECT_EQ(stages[0].first, "vertex_estimation");
  EXPECT_EQ(stages[1].first, "segment_graph");
  EXPECT_EQ(stages[2].first, "curve_construction");
  const auto* record = curve.data.get<SkipCurveRecord>("skip.inference");
  ASSERT_NE(record, nullptr);
  EXPECT_EQ(record->alternatives.size(), 2U);
}

TEST(SkipTool, HelixAroundACylinderAlternatesInFrontAndBehind) {
  // Ground truth: a helix of radius 0.7 about a cylinder of radius 0.5 (axis y, height 4), 2.5
  // turns over y in [-1.5, 1.5], seen from +z: its projection is a sine wave that passes over the
  // cylinder in front and behind in turn, and reaches 0.2 from it at the sides (the height).
  const view::Camera camera = orthoCamera();
  session::SceneSpec scene;
  scene.layers.push_back({"base",
                          {{"builtin:cylinder",
                            {{"radius", 0.5}, {"height", 4.0}, {"resolution", 96}},
                            Mat4::Identity()}}});
  session::Session s = sessionOn(scene, camera);
  const auto helix = [](int n, double t0, double t1) {
    Polyline3 out;
    for (int i = 0; i < n; ++i) {
      const double t = t0 + (t1 - t0) * i / (n - 1);  // turns
      out.emplace_back(0.7 * std::cos(2.0 * std::numbers::pi * t), -1.5 + 3.0 * t / 2.5,
                       0.7 * std::sin(2.0 * std::numbers::pi * t));
    }
    return out;
  };
  const Polyline3 truth = helix(6000, 0.0, 2.5);
  s.apply(strokeThrough(skein::testing::projectAll(camera, helix(500, 0.0, 2.5)), "skip",
                        nlohmann::json::object()));
  s.document().validate();
  const document::Curve& curve = lastCurve(s);
  const auto* record = curve.data.get<SkipCurveRecord>("skip.inference");
  ASSERT_NE(record, nullptr);
  EXPECT_EQ(record->alternatives.size(), 5U);  // 5 passes over the cylinder
  // Where it passes over the cylinder (|x| < 0.3) it is in front or behind as the helix is.
  int passes = 0;
  for (const Vec3& p : curve.points) {
    const double t = (p.y() + 1.5) / 3.0 * 2.5;
    if (std::abs(p.x()) < 0.3) {
      EXPECT_GT(p.z() * std::sin(2.0 * std::numbers::pi * t), 0.0) << "t " << t;
      ++passes;
    }
  }
  EXPECT_GT(passes, 20);
  // Within 2 % of the cylinder's size (its height, 4) away from the stroke's extrapolated ends
  // (the first and last quarter turn); measured 0.036, 3.6 % of its diameter, where the off parts
  // at the sides interpolate depth linearly (Sec. 5.2) instead of following the helix's arc.
  Polyline3 interior;
  for (const Vec3& p : curve.points) {
    const double t = (p.y() + 1.5) / 3.0 * 2.5;
    if (t > 0.25 && t < 2.25) {
      interior.push_back(p);
    }
  }
  EXPECT_GT(interior.size(), curve.points.size() / 2);
  EXPECT_LT(farthest(interior, truth), 0.02 * 4.0);
  EXPECT_LT(farthest(interior, truth), 0.05);  // and within 5 % of its diameter
}

TEST(SkipTool, SkipDepthMovesASegmentToTheOtherSideAndBack) {
  const view::Camera camera = orthoCamera();
  session::Session s = sessionOn(sphereScene(), camera);
  const TiltedCircleStroke c;
  s.apply(
      strokeThrough(skein::testing::projectAll(camera, c.drawn), "skip", nlohmann::json::object()));
  const document::Curve before = lastCurve(s);
  // The first on segment is the upper pass (y > 0.3 on the screen). The view cannot tell the
  // circle from its mirror image (see above), so the pass starts on either side; the curve wraps,
  // so the lower pass is on the other.
  const auto upperZ = [](const Polyline3& pts) {
    double z = 0.0;
    for (const Vec3& p : pts) {
      z += p.y() > 0.3 ? p.z() : 0.0;
    }
    return z;
  };
  const auto lowerZ = [](const Polyline3& pts) {
    double z = 0.0;
    for (const Vec3& p : pts) {
      z += p.y() < -0.3 ? p.z() : 0.0;
    }
    return z;
  };
  const double side = upperZ(before.points) > 0.0 ? 1.0 : -1.0;
  ASSERT_GT(std::abs(upperZ(before.points)), 1.0);
  ASSERT_LT(side * lowerZ(before.points), -1.0);
  const auto* record = before.data.get<SkipCurveRecord>("skip.inference");
  ASSERT_NE(record, nullptr);
  ASSERT_GE(record->alternatives.at(0), 2);
  s.apply(session::CommandEvent{"skip_depth", {{"curve", before.id}, {"segment", 0}, {"step", 1}}});
  s.document().validate();
  const document::Curve& moved = lastCurve(s);
  EXPECT_EQ(moved.id, before.id);
  EXPECT_LT(side * upperZ(moved.points), -1.0);  // now on the other side
  // The lower pass stays where it was.
  EXPECT_LT(side * lowerZ(moved.points), -1.0);
  // Stepping back cycles to the original curve, bit for bit.
  s.apply(
      session::CommandEvent{"skip_depth", {{"curve", before.id}, {"segment", 0}, {"step", -1}}});
  EXPECT_EQ(lastCurve(s).points, before.points);
  // Undo restores the moved curve.
  s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_LT(side * upperZ(lastCurve(s).points), -1.0);
}

TEST(SkipTool, TheLiveOperationGivesTheEditOfReplay) {
  const view::Camera camera = orthoCamera();
  const TiltedCircleStroke c;
  for (const nlohmann::json& options :
       {nlohmann::json::object(), nlohmann::json{{"depth_steps", {{100, 1}}}}}) {
    session::Session live = sessionOn(sphereScene(), camera);
    session::Session replayed = sessionOn(sphereScene(), camera);
    const session::StrokeEvent e =
        strokeThrough(skein::testing::projectAll(camera, c.drawn), "skip", options);
    const auto stroke = live.beginStroke(e, camera);
    std::size_t fed = 0;
    std::size_t grown = 0;
    for (std::size_t chunk = 7; fed < e.stroke.points.size(); chunk = chunk % 23 + 7) {
      const std::size_t n = std::min(chunk, e.stroke.points.size() - fed);
      stroke->extend(std::span(e.stroke.points).subspan(fed, n));
      fed += n;
      const std::vector<Polyline3> result = stroke->preview().curvesOf(PreviewRole::Result);
      if (!result.empty()) {
        EXPECT_GE(result.front().size(), grown);  // the curve grows
        grown = result.front().size();
      }
    }
    EXPECT_GT(grown, 20U);
    live.apply(stroke->event(), stroke.get());
    replayed.apply(e);
    ASSERT_TRUE(live.timings().back().reusedLiveStroke);
    EXPECT_EQ(live.document(), replayed.document()) << options.dump();
  }
}

TEST(SkipTool, ADepthStepWhileDrawingMovesTheLastSegment) {
  const view::Camera camera = orthoCamera();
  const TiltedCircleStroke c;
  session::Session plain = sessionOn(sphereScene(), camera);
  session::Session stepped = sessionOn(sphereScene(), camera);
  const std::vector<Vec2> pixels = skein::testing::projectAll(camera, c.drawn);
  plain.apply(strokeThrough(pixels, "skip", nlohmann::json::object()));
  // At point 100 (theta about 83 degrees) the stroke is over the upper pass: step it.
  stepped.apply(strokeThrough(pixels, "skip", {{"depth_steps", {{100, 1}}}}));
  const auto* a = lastCurve(plain).data.get<SkipCurveRecord>("skip.inference");
  const auto* b = lastCurve(stepped).data.get<SkipCurveRecord>("skip.inference");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_FALSE(b->forced.empty());
  EXPECT_NE(a->chosen.at(0), b->chosen.at(0));
  EXPECT_NE(lastCurve(plain).points, lastCurve(stepped).points);
}

TEST(SkipTool, RedrawReplacesThePartItCoversWithEndsOnTheCurve) {
  const view::Camera camera = orthoCamera();
  session::Session s = sessionOn(sphereScene(), camera);
  const TiltedCircleStroke c;
  s.apply(
      strokeThrough(skein::testing::projectAll(camera, c.drawn), "skip", nlohmann::json::object()));
  const document::Curve before = lastCurve(s);
  // Redraw the part from theta = 150 to 210 degrees (off the sphere, on the left) 0.15 farther
  // out.
  const Polyline3 redraw = circle(c.e1, c.e2, 1.45, 60, 150.0 / 180.0 * std::numbers::pi,
                                  210.0 / 180.0 * std::numbers::pi);
  s.apply(
      strokeThrough(skein::testing::projectAll(camera, redraw), "skip", {{"redraw", before.id}}));
  s.document().validate();
  const document::Curve& after = lastCurve(s);
  EXPECT_EQ(after.id, before.id);
  EXPECT_EQ(after.strokes.size(), 2U);
  // Its first vertices are the original's, untouched, and so are its last ones.
  EXPECT_EQ(after.points.front(), before.points.front());
  EXPECT_EQ(after.points.back(), before.points.back());
  // Somewhere it now runs farther out than the original did (the redraw's radius).
  double farthestOut = 0.0;
  for (const Vec3& p : after.points) {
    farthestOut = std::max(farthestOut, std::hypot(p.x(), p.y()));
  }
  EXPECT_GT(farthestOut, 1.42);
}

TEST(SkipTool, TransientsSteerTheCurveAndLeaveNoTraceWhenRemoved) {
  const view::Camera camera = orthoCamera();
  // A straight stroke above the sphere, off it: with nothing else it ignores the sphere's top.
  std::vector<Vec2> pixels;
  for (int i = 0; i <= 60; ++i) {
    const Vec3 p(-1.8 + 3.6 * i / 60.0, 1.35, 0.0);
    pixels.emplace_back(camera.project(p).head<2>());
  }
  session::Session plain = sessionOn(sphereScene(), camera);
  plain.apply(strokeThrough(pixels, "skip", nlohmann::json::object()));
  // A transient sphere on top of the sphere (the pixel of its top, seen from the front: the
  // surface normal there points to the camera, so the transient sits in front, along +z).
  session::Session steered = sessionOn(sphereScene(), camera);
  const Vec2 top = camera.project(Vec3(0.0, 0.9, 0.0)).head<2>();
  steered.apply(session::CommandEvent{
      "add_transient", {{"source", "builtin:sphere"}, {"at", {top.x(), top.y()}}, {"scale", 0.5}}});
  steered.document().validate();
  ASSERT_EQ(steered.document().layers.back().volumes.size(), 1U);
  const document::Volume transient = steered.document().layers.back().volumes.back();
  // It rests on the surface: its lowest point along the normal touches the hit point.
  double nearest = 1e9;
  for (const Vec3& v : transient.vertices) {
    nearest = std::min(nearest, std::abs(v.norm() - 1.0));
  }
  EXPECT_LT(nearest, 0.02);
  steered.apply(strokeThrough(pixels, "skip", nlohmann::json::object()));
  EXPECT_NE(lastCurve(steered).points, lastCurve(plain).points);
  // Removed again (shift-click on it), a new stroke is as if it had never been there.
  steered.apply(session::CommandEvent{"remove_transient", {{"at", {top.x(), top.y() - 60.0}}}});
  EXPECT_TRUE(steered.document().layers.back().volumes.empty());
  steered.apply(strokeThrough(pixels, "skip", nlohmann::json::object()));
  EXPECT_EQ(lastCurve(steered).points, lastCurve(plain).points);
}

TEST(SkipTool, ATransientInAnEmptySceneSitsAtTheOrigin) {
  session::Session s = sessionOn(session::SceneSpec{}, orthoCamera());
  s.apply(session::CommandEvent{"add_transient", {{"scale", 0.5}}});
  const document::Volume& v = s.document().layers.back().volumes.back();
  for (const Vec3& p : v.vertices) {
    EXPECT_NEAR(p.norm(), 0.5, 1e-9);
  }
}

TEST(SkipTool, CurveToGeometryMakesATubeThatCanBeRemoved) {
  const view::Camera camera = orthoCamera();
  session::Session s = sessionOn(sphereScene(), camera);
  const TiltedCircleStroke c;
  s.apply(
      strokeThrough(skein::testing::projectAll(camera, c.drawn), "skip", nlohmann::json::object()));
  const document::Id id = lastCurve(s).id;
  s.apply(session::CommandEvent{"curve_to_geometry", {{"curve", id}, {"radius", 0.05}}});
  s.document().validate();
  ASSERT_EQ(s.document().layers.back().volumes.size(), 1U);
  const document::Volume tube = s.document().layers.back().volumes.back();
  // Every tube vertex is 0.05 from the curve (the caps' centres on it).
  for (const Vec3& p : tube.vertices) {
    const double d = distanceToPolyline<3>(p, lastCurve(s).points);
    EXPECT_TRUE(std::abs(d - 0.05) < 0.01 || d < 1e-9) << d;
  }
  s.apply(session::CommandEvent{"remove_transient", {{"id", tube.id}}});
  EXPECT_TRUE(s.document().layers.back().volumes.empty());
}

TEST(SkipTool, BadInput) {
  const view::Camera camera = orthoCamera();
  session::Session s = sessionOn(sphereScene(), camera);
  const TiltedCircleStroke c;
  const std::vector<Vec2> pixels = skein::testing::projectAll(camera, c.drawn);
  EXPECT_THROW(s.apply(strokeThrough(pixels, "skip", {{"spacing", -1.0}})), InputError);
  EXPECT_THROW(s.apply(strokeThrough(pixels, "skip", {{"depth_steps", {{3}}}})), InputError);
  EXPECT_THROW(s.apply(strokeThrough(pixels, "skip", {{"depth_steps", {{3, 0}}}})), InputError);
  EXPECT_THROW(s.apply(strokeThrough(pixels, "skip", {{"depth_steps", {{5000, 1}}}})), InputError);
  EXPECT_THROW(s.apply(strokeThrough(pixels, "skip", {{"redraw", "c99"}})), InputError);
  EXPECT_THROW(s.apply(strokeThrough(pixels, "skip", {{"bogus", 1}})), InputError);
  EXPECT_TRUE(s.document().layers.back().curves.empty());
  s.apply(strokeThrough(pixels, "skip", nlohmann::json::object()));
  const document::Id id = lastCurve(s).id;
  using session::CommandEvent;
  EXPECT_THROW(s.apply(CommandEvent{"skip_depth", {{"curve", "c99"}, {"segment", 0}, {"step", 1}}}),
               InputError);
  EXPECT_THROW(s.apply(CommandEvent{"skip_depth", {{"curve", id}, {"segment", 9}, {"step", 1}}}),
               InputError);
  EXPECT_THROW(s.apply(CommandEvent{"skip_depth", {{"curve", id}, {"segment", 0}, {"step", 0}}}),
               InputError);
  EXPECT_THROW(s.apply(CommandEvent{"add_transient", {{"at", {5.0, 5.0}}}}), InputError);
  EXPECT_THROW(s.apply(CommandEvent{"add_transient", nlohmann::json::object()}), InputError);
  EXPECT_THROW(s.apply(CommandEvent{"add_transient",
                                    {{"source", "builtin:teapot"}, {"at", {400.0, 400.0}}}}),
               InputError);
  EXPECT_THROW(s.apply(CommandEvent{"remove_transient", {{"at", {400.0, 400.0}}}}), InputError);
  EXPECT_THROW(s.apply(CommandEvent{"remove_transient", {{"id", "v9"}}}), InputError);
  EXPECT_THROW(s.apply(CommandEvent{"curve_to_geometry", {{"curve", id}, {"radius", -1.0}}}),
               InputError);
  s.document().validate();
}

}  // namespace
}  // namespace skein::tools::skip
