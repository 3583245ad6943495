// The two-curve tools of issue 7 (symmetric, epipolar) against known 3D curves (and their
// mirror images, or a second camera) projected into oblique perspective and orthographic views
// and replayed through Session::apply.

#include "methods3d_tool_test_util.h"
#include "skein/error.h"
#include "skein/tools/gestures/auto_tool.h"
#include "skein/tools/methods3d/epipolar_tool.h"
#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/methods3d/symmetric_tool.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skein::tools::methods3d {
namespace {

using namespace testing;
using view::testing::errorTo;
using view::testing::helixPiece;
using view::testing::mirroredX;
using view::testing::orthographicFrom;
using view::testing::perspectiveFrom;
using view::testing::sCurve;
using view::testing::sizeOf;
using view::testing::tiltedArc;

TEST(SymmetricTool, TwoStrokesGiveTheMirroredPairWithinHalfAPercent) {
  for (const SymmetricCase& c : symmetricCases()) {
    SCOPED_TRACE(c.name);
    session::Session s = sessionWithCamera(c.camera);
    s.apply(strokeEvent(c.camera, c.curve, 500, "symmetric", nlohmann::json::object()));
    EXPECT_EQ(s.document().curveCount(), 0U);
    const auto* first = s.document().toolState.get<FirstStroke>(kSymmetricFirstKey);
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first->drawn.camera, c.camera);
    s.apply(strokeEvent(c.camera, mirroredX(c.curve), 431, "symmetric", nlohmann::json::object()));
    s.document().validate();
    EXPECT_EQ(s.document().toolState.get<FirstStroke>(kSymmetricFirstKey), nullptr);
    ASSERT_EQ(s.document().curveCount(), 2U);
    const document::Curve& a = s.document().layers[0].curves[0];
    const document::Curve& b = s.document().layers[0].curves[1];
    EXPECT_EQ(a.tool, "symmetric");
    EXPECT_EQ(a.strokes.size(), 1U);
    EXPECT_EQ(b.strokes.size(), 1U);
    const double size = sizeOf(c.curve);
    expectClean(a.points, c.curve);
    expectClean(b.points, mirroredX(c.curve));
    EXPECT_LT((a.points.front() - c.curve(0.0)).norm(), 0.02 * size);
    EXPECT_LT((a.points.back() - c.curve(1.0)).norm(), 0.02 * size);
    // One undo step per stroke: the pair goes and the first stroke is pending again.
    s.apply(session::CommandEvent{"undo"});
    EXPECT_EQ(s.document().curveCount(), 0U);
    EXPECT_NE(s.document().toolState.get<FirstStroke>(kSymmetricFirstKey), nullptr);
    s.apply(session::CommandEvent{"undo"});
    EXPECT_EQ(s.document().toolState.get<FirstStroke>(kSymmetricFirstKey), nullptr);
  }
}

TEST(SymmetricTool, NoisyStrokesStayWithinOnePercentRms) {
  for (const SymmetricCase& c : symmetricCases()) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(c.name + " seed " + std::to_string(seed));
      session::Session s = sessionWithCamera(c.camera);
      s.apply(strokeEvent(c.camera, c.curve, 500, "symmetric", {}, 1.0, seed));
      s.apply(strokeEvent(c.camera, mirroredX(c.curve), 480, "symmetric", {}, 1.0, seed + 10));
      ASSERT_EQ(s.document().curveCount(), 2U);
      expectNoisy(s.document().layers[0].curves[0].points, c.curve);
      expectNoisy(s.document().layers[0].curves[1].points, mirroredX(c.curve));
    }
  }
}

