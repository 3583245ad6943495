// The auto tool through the session: plain strokes become ink strokes or gestures, and the
// gestures act (tap dries, rolls undo and redo, scratch-out deletes or trims, lasso selects, span
// and flick after it choose a sketch surface). Gesture strokes come from the labelled corpus,
// moved to where they act; curves are checked against where they were drawn.
#include "skein/error.h"
#include "skein/io/model_json.h"
#include "skein/session/session.h"
#include "skein/tools/gestures/auto_tool.h"
#include "skein/tools/ink/wet_curve.h"

#include "support/session_builders.h"
#include "tools/gestures/gesture_corpus.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::tools::gestures {
namespace {

const view::Camera kCamera = view::Camera::lookAt({0, 0, 6}, {0, 0, 0}, {0, 1, 0}, 40, 1600, 1000);

// The first recorded-like stroke of a corpus class, moved so that its bounding-box centre is at
// `centre` (gestures do not depend on where they are drawn) and scaled about it (within the
// corpus's own range of scales).
document::Stroke gestureAt(const std::string& label, const Vec2& centre, double scale = 1.0,
                           int maxCusps = 1000) {
  const std::vector<corpus::CorpusStroke> strokes = corpus::generateClass(label);
  document::Stroke s = strokes.front().stroke;
  for (const corpus::CorpusStroke& c : strokes) {  // the first with at most maxCusps cusps
    if (recognizeGesture(c.stroke, {}).features.cusps <= maxCusps) {
      s = c.stroke;
      break;
    }
  }
  Vec2 lo = s.points.front().position;
  Vec2 hi = lo;
  for (const auto& p : s.points) {
    lo = lo.cwiseMin(p.position);
    hi = hi.cwiseMax(p.position);
  }
  const Vec2 middle = 0.5 * (lo + hi);
  for (auto& p : s.points) {
    p.position = centre + scale * (p.position - middle);
  }
  return s;
}

// A smooth horizontal arc stroke from x0 to x1 around row y, rising `height` px, 200 samples,
// 5 ms apart.
document::Stroke arcStroke(double x0, double x1, double y, double height = 80.0) {
  document::Stroke s;
  for (int i = 0; i < 200; ++i) {
    const double t = i / 199.0;
    s.points.push_back(
        {{x0 + (x1 - x0) * t, y - height * std::sin(std::numbers::pi * t)}, 5.0 * i, 1.0});
  }
  return s;
}

session::StrokeEvent autoEvent(document::Stroke stroke, double atMs) {
  session::StrokeEvent e;
  e.tool = "auto";
  e.stroke = std::move(stroke);
  e.atMs = atMs;
  return e;
}

session::Session emptySession() {
  session::Session s(session::SceneSpec{});
  s.apply(session::CameraEvent{kCamera, 0.0});
  return s;
}

const std::string& lastGesture(const session::Session& s) {
  return s.timings().back().outcome.gesture;
}

TEST(AutoTool, DesignStrokesInkAndATapDriesTheWetCurve) {
  session::Session s = emptySession();
  s.apply(autoEvent(arcStroke(400, 1200, 600), 1000));
  EXPECT_EQ(lastGesture(s), "none");
  s.apply(autoEvent(arcStroke(405, 1195, 603), 2500));  // along it, in time: refines
  ASSERT_EQ(s.document().curveCount(), 1U);
  EXPECT_EQ(s.document().layers[0].curves[0].strokes.size(), 2U);
  ASSERT_NE(s.document().toolState.find(ink::kWetCurveKey), nullptr);
  s.apply(autoEvent(gestureAt("tap", {1400, 200}), 3800));
  EXPECT_EQ(lastGesture(s), "tap");
  EXPECT_EQ(s.document().toolState.find(ink::kWetCurveKey), nullptr);
  EXPECT_EQ(s.document().layers[0].curves[0].data.find(ink::kStrokeCurvesKey), nullptr);
  EXPECT_EQ(s.document().curveCount(), 1U);  // a tap draws nothing
  // The model says which gesture each stroke was.
  const nlohmann::json model = io::modelToJson(s.document(), s.timings());
  EXPECT_EQ(model["events"][0]["gesture"], "none");
  EXPECT_EQ(model["events"][2]["gesture"], "tap");
  s.document().validate();
}

TEST(AutoTool, AClickThatDoesNotMoveIsATap) {
  session::Session s = emptySession();
  s.apply(autoEvent(arcStroke(400, 1200, 600), 1000));
  document::Stroke click;
  click.points = {{{700, 300}, 0.0, 1.0}, {{700, 300}, 90.0, 1.0}};  // one position
  s.apply(autoEvent(click, 2500));
  EXPECT_EQ(lastGesture(s), "tap");
  EXPECT_EQ(s.document().toolState.find(ink::kWetCurveKey), nullptr);
  // Tools that draw curves still need two positions.
  session::StrokeEvent onPlane = autoEvent(click, 3000);
  onPlane.tool = "ink";
  EXPECT_THROW(s.apply(onPlane), InputError);
}

TEST(AutoTool, RollsUndoAndRedo) {
  session::Session s = emptySession();
  s.apply(autoEvent(arcStroke(400, 1200, 600), 1000));
  s.apply(autoEvent(arcStroke(400, 1200, 300), 9000));  // long after: a second curve
  ASSERT_EQ(s.document().curveCount(), 2U);
  s.apply(autoEvent(gestureAt("roll_counter_clockwise", {1400, 150}), 12000));
  EXPECT_EQ(lastGesture(s), "roll_counter_clockwise");
  EXPECT_EQ(s.document().curveCount(), 1U);
  EXPECT_TRUE(s.canRedo());
  s.apply(autoEvent(gestureAt("roll_clockwise", {1400, 150}), 13000));
  EXPECT_EQ(lastGesture(s), "roll_clockwise");
  EXPECT_EQ(s.document().curveCount(), 2U);
  s.document().validate();
}

TEST(AutoTool, RollsStepBackOverAnAutomaticConnection) {
  // ILoveSketch's figure 6: a new curve starting tangentially at the end of a dry one connects to
  // it; one counter-clockwise roll gives the unconnected result, a second the state before it.
  session::Session s = emptySession();
  // A half circle's first quarter (centre (800, 600), radius 300), from its left end to the top.
  const auto quarter = [](double from, double to) {
    document::Stroke st;
    for (int i = 0; i < 200; ++i) {
      const double a = std::numbers::pi * (from + (to - from) * i / 199.0);
      st.points.push_back(
          {{800.0 - 300.0 * std::cos(a), 600.0 - 300.0 * std::sin(a)}, 5.0 * i, 1.0});
    }
    return st;
  };
  s.apply(autoEvent(quarter(0.0, 0.5), 1000));
  s.apply(autoEvent(gestureAt("tap", {1400, 900}), 2200));  // dry now
  const document::Document before = s.document();
  s.apply(autoEvent(quarter(0.5, 1.0), 5000));  // from its end, on along the circle
  EXPECT_EQ(lastGesture(s), "none");
  EXPECT_EQ(s.document().curveCount(), 2U);  // wet: it connects when it settles (dries)
  const document::Document wet = s.document();
  // The roll comes after it dried (1.5 s after the stroke's end): it has connected, and the roll
  // steps back over the connection.
  s.apply(autoEvent(gestureAt("roll_counter_clockwise", {1400, 150}), 8000));
  EXPECT_EQ(lastGesture(s), "roll_counter_clockwise");
  EXPECT_EQ(s.document().curveCount(), 2U);  // the unconnected result, dry
  EXPECT_EQ(s.document().layers[0].curves[1].points, wet.layers[0].curves[1].points);
  EXPECT_EQ(s.document().toolState.find(ink::kWetCurveKey), nullptr);
  s.document().validate();
  s.apply(autoEvent(gestureAt("roll_counter_clockwise", {1400, 150}), 9000));
  EXPECT_EQ(lastGesture(s), "roll_counter_clockwise");
  EXPECT_EQ(s.document().curveCount(), 1U);
  EXPECT_EQ(s.document().layers[0].curves[0].points, before.layers[0].curves[0].points);
  EXPECT_EQ(s.document().layers[0].curves[0].strokes, before.layers[0].curves[0].strokes);
  EXPECT_EQ(s.document().layers[0].curves[0].data, before.layers[0].curves[0].data);
  EXPECT_EQ(s.document().layers, before.layers);  // before the curve (ids are never reused)
  EXPECT_EQ(s.document().toolState, before.toolState);
  s.apply(autoEvent(gestureAt("roll_clockwise", {1400, 150}), 10000));
  s.apply(autoEvent(gestureAt("roll_clockwise", {1400, 150}), 11000));
  ASSERT_EQ(s.document().curveCount(), 1U);  // connected again
  EXPECT_EQ(s.document().layers[0].curves[0].strokes.size(), 2U);
  // Replay gives the same.
  session::Session r = emptySession();
  r.applyAll(std::vector<session::Event>(s.events().begin() + 1, s.events().end()));
  EXPECT_EQ(r.document(), s.document());
  s.document().validate();
}

TEST(AutoTool, ScratchOutDeletesWhatItCoversAndTrimsALittle) {
  session::Session s = emptySession();
  // Two ink curves (drawn with the ink tool, which never reads gestures): a small one, c1, that
  // a scratch-out covers, and a long one, c2, whose left end it covers.
  session::StrokeEvent small = autoEvent(arcStroke(790, 812, 505, 6), 1000);
  small.tool = "ink";
  s.apply(small);
  session::StrokeEvent long_ = autoEvent(arcStroke(200, 1400, 900), 9000);
  long_.tool = "ink";
  s.apply(long_);
  ASSERT_EQ(s.document().curveCount(), 2U);
  s.apply(autoEvent(gestureAt("scratch_out", {800, 500}, 2.0), 15000));
  ASSERT_EQ(lastGesture(s), "scratch_out") << s.timings().back().outcome.detail;
  ASSERT_EQ(s.document().curveCount(), 1U) << s.timings().back().outcome.detail;
  EXPECT_EQ(s.document().layers[0].curves[0].id, "c2");
  const std::size_t before = s.document().layers[0].curves[0].points.size();
  // A short scratch (few cusps) trims; a long one would delete the whole curve.
  s.apply(autoEvent(gestureAt("scratch_out", {205, 895}, 2.0, 4), 20000));
  ASSERT_EQ(lastGesture(s), "scratch_out");
  ASSERT_EQ(s.document().curveCount(), 1U) << s.timings().back().outcome.detail;
  const document::Curve& trimmed = s.document().layers[0].curves[0];
  EXPECT_EQ(trimmed.id, "c2");  // trimmed in place
  EXPECT_LT(trimmed.points.size(), before);
  EXPECT_GT(trimmed.points.size(), before / 2);  // only the end went
  const Vec3 leftEnd = trimmed.points.front().x() < trimmed.points.back().x()
                           ? trimmed.points.front()
                           : trimmed.points.back();
  EXPECT_GT(kCamera.project(leftEnd).x(), 212.0);  // nothing left under the scratch
  s.document().validate();
  // Undo brings the whole curve back.
  s.apply(session::CommandEvent{"undo", nlohmann::json::object(), 21000.0});
  EXPECT_EQ(s.document().layers[0].curves[0].points.size(), before);
}

TEST(AutoTool, TheLassoSpanPhraseReplaysFromPlainStrokes) {
  const auto run = [] {
    session::Session s = emptySession();
    s.apply(autoEvent(arcStroke(400, 1200, 600), 1000));
    // A small lasso around the arc's top (800, 520): selects the curve and the point there.
    s.apply(autoEvent(gestureAt("lasso", {800, 522}), 9000));
    EXPECT_EQ(lastGesture(s), "lasso");
    const Selection* sel = s.document().toolState.get<Selection>(kSelectionKey);
    EXPECT_NE(sel, nullptr);
    if (sel != nullptr) {
      EXPECT_EQ(sel->curve, "c1");
      EXPECT_LE((kCamera.project(sel->point).head<2>() - Vec2(800, 520)).norm(), 15.0);
    }
    // Right after it, a span is a gesture even far from the widget (it chooses nothing there).
    s.apply(autoEvent(gestureAt("span", {800, 380}), 10000));
    EXPECT_EQ(lastGesture(s), "span");
    EXPECT_EQ(s.document().toolState.find(kMethodKey), nullptr);
    s.document().validate();
    return s.document();
  };
  EXPECT_EQ(run(), run());  // the whole phrase is a pure function of the strokes
}

}  // namespace
}  // namespace skein::tools::gestures
