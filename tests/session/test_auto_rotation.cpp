// Automatic paper rotation: due exactly 3 s after the end of a curve's first stroke, and only
// then; not after a second stroke, another event, an untimed stroke, in 3D, or when switched off;
// the target turn by hand for lines and arcs, about the stroke's middle.
#include "skein/session/auto_rotation.h"
#include "skein/session/session.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/sketchbook/sketchbook.h"
#include "skein/view/paper_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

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

// The ground truth of the rotation tests: an arc on the page (page units), centred at the page
// origin, radius 1.5, from 120 to 240 degrees: it bulges left; 300 px across at the test's scale
// of 200 px a unit (chord 520 px, sagitta 150 px: a medium arc, which turns to bulge up and left).
std::vector<Vec3> pageArc(double from = 0.0, double to = 1.0, int n = 200, double dx = 0.0) {
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double a = kPi * (2.0 / 3.0 + (from + (to - from) * i / (n - 1)) * 2.0 / 3.0);
    out.emplace_back(dx + 1.5 * std::cos(a), 1.5 * std::sin(a), 0.0);
  }
  return out;
}

// A stroke of `tool` along the page points as `camera` sees them, with seeded pixel noise
// (sigma 0.5 px), 4 ms a sample, starting at `atMs`; no options: the ink tool's plane is the view
// plane through the camera's target, which the rotation moves (on the page).
StrokeEvent strokeAlong(const std::string& tool, const view::Camera& camera,
                        const std::vector<Vec3>& page, double atMs, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.5);
  StrokeEvent e;
  e.tool = tool;
  e.atMs = atMs;
  for (std::size_t i = 0; i < page.size(); ++i) {
    const Vec2 px = camera.project(page[i]).head<2>() + Vec2(noise(rng), noise(rng));
    e.stroke.points.push_back({px, 4.0 * static_cast<double>(i), 1.0});
  }
  return e;
}

// Applies the event and checks the document's and the book's invariants.
void applyChecked(Session& s, const Event& e) {
  s.apply(e);
  s.document().validate();
  tools::sketchbook::validateSketchbook(s.document());
}