TEST(SymmetricTool, AnOffCentrePlaneFromTheOptions) {
  const view::Camera camera = perspectiveFrom({-3.0, 2.0, 5.0});
  const Curve3 curve = sCurve();
  // The mirror image built here, independently: p - 2 ((p - q) . n) n.
  const Vec3 n = Vec3(1.0, 0.2, -0.1).normalized();
  const Curve3 mirror = [curve, n](double u) {
    const Vec3 p = curve(u);
    return Vec3(p - 2.0 * (p - Vec3(0.3, 0.0, 0.0)).dot(n) * n);
  };
  const nlohmann::json options = {
      {"plane", {{"point", {0.3, 0, 0}}, {"normal", {1.0, 0.2, -0.1}}}}};
  session::Session s = sessionWithCamera(camera);
  s.apply(strokeEvent(camera, curve, 500, "symmetric", options));
  // Drawn backwards: the matching follows.
  s.apply(strokeEvent(camera, mirror, 400, "symmetric", options, 0.0, 1, 1.0, 0.0));
  ASSERT_EQ(s.document().curveCount(), 2U);
  // The worst points of this harder case (a tilted plane, the mirror drawn backwards) reach 1.8 %.
  expectWithin(s.document().layers[0].curves[0].points, curve, 0.005, 0.02);
  expectWithin(s.document().layers[0].curves[1].points, mirror, 0.005, 0.02);
}

TEST(SymmetricTool, ThePreviewShowsTheRecedingLinesAndTheLiveStrokeEqualsReplay) {
  const view::Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  const Curve3 curve = helixPiece();
  const auto first = strokeEvent(camera, curve, 500, "symmetric", {}, 0.5, 3);
  const auto second = strokeEvent(camera, mirroredX(curve), 450, "symmetric", {}, 0.5, 4);
  session::Session live = sessionWithCamera(camera);
  session::Session replayed = sessionWithCamera(camera);
  live.apply(first);
  replayed.apply(first);
  const auto op = live.beginStroke(second, camera);
  op->extend(second.stroke.points);
  const auto guides = op->preview().curvesOf(PreviewRole::Guide);
  ASSERT_EQ(guides.size(), 2U);
  // Each receding line passes through an end of the first stroke and through the vanishing
  // point of x, the image of the point at infinity along x (computed here from the camera's
  // projection of far points).
  const Vec2 far = camera.project(Vec3(1e7, 0, 0)).head<2>();
  const Vec2 start = first.stroke.points.front().position;
  const Vec2 end = first.stroke.points.back().position;
  for (const Polyline3& g : guides) {
    ASSERT_EQ(g.size(), 2U);
    const Vec2 a = camera.project(g[0]).head<2>();
    const Vec2 b = camera.project(g[1]).head<2>();
    const Vec2 dir = (b - a).normalized();
    const auto offLine = [&](const Vec2& p) {
      const Vec2 r = p - a;
      return std::abs(r.x() * dir.y() - r.y() * dir.x());
    };
    EXPECT_LT(offLine(far), 0.5);
    EXPECT_LT(std::min(offLine(start), offLine(end)), 2.0);  // the fitted end, 0.5 px noise
  }
  EXPECT_EQ(op->preview().curvesOf(PreviewRole::Construction).size(), 1U);  // the first stroke
  EXPECT_NE(op->preview().message.find("sketchability"), std::string::npos);
  expectLiveEqualsReplay(live, replayed, second);
  EXPECT_EQ(live.document().curveCount(), 2U);
}

TEST(SymmetricTool, AViewChangeBeforeTheSecondStrokeIsRefused) {
  const view::Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  session::Session s = sessionWithCamera(camera);
  s.apply(strokeEvent(camera, helixPiece(), 200, "symmetric", {}));
  const view::Camera other = perspectiveFrom({2.0, 3.0, 5.0});
  s.apply(session::CameraEvent{other});
  const auto why = s.tools().get("symmetric").poll(s.toolContext());
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("view changed"), std::string::npos) << *why;
  const std::string message =
      errorOf([&] { s.apply(strokeEvent(other, mirroredX(helixPiece()), 200, "symmetric", {})); });
  EXPECT_NE(message.find("view changed"), std::string::npos) << message;
  const std::string unknown = errorOf([&] {
    s.apply(strokeEvent(camera, helixPiece(), 20, "symmetric", {{"mirror", true}}));
  });
  EXPECT_NE(unknown.find("mirror"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("plane"), std::string::npos) << unknown;
  // Looking along the plane normal (orthographic): no depth, said at the first stroke.
  session::Session along = sessionWithCamera(orthographicFrom({5.0, 0.0, 0.0}));
  const std::string noDepth = errorOf([&] {
    along.apply(skein::testing::strokeThrough({{100, 100}, {300, 200}}, "symmetric", {}));
  });
  EXPECT_FALSE(noDepth.empty());
}

