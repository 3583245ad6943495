// Automatic paper rotation: due exactly 3 s after the end of a curve's first stroke, and only
// then; not after a second stroke, another event, an untimed stroke, in 3D, or when switched off;
// the target turn by hand for lines and arcs, about the stroke's middle.
#include "skein/session/auto_rotation.h"
#include "skein/session/session.h"
#include "skein/view/paper_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::session {
namespace {

constexpr double kPi = std::numbers::pi;

view::PaperView paper() {
  view::PaperView v;
  v.scale = 200.0;
  v.width = 1600;
  v.height = 1000;
  return v;
}

// An ink stroke through pixels, 4 ms a sample, starting at `atMs`.
StrokeEvent inkStroke(const std::vector<Vec2>& pixels, std::optional<double> atMs) {
  StrokeEvent e;
  e.tool = "ink";
  e.options = {{"point", {0, 0, 0}}};
  e.atMs = atMs;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    e.stroke.points.push_back({pixels[i], 4.0 * static_cast<double>(i), 1.0});
  }
  return e;
}

// A horizontal line of 101 samples from (500, 600) to (1100, 600): 400 ms long.
std::vector<Vec2> horizontal() {
  std::vector<Vec2> out;
  for (int i = 0; i <= 100; ++i) {
    out.emplace_back(500 + 6.0 * i, 600);
  }
  return out;
}

Session paperSession() {
  Session s(SceneSpec{});
  s.apply(CameraEvent{view::paperCamera(paper()), 0.0});
  return s;
}

TEST(AutoRotation, DueExactlyThreeSecondsAfterTheFirstStrokeEnds) {
  Session s = paperSession();
  s.apply(inkStroke(horizontal(), 1000.0));  // ends at 1400 ms
  const std::optional<AutoRotation> pending = pendingAutoRotation(s);
  ASSERT_TRUE(pending);
  EXPECT_DOUBLE_EQ(pending->dueAtMs, 4400.0);
  EXPECT_EQ(pending->curve, "c1");
  EXPECT_FALSE(dueAutoRotation(s, 4399.0));
  EXPECT_FALSE(dueAutoRotation(s, 2000.0));
  ASSERT_TRUE(dueAutoRotation(s, 4400.0));
  EXPECT_TRUE(dueAutoRotation(s, 60000.0));
  // A horizontal line turns +30 degrees (to the comfortable axis) about its middle (800, 600).
  EXPECT_NEAR(pending->turn.radians, 30 * kPi / 180, 1e-9);
  EXPECT_NEAR(pending->turn.pivotPx.x(), 800, 1e-9);
  EXPECT_NEAR(pending->turn.pivotPx.y(), 600, 1e-9);
  // The camera event it asks for: the paper turned by 30 degrees, the pivot's page point kept.
  const view::PaperView to = view::paperViewOf(pending->camera);
  EXPECT_NEAR(to.angle, 30 * kPi / 180, 1e-9);
  EXPECT_NEAR(to.scale, 200, 1e-9);
  const Vec2 page = view::pixelToPage(paper(), {800, 600});  // (0, -0.5)
  const Vec3 px = pending->camera.project({page.x(), page.y(), 0});
  EXPECT_NEAR(px.x(), 800, 1e-7);
  EXPECT_NEAR(px.y(), 600, 1e-7);
  // The line's end (1100, 600) moves 300 px along 30 degrees up and right from the middle.
  const Vec2 end = view::pixelToPage(paper(), {1100, 600});
  const Vec3 endPx = pending->camera.project({end.x(), end.y(), 0});
  EXPECT_NEAR(endPx.x(), 800 + 300 * std::cos(kPi / 6), 1e-6);
  EXPECT_NEAR(endPx.y(), 600 - 300 * std::sin(kPi / 6), 1e-6);
  // Once recorded, nothing more is pending.
  s.apply(CameraEvent{pending->camera, 4400.0});
  EXPECT_FALSE(pendingAutoRotation(s));
}