// The largest distance from a point of `a` to the polyline `b`, and the RMS one.
double farthestFrom(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double* rms = nullptr) {
  double worst = 0.0;
  double sum = 0.0;
  for (const Vec3& p : a) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {
      const Vec3 d = b[i + 1] - b[i];
      const double t = std::clamp((p - b[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (p - b[i] - t * d).norm());
    }
    worst = std::max(worst, nearest);
    sum += nearest * nearest;
  }
  if (rms != nullptr) {
    *rms = std::sqrt(sum / static_cast<double>(a.size()));
  }
  return worst;
}

// ILoveSketch's automatic rotation (Fig. 8) as it is meant: the first stroke of an arc, a pause,
// the paper turns (the camera event dueAutoRotation asks for), and two more strokes along the
// arc drawn in the turned paper refine the same wet curve, in place.
TEST(AutoRotation, TheStrokesAfterTheRotationRefineTheWetCurve) {
  for (const std::string tool : {"ink", "auto"}) {
    Session s = paperSession();
    const view::Camera before = s.camera();
    applyChecked(s, strokeAlong(tool, before, pageArc(), 1000.0, 1));  // ends at 1796 ms
    ASSERT_EQ(s.document().curveCount(), 1U);
    const document::Id id = s.document().layers[0].curves[0].id;
    // Still wet when the rotation is due (3 s after the stroke), and until the pause plus the
    // usual 1.5 s have passed.
    EXPECT_GT(tools::ink::wetCurveWetness(s.document(), 4796.0), 0.0);
    EXPECT_TRUE(tools::ink::wetCurveDisplay(s.document(), 6200.0));
    EXPECT_FALSE(tools::ink::wetCurveDisplay(s.document(), 6297.0));
    EXPECT_FALSE(dueAutoRotation(s, 4795.0));
    const std::optional<AutoRotation> due = dueAutoRotation(s, 4796.0);
    ASSERT_TRUE(due) << tool;
    // Bulging left (180 degrees), it turns to bulge towards 135 degrees: -45 degrees.
    EXPECT_NEAR(due->turn.radians, -kPi / 4, 0.05) << tool;
    applyChecked(s, CameraEvent{due->camera, 5396.0});  // after the app's 0.6 s animation
    const view::Camera turned = s.camera();
    ASSERT_FALSE(turned == before);
    // Two more strokes along the arc in the turned paper: the first within the first stroke's
    // lapse (dry at 1796 + 4500 ms), the second in the rhythm they set.
    applyChecked(s, strokeAlong(tool, turned, pageArc(), 5700.0, 2));
    applyChecked(s, strokeAlong(tool, turned, pageArc(0.1, 0.95, 180), 7200.0, 3));
    ASSERT_EQ(s.document().curveCount(), 1U) << tool;
    const document::Curve& c = s.document().layers[0].curves[0];
    EXPECT_EQ(c.id, id);
    EXPECT_EQ(c.strokes.size(), 3U);
    const auto* wet = s.document().toolState.get<tools::ink::WetCurve>(tools::ink::kWetCurveKey);
    ASSERT_NE(wet, nullptr) << tool;
    EXPECT_EQ(wet->curve, id);
    EXPECT_EQ(wet->spans.size(), 3U);         // refined, not oversketched (that would be dry)
    EXPECT_EQ(wet->estimate.strokeCount, 3);  // averaged in the first camera's pixels
    EXPECT_TRUE(wet->camera == before);
    // On the arc, in page units (200 px a unit): within 0.75 px RMS and 3.5 px at worst both ways
    // (the bounds of the plane tools' three-stroke test: 0.5 px noise here).
    const std::vector<Vec3> truth = pageArc(0.0, 1.0, 4000);
    double rms = 0.0;
    EXPECT_LE(farthestFrom(c.points, truth, &rms), 3.5 / 200.0) << tool;
    EXPECT_LE(rms, 0.75 / 200.0) << tool;
    EXPECT_LE(farthestFrom(truth, c.points), 3.5 / 200.0) << tool;
    for (const Vec3& p : c.points) {
      EXPECT_NEAR(p.z(), 0.0, 1e-9);  // on the page
    }
    // A stroke elsewhere (the arc 1 unit to the right) still starts a new curve.
    applyChecked(s, strokeAlong(tool, turned, pageArc(0.0, 1.0, 200, 1.0), 8700.0, 4));
    EXPECT_EQ(s.document().curveCount(), 2U) << tool;
    // Replay gives the same model.
    Session replayed(SceneSpec{});
    replayed.applyAll(s.events());
    EXPECT_EQ(replayed.document(), s.document()) << tool;
  }
}

TEST(AutoRotation, WithoutAutomaticRotationTheFirstStrokeDriesAfterTheUsualLapse) {
  Session s = paperSession();
  applyChecked(s, CommandEvent{"paper_auto_rotate", {{"on", false}}, 500.0});
  applyChecked(s, strokeAlong("ink", s.camera(), pageArc(), 1000.0, 1));  // ends at 1796 ms
  EXPECT_GT(tools::ink::wetCurveWetness(s.document(), 3295.0), 0.0);
  EXPECT_EQ(tools::ink::wetCurveWetness(s.document(), 3296.0), 0.0);  // 1.5 s after the end
  EXPECT_FALSE(tools::ink::wetCurveDisplay(s.document(), 3297.0));
  // A stroke along it after that does not refine it (it oversketches the dry curve).
  applyChecked(s, strokeAlong("ink", s.camera(), pageArc(), 3400.0, 2));
  const auto* wet = s.document().toolState.get<tools::ink::WetCurve>(tools::ink::kWetCurveKey);
  EXPECT_TRUE(wet == nullptr || wet->spans.size() == 1U);
  // Switched on, the same stroke at the same moment refines it: the hold follows the book.
  Session on = paperSession();
  applyChecked(on, strokeAlong("ink", on.camera(), pageArc(), 1000.0, 1));
  applyChecked(on, strokeAlong("ink", on.camera(), pageArc(), 3400.0, 2));
  wet = on.document().toolState.get<tools::ink::WetCurve>(tools::ink::kWetCurveKey);
  ASSERT_NE(wet, nullptr);
  EXPECT_EQ(wet->spans.size(), 2U);
  // Not in the paper (a perspective view): no hold either.
  Session persp(SceneSpec{});
  applyChecked(
      persp,
      CameraEvent{view::Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40, 1600, 1000), 0.0});
  applyChecked(persp, strokeAlong("ink", persp.camera(), pageArc(), 1000.0, 1));
  EXPECT_EQ(tools::ink::wetCurveWetness(persp.document(), 3296.0), 0.0);
}

}  // namespace
}  // namespace skein::session