TEST(EpipolarTool, TheSameCurveFromTwoViewsComesBackWithinHalfAPercent) {
  for (const TwoViewCase& c : twoViewCases()) {
    SCOPED_TRACE(c.name);
    session::Session s = sessionWithCamera(c.first);
    s.apply(strokeEvent(c.first, c.curve, 500, "epipolar", {}));
    ASSERT_NE(s.document().toolState.get<FirstStroke>(kEpipolarFirstKey), nullptr);
    // In the same view the second stroke is refused, saying why.
    const auto same = s.tools().get("epipolar").poll(s.toolContext());
    ASSERT_TRUE(same.has_value());
    EXPECT_NE(same->find("not changed"), std::string::npos) << *same;
    s.apply(session::CameraEvent{c.second});
    EXPECT_FALSE(s.tools().get("epipolar").poll(s.toolContext()).has_value());
    s.apply(strokeEvent(c.second, c.curve, 470, "epipolar", {}));
    s.document().validate();
    ASSERT_EQ(s.document().curveCount(), 1U);
    const document::Curve& r = s.document().layers[0].curves[0];
    EXPECT_EQ(r.tool, "epipolar");
    ASSERT_EQ(r.strokes.size(), 2U);
    EXPECT_EQ(r.strokes[0].camera, c.first);
    EXPECT_EQ(r.strokes[1].camera, c.second);
    const double size = sizeOf(c.curve);
    expectClean(r.points, c.curve);
    // The curve covers the fitted strokes' common extent: its ends come within 5 % of the
    // curve's (an end sample whose epipolar line just misses the other fitted stroke is dropped).
    EXPECT_LT((r.points.front() - c.curve(0.0)).norm(), 0.05 * size);
    EXPECT_LT((r.points.back() - c.curve(1.0)).norm(), 0.05 * size);
    EXPECT_EQ(s.document().toolState.get<FirstStroke>(kEpipolarFirstKey), nullptr);
    s.apply(session::CommandEvent{"undo"});
    EXPECT_EQ(s.document().curveCount(), 0U);
    EXPECT_NE(s.document().toolState.get<FirstStroke>(kEpipolarFirstKey), nullptr);
  }
}

TEST(EpipolarTool, NoisyStrokesStayWithinOnePercentRms) {
  for (const TwoViewCase& c : twoViewCases()) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(c.name + " seed " + std::to_string(seed));
      session::Session s = sessionWithCamera(c.first);
      s.apply(strokeEvent(c.first, c.curve, 500, "epipolar", {}, 1.0, seed));
      s.apply(session::CameraEvent{c.second});
      s.apply(strokeEvent(c.second, c.curve, 480, "epipolar", {}, 1.0, seed + 10));
      ASSERT_EQ(s.document().curveCount(), 1U);
      expectNoisy(s.document().layers[0].curves[0].points, c.curve);
    }
  }
}

TEST(EpipolarTool, DifferentExtentsGiveTheCommonPart) {
  const TwoViewCase c = twoViewCases()[0];
  session::Session s = sessionWithCamera(c.first);
  s.apply(strokeEvent(c.first, c.curve, 400, "epipolar", {}, 0.0, 1, 0.0, 0.8));
  s.apply(session::CameraEvent{c.second});
  s.apply(strokeEvent(c.second, c.curve, 400, "epipolar", {}, 0.0, 1, 0.2, 1.0));
  const document::Curve& r = s.document().layers[0].curves[0];
  const double size = sizeOf(c.curve);
  expectClean(r.points, c.curve);
  EXPECT_LT((r.points.front() - c.curve(0.2)).norm(), 0.03 * size);
  EXPECT_LT((r.points.back() - c.curve(0.8)).norm(), 0.03 * size);
}