TEST(AutoRotation, NotWhenSomethingElseHappenedFirst) {
  {
    Session s = paperSession();  // a second stroke along the curve refines it: no longer first
    s.apply(inkStroke(horizontal(), 1000.0));
    s.apply(inkStroke(horizontal(), 2000.0));
    EXPECT_FALSE(pendingAutoRotation(s));
  }
  {
    Session s = paperSession();  // a later event (a command) cancels the wait
    s.apply(inkStroke(horizontal(), 1000.0));
    s.apply(CommandEvent{"ink_dry", nlohmann::json::object(), 2000.0});
    EXPECT_FALSE(dueAutoRotation(s, 10000.0));
  }
  {
    Session s = paperSession();  // oversketching a dry curve: not the first stroke of a curve
    s.apply(inkStroke(horizontal(), 1000.0));
    s.apply(inkStroke(horizontal(), 11000.0));
    ASSERT_EQ(s.document().curveCount(), 1U);
    EXPECT_FALSE(dueAutoRotation(s, 20000.0));
  }
  {
    Session s = paperSession();  // an untimed stroke: no pause to measure
    s.apply(inkStroke(horizontal(), std::nullopt));
    EXPECT_FALSE(pendingAutoRotation(s));
  }
  {
    Session s(SceneSpec{});  // a perspective camera: not the paper
    s.apply(
        CameraEvent{view::Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40, 1600, 1000), 0.0});
    s.apply(inkStroke(horizontal(), 1000.0));
    EXPECT_FALSE(dueAutoRotation(s, 10000.0));
  }
}

TEST(AutoRotation, SwitchedOffAndOnAgain) {
  Session s = paperSession();
  s.apply(CommandEvent{"paper_auto_rotate", {{"on", false}}, 500.0});
  s.apply(inkStroke(horizontal(), 1000.0));
  EXPECT_FALSE(dueAutoRotation(s, 10000.0));
  s.apply(CommandEvent{"paper_auto_rotate", {{"on", true}}, 10000.0});
  // A new curve, 300 px lower (the same line again would oversketch the dry first one).
  std::vector<Vec2> lower = horizontal();
  for (Vec2& p : lower) {
    p.y() -= 300;
  }
  s.apply(inkStroke(lower, 11000.0));
  ASSERT_EQ(s.document().curveCount(), 2U);
  EXPECT_FALSE(dueAutoRotation(s, 14399.0));
  ASSERT_TRUE(dueAutoRotation(s, 14400.0));
  EXPECT_EQ(dueAutoRotation(s, 14400.0)->curve, "c2");
}

TEST(AutoRotation, TargetAnglesForOtherStrokes) {
  auto turnDeg = [](const std::vector<Vec2>& pixels) {
    Session s = paperSession();
    s.apply(inkStroke(pixels, 1000.0));
    const std::optional<AutoRotation> r = pendingAutoRotation(s);
    return r ? r->turn.radians * 180 / kPi : 0.0;
  };
  std::vector<Vec2> vertical;
  std::vector<Vec2> arc;
  for (int i = 0; i <= 100; ++i) {
    vertical.emplace_back(800, 200 + 6.0 * i);
    const double a = kPi * (0.25 + 0.5 * i / 100.0);  // bulging up, chord 566 px: a medium arc
    arc.emplace_back(800 + 400 * std::cos(a), 900 - 400 * std::sin(a));
  }
  EXPECT_NEAR(turnDeg(vertical), -60, 1e-9);
  EXPECT_NEAR(turnDeg(arc), 45, 1e-6);
  // Already comfortable: a line along 30 degrees asks for nothing.
  std::vector<Vec2> comfortable;
  for (int i = 0; i <= 100; ++i) {
    comfortable.emplace_back(600 + 5.0 * i * std::cos(kPi / 6), 700 - 5.0 * i * std::sin(kPi / 6));
  }
  Session s = paperSession();
  s.apply(inkStroke(comfortable, 1000.0));
  EXPECT_FALSE(pendingAutoRotation(s));
}

}  // namespace
}  // namespace skein::session