TEST(EpipolarTool, ThePreviewShowsEpipolarLinesAndCrossingsAndTheLiveStrokeEqualsReplay) {
  const TwoViewCase c = twoViewCases()[0];
  // An existing curve crossing the first stroke's surface: a segment through a point of the
  // true curve, across the first view's line of sight there.
  const Vec3 mid = c.curve(0.5);
  const Vec3 across = c.first.forward().cross(Vec3::UnitY()).normalized();
  const Polyline3 crossing = {mid - 0.3 * across, mid + 0.3 * across};
  const auto setUp = [&](session::Session& s) {
    s.apply(skein::testing::strokeThrough(
        skein::testing::projectAll(c.first, crossing), "plane",
        skein::testing::planeOptions(mid, c.first.forward().cross(across))));
    s.apply(strokeEvent(c.first, c.curve, 500, "epipolar", {}));
    s.apply(session::CameraEvent{c.second});
  };
  session::Session live = sessionWithCamera(c.first);
  session::Session replayed = sessionWithCamera(c.first);
  setUp(live);
  setUp(replayed);
  const auto second = strokeEvent(c.second, c.curve, 450, "epipolar", {}, 0.5, 2);
  const auto op = live.beginStroke(second, c.second);
  op->extend(second.stroke.points);
  const auto guides = op->preview().curvesOf(PreviewRole::Guide);
  ASSERT_EQ(guides.size(), 2U);
  // Each epipolar line is the image of a ray of the first view through an end of the first
  // stroke: the true curve's end, seen from the second view, lies on one of them.
  for (const Vec3& end : {c.curve(0.0), c.curve(1.0)}) {
    const Vec2 p = c.second.project(end).head<2>();
    double best = 1e9;
    for (const Polyline3& g : guides) {
      const Vec2 a = c.second.project(g[0]).head<2>();
      const Vec2 dir = (c.second.project(g[1]).head<2>() - a).normalized();
      const Vec2 r = p - a;
      best = std::min(best, std::abs(r.x() * dir.y() - r.y() * dir.x()));
    }
    EXPECT_LT(best, 1.0);
  }
  const auto points = op->preview().curvesOf(PreviewRole::Construction);
  ASSERT_EQ(points.size(), 1U);
  EXPECT_LT((points[0].front() - mid).norm(), 0.005 * sizeOf(c.curve));
  EXPECT_NE(op->preview().message.find("sketchability"), std::string::npos);
  expectLiveEqualsReplay(live, replayed, second);
  EXPECT_EQ(live.document().curveCount(), 2U);
}

TEST(EpipolarTool, BadInputIsAClearError) {
  const view::Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  session::Session s = sessionWithCamera(camera);
  const std::string unknown = errorOf([&] {
    s.apply(strokeEvent(camera, helixPiece(), 50, "epipolar", {{"x", 1}}));
  });
  EXPECT_NE(unknown.find("'x'"), std::string::npos) << unknown;
  s.apply(strokeEvent(camera, helixPiece(), 50, "epipolar", {}));
  const std::string same =
      errorOf([&] { s.apply(strokeEvent(camera, helixPiece(), 50, "epipolar", {})); });
  EXPECT_NE(same.find("not changed"), std::string::npos) << same;
  EXPECT_EQ(s.events().size(), 2U);
}

TEST(AutoTool, TheEpipolarMethodChoosesSymmetricOrTwoViewsByTheViewChange) {
  const nlohmann::json options = {{"method", "epipolar"}};
  // No view change before the second stroke: the symmetric pair about x = 0.
  {
    const SymmetricCase c = symmetricCases()[0];
    session::Session s = sessionWithCamera(c.camera);
    s.apply(strokeEvent(c.camera, c.curve, 500, "auto", options));
    EXPECT_EQ(s.document().curveCount(), 0U);
    ASSERT_NE(s.document().toolState.get<FirstStroke>(gestures::kAutoFirstKey), nullptr);
    s.apply(strokeEvent(c.camera, mirroredX(c.curve), 431, "auto", options));
    ASSERT_EQ(s.document().curveCount(), 2U);
    EXPECT_EQ(s.document().layers[0].curves[0].type, "symmetric");
    EXPECT_EQ(s.document().layers[0].curves[0].tool, "auto");
    expectClean(s.document().layers[0].curves[0].points, c.curve);
    expectClean(s.document().layers[0].curves[1].points, mirroredX(c.curve));
    EXPECT_EQ(s.document().toolState.get<FirstStroke>(gestures::kAutoFirstKey), nullptr);
    EXPECT_EQ(s.timings().back().outcome.gesture, "none");
  }
  // A view change before it: the two-view curve.
  {
    const TwoViewCase c = twoViewCases()[0];
    session::Session s = sessionWithCamera(c.first);
    s.apply(strokeEvent(c.first, c.curve, 500, "auto", options));
    s.apply(session::CameraEvent{c.second});
    s.apply(strokeEvent(c.second, c.curve, 470, "auto", options));
    ASSERT_EQ(s.document().curveCount(), 1U);
    EXPECT_EQ(s.document().layers[0].curves[0].type, "epipolar");
    expectClean(s.document().layers[0].curves[0].points, c.curve);
    s.apply(session::CommandEvent{"undo"});
    EXPECT_NE(s.document().toolState.get<FirstStroke>(gestures::kAutoFirstKey), nullptr);
  }
  // Without the option, auto inks as before; a bad method is an error naming the choices.
  const view::Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  session::Session s = sessionWithCamera(camera);
  s.apply(strokeEvent(camera, helixPiece(), 300, "auto", nlohmann::json::object()));
  EXPECT_EQ(s.document().curveCount(), 1U);
  const std::string bad = errorOf([&] {
    s.apply(strokeEvent(camera, helixPiece(), 300, "auto", {{"method", "twoview"}}));
  });
  EXPECT_NE(bad.find("epipolar"), std::string::npos) << bad;
}

// Distance in pixels from p to the image of the two-point world line g in `camera`.
double pixelDistanceToLine(const view::Camera& camera, const Polyline3& g, const Vec2& p) {
  const Vec2 a = camera.project(g[0]).head<2>();
  const Vec2 dir = (camera.project(g[1]).head<2>() - a).normalized();
  const Vec2 r = p - a;
  return std::abs(r.x() * dir.y() - r.y() * dir.x());
}

TEST(AutoTool, TheEpipolarMethodsGuidesShowTheFirstStrokeAndItsLines) {
  const nlohmann::json epipolar = {{"method", "epipolar"}};
  const TwoViewCase c = twoViewCases()[0];
  session::Session s = sessionWithCamera(c.first);
  const Tool& tool = s.tools().get("auto");
  const auto guidesIn = [&](const nlohmann::json& options) {
    return tool.guides(s.toolContext(), *parseToolOptions(tool, options));
  };
  EXPECT_TRUE(guidesIn(epipolar).empty());  // nothing pending yet
  const auto first = strokeEvent(c.first, c.curve, 500, "auto", epipolar);
  s.apply(first);
  EXPECT_TRUE(guidesIn(nlohmann::json::object()).empty());  // ink: no pair guides
  const Vec2 startPx = first.stroke.points.front().position;
  const Vec2 endPx = first.stroke.points.back().position;
  // The same view: the first stroke and the receding lines through its ends.
  {
    const std::vector<Polyline3> g = guidesIn(epipolar);
    ASSERT_EQ(g.size(), 3U);
    EXPECT_LT((c.first.project(g[0].back()).head<2>() - endPx).norm(), 3.0);
    EXPECT_LT(std::min(pixelDistanceToLine(c.first, g[1], startPx),
                       pixelDistanceToLine(c.first, g[2], startPx)),
              3.0);
    EXPECT_LT(std::min(pixelDistanceToLine(c.first, g[1], endPx),
                       pixelDistanceToLine(c.first, g[2], endPx)),
              3.0);
  }
  // Another view: the epipolar lines, through the images of the curve's ends.
  s.apply(session::CameraEvent{c.second});
  const std::vector<Polyline3> g = guidesIn(epipolar);
  ASSERT_EQ(g.size(), 3U);
  for (const Vec3& end : {c.curve(0.0), c.curve(1.0)}) {
    const Vec2 p = c.second.project(end).head<2>();
    EXPECT_LT(
        std::min(pixelDistanceToLine(c.second, g[1], p), pixelDistanceToLine(c.second, g[2], p)),
        3.0);
  }
}

}  // namespace
}  // namespace skein::tools::methods3d
