// Multi-stroke inking of the two curves of the two-curve tools (symmetric, epipolar, auto's
// epipolar method): known 3D curves (and their mirror, or a second camera) projected into the
// views, each curve drawn as three noisy strokes in a timed session, against the same curves
// drawn as one noisy stroke each; drying by at_ms and by a tap, undo one stroke at a time, replay.

#include "methods3d_tool_test_util.h"
#include "skein/tools/gestures/auto_tool.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/methods3d/epipolar_tool.h"
#include "skein/tools/methods3d/first_stroke.h"
#include "skein/tools/methods3d/symmetric_tool.h"
#include "skein/tools/methods3d/two_curve_ink.h"

#include <gtest/gtest.h>

#include <cstdio>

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

// A stroke of curve f seen by camera, n samples 1 ms apart (a brisk stroke), with seeded 1 px
// noise, beginning at session time atMs.
session::StrokeEvent timedStroke(const view::Camera& camera, const Curve3& f, int n,
                                 const std::string& tool, const nlohmann::json& options,
                                 unsigned seed, double atMs, double sigma = 1.0) {
  session::StrokeEvent e = strokeEvent(camera, f, n, tool, options, sigma, seed);
  for (std::size_t i = 0; i < e.stroke.points.size(); ++i) {
    e.stroke.points[i].timeMs = static_cast<double>(i);
  }
  e.atMs = atMs;
  return e;
}

// The model's curves (not the 2D curves being inked).
std::vector<const document::Curve*> modelCurves(const document::Document& doc) {
  std::vector<const document::Curve*> out;
  for (const document::Curve& c : doc.layers[0].curves) {
    if (!isTwoCurveInk(c)) {
      out.push_back(&c);
    }
  }
  return out;
}

std::size_t inkCurves(const document::Document& doc) {
  return doc.curveCount() - modelCurves(doc).size();
}

// The stroke sizes and seeds of the three strokes of a curve: about 1 s apart, each 0.5 s long.
struct Strokes {
  int samples;
  unsigned seed;
};
const std::vector<Strokes> kThree = {{500, 0}, {470, 1}, {520, 2}};

// RMS and max error of the pair against the truth, as fractions of the curve's size.
struct PairError {
  double rms = 0.0;
  double max = 0.0;
};

PairError pairError(const std::vector<const document::Curve*>& curves,
                    const std::vector<Curve3>& truth) {
  PairError e;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const view::testing::Error3 d = errorTo(curves[i]->points, truth[i]);
    e.rms = std::max(e.rms, d.rms / sizeOf(truth[i]));
    e.max = std::max(e.max, d.max / sizeOf(truth[i]));
  }
  return e;
}

TEST(TwoCurveInk, SymmetricCurvesOfThreeNoisyStrokesComeBackCloserThanOneStrokeEach) {
  double sumOne = 0.0;
  double sumThree = 0.0;
  int better = 0;
  int runs = 0;
  for (const SymmetricCase& c : symmetricCases()) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(c.name + " seed " + std::to_string(seed));
      const std::vector<Curve3> truth = {c.curve, mirroredX(c.curve)};
      // One noisy stroke per curve (untimed: each dries at once).
      session::Session one = sessionWithCamera(c.camera);
      one.apply(strokeEvent(c.camera, c.curve, 500, "symmetric", {}, 1.0, 10 * seed));
      one.apply(strokeEvent(c.camera, truth[1], 500, "symmetric", {}, 1.0, 10 * seed + 5));
      const PairError e1 = pairError(modelCurves(one.document()), truth);
      // Three noisy strokes per curve, about 1 s apart; the mirror's first stroke comes after
      // the first curve dried (2 x 1 s after its last stroke ended).
      session::Session three = sessionWithCamera(c.camera);
      double t = 0.0;
      for (const Strokes& k : kThree) {
        three.apply(
            timedStroke(c.camera, c.curve, k.samples, "symmetric", {}, 10 * seed + k.seed, t));
        three.document().validate();
        EXPECT_EQ(three.document().curveCount(), 1U);  // one wet 2D curve, refined in place
        t += 1000.0;
      }
      EXPECT_EQ(three.document().toolState.get<FirstStroke>(kSymmetricFirstKey), nullptr);
      t += 2500.0;
      std::vector<document::Id> ids;
      for (std::size_t k = 0; k < kThree.size(); ++k) {
        three.apply(timedStroke(c.camera, truth[1], kThree[k].samples, "symmetric", {},
                                10 * seed + 5 + kThree[k].seed, t));
        three.document().validate();
        // The pair is built at the mirror's first stroke and rebuilt in place by the others.
        const std::vector<const document::Curve*> pair = modelCurves(three.document());
        ASSERT_EQ(pair.size(), 2U);
        EXPECT_EQ(inkCurves(three.document()), 1U);
        if (k == 0) {
          ids = {pair[0]->id, pair[1]->id};
        }
        EXPECT_EQ(pair[0]->id, ids[0]);
        EXPECT_EQ(pair[1]->id, ids[1]);
        EXPECT_EQ(pair[0]->strokes.size(), 3U);
        EXPECT_EQ(pair[1]->strokes.size(), k + 1);
        t += 1000.0;
      }
      const auto* first = three.document().toolState.get<FirstStroke>(kSymmetricFirstKey);
      ASSERT_NE(first, nullptr);
      EXPECT_EQ(first->later.size(), 2U);
      EXPECT_EQ(first->built, ids);
      const PairError e3 = pairError(modelCurves(three.document()), truth);
      // Within the documented bounds for noisy strokes (1 % RMS, 5 % at worst).
      EXPECT_LT(e3.rms, 0.01);
      EXPECT_LT(e3.max, 0.05);
      std::printf(
          "  %-20s seed %u  one stroke: RMS %.3f %% max %.3f %%   three: RMS %.3f %% "
          "max %.3f %%\n",
          c.name.c_str(), seed, 100 * e1.rms, 100 * e1.max, 100 * e3.rms, 100 * e3.max);
      sumOne += e1.rms;
      sumThree += e3.rms;
      better += e3.rms < e1.rms ? 1 : 0;
      ++runs;
    }
  }
  std::printf("  mean RMS: one stroke %.3f %%, three strokes %.3f %%; better in %d of %d\n",
              100 * sumOne / runs, 100 * sumThree / runs, better, runs);
  EXPECT_LT(sumThree, 0.9 * sumOne);
  EXPECT_GE(better, runs * 3 / 4);
}

TEST(TwoCurveInk, TwoViewCurvesOfThreeNoisyStrokesComeBackCloserThanOneStrokeEach) {
  double sumOne = 0.0;
  double sumThree = 0.0;
  int better = 0;
  int runs = 0;
  for (const TwoViewCase& c : twoViewCases()) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(c.name + " seed " + std::to_string(seed));
      session::Session one = sessionWithCamera(c.first);
      one.apply(strokeEvent(c.first, c.curve, 500, "epipolar", {}, 1.0, 10 * seed));
      one.apply(session::CameraEvent{c.second});
      one.apply(strokeEvent(c.second, c.curve, 500, "epipolar", {}, 1.0, 10 * seed + 5));
      const PairError e1 = pairError(modelCurves(one.document()), {c.curve});
      session::Session three = sessionWithCamera(c.first);
      double t = 0.0;
      for (const Strokes& k : kThree) {
        three.apply(
            timedStroke(c.first, c.curve, k.samples, "epipolar", {}, 10 * seed + k.seed, t));
        t += 1000.0;
      }
      EXPECT_EQ(three.document().curveCount(), 1U);
      // The view turns while the first curve is still wet: the next stroke, from the new view,
      // is not along it (another camera), so the first curve dries and the 3D curve appears.
      three.apply(session::CameraEvent{c.second});
      for (const Strokes& k : kThree) {
        three.apply(
            timedStroke(c.second, c.curve, k.samples, "epipolar", {}, 10 * seed + 5 + k.seed, t));
        three.document().validate();
        ASSERT_EQ(modelCurves(three.document()).size(), 1U);
        t += 1000.0;
      }
      const document::Curve& r = *modelCurves(three.document())[0];
      ASSERT_EQ(r.strokes.size(), 6U);
      EXPECT_EQ(r.strokes[2].camera, c.first);
      EXPECT_EQ(r.strokes[3].camera, c.second);
      // The second curve dries at a tap (the tool's dry command): the 2D curve goes, the state
      // is cleared, the 3D curve stays.
      three.apply(session::CommandEvent{"epipolar_dry"});
      three.document().validate();
      EXPECT_EQ(three.document().curveCount(), 1U);
      EXPECT_EQ(three.document().toolState.get<FirstStroke>(kEpipolarFirstKey), nullptr);
      EXPECT_EQ(three.document().toolState.get<ink::WetCurve>(ink::kWetCurveKey), nullptr);
      const PairError e3 = pairError(modelCurves(three.document()), {c.curve});
      EXPECT_LT(e3.rms, 0.01);
      EXPECT_LT(e3.max, 0.05);
      std::printf(
          "  %-12s seed %u  one stroke: RMS %.3f %% max %.3f %%   three: RMS %.3f %% "
          "max %.3f %%\n",
          c.name.c_str(), seed, 100 * e1.rms, 100 * e1.max, 100 * e3.rms, 100 * e3.max);
      sumOne += e1.rms;
      sumThree += e3.rms;
      better += e3.rms < e1.rms ? 1 : 0;
      ++runs;
    }
  }
  std::printf("  mean RMS: one stroke %.3f %%, three strokes %.3f %%; better in %d of %d\n",
              100 * sumOne / runs, 100 * sumThree / runs, better, runs);
  EXPECT_LT(sumThree, 0.8 * sumOne);
  EXPECT_GE(better, runs * 3 / 4);
}

// The events of a symmetric pair of two strokes per curve: the first curve dries by time.
std::vector<session::Event> symmetricSession(const SymmetricCase& c) {
  std::vector<session::Event> events;
  events.emplace_back(session::CameraEvent{c.camera});
  events.emplace_back(timedStroke(c.camera, c.curve, 400, "symmetric", {}, 1, 0.0));
  events.emplace_back(timedStroke(c.camera, c.curve, 420, "symmetric", {}, 2, 900.0));
  events.emplace_back(timedStroke(c.camera, mirroredX(c.curve), 400, "symmetric", {}, 3, 5000.0));
  events.emplace_back(timedStroke(c.camera, mirroredX(c.curve), 380, "symmetric", {}, 4, 6000.0));
  return events;
}

TEST(TwoCurveInk, UndoStepsBackOneStrokeAtATimeAndReplayIsEqual) {
  const SymmetricCase c = symmetricCases()[0];
  const std::vector<session::Event> events = symmetricSession(c);
  session::Session s(session::SceneSpec{});
  std::vector<document::Document> after;
  for (const session::Event& e : events) {
    s.apply(e);
    after.push_back(s.document());
  }
  // After each stroke: the wet first curve (1 then 1, refined), then the pair and the wet mirror.
  EXPECT_EQ(after[1].curveCount(), 1U);
  EXPECT_EQ(after[2].curveCount(), 1U);
  EXPECT_EQ(after[2].layers[0].curves[0].id, after[1].layers[0].curves[0].id);
  EXPECT_EQ(after[3].curveCount(), 3U);
  EXPECT_EQ(after[4].curveCount(), 3U);
  EXPECT_NE(after[3].toolState.get<FirstStroke>(kSymmetricFirstKey), nullptr);
  // Replay gives the same document bit for bit.
  session::Session replayed(session::SceneSpec{});
  for (const session::Event& e : s.events()) {
    replayed.apply(e);
  }
  EXPECT_EQ(replayed.document(), s.document());
  // Undo: back one stroke at a time (the curves and the tool state; ids are never reused).
  for (std::size_t k = after.size() - 1; k-- > 0;) {
    s.apply(session::CommandEvent{"undo"});
    EXPECT_EQ(s.document().layers, after[k].layers) << "after undo to event " << k;
    EXPECT_EQ(s.document().toolState, after[k].toolState) << "after undo to event " << k;
  }
  // Redo all, then a live stroke refining the mirror equals its replay.
  for (std::size_t k = 1; k < after.size(); ++k) {
    s.apply(session::CommandEvent{"redo"});
  }
  EXPECT_EQ(s.document(), after.back());
  session::Session live(session::SceneSpec{});
  session::Session again(session::SceneSpec{});
  for (const session::Event& e : events) {
    live.apply(e);
    again.apply(e);
  }
  expectLiveEqualsReplay(
      live, again, timedStroke(c.camera, mirroredX(c.curve), 410, "symmetric", {}, 5, 7000.0));
  EXPECT_EQ(modelCurves(live.document()).size(), 2U);
  EXPECT_EQ(modelCurves(live.document())[1]->strokes.size(), 3U);
}

TEST(TwoCurveInk, ACurveDriesByTimeOrByATapNotByAStrokeAlongIt) {
  const SymmetricCase c = symmetricCases()[2];
  // A stroke along the first curve after it dried (2 x the rhythm after its last stroke) does
  // not refine it: it is the mirror (drawn along the first curve: the pair is degenerate but the
  // state says what happened).
  {
    session::Session s = sessionWithCamera(c.camera);
    s.apply(timedStroke(c.camera, c.curve, 400, "symmetric", {}, 1, 0.0));
    s.apply(timedStroke(c.camera, c.curve, 400, "symmetric", {}, 2, 1000.0));
    EXPECT_EQ(s.document().toolState.get<FirstStroke>(kSymmetricFirstKey), nullptr);
    // Dries at 1400 + 2 x 1000 = 3400 ms.
    s.apply(timedStroke(c.camera, mirroredX(c.curve), 400, "symmetric", {}, 3, 3401.0));
    const auto* first = s.document().toolState.get<FirstStroke>(kSymmetricFirstKey);
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first->later.size(), 1U);
    EXPECT_EQ(modelCurves(s.document()).size(), 2U);
  }
  // A tap (the tool's dry command) dries the first curve at once: the next stroke, even along
  // where the first curve was and soon after, is its mirror.
  {
    session::Session s = sessionWithCamera(c.camera);
    s.apply(timedStroke(c.camera, c.curve, 400, "symmetric", {}, 1, 0.0));
    s.apply(session::CommandEvent{"symmetric_dry"});
    EXPECT_EQ(s.document().curveCount(), 0U);
    const auto* first = s.document().toolState.get<FirstStroke>(kSymmetricFirstKey);
    ASSERT_NE(first, nullptr);
    EXPECT_TRUE(first->later.empty());
    s.apply(timedStroke(c.camera, mirroredX(c.curve), 400, "symmetric", {}, 3, 600.0));
    EXPECT_EQ(modelCurves(s.document()).size(), 2U);
    // A tap on nothing wet changes nothing... after the mirror it ends the pair.
    s.apply(session::CommandEvent{"symmetric_dry"});
    EXPECT_EQ(s.document().curveCount(), 2U);
    EXPECT_EQ(s.document().toolState.get<FirstStroke>(kSymmetricFirstKey), nullptr);
  }
  // Another tool's dry (ink_dry dries any wet curve) leaves the 2D curve in the document, dry;
  // it has no world spline (so nothing oversketches or connects to it), and the tool's next
  // stroke settles it: it is the first curve, the stroke its mirror.
  {
    session::Session s = sessionWithCamera(c.camera);
    s.apply(timedStroke(c.camera, c.curve, 400, "symmetric", {}, 1, 0.0));
    s.apply(session::CommandEvent{"ink_dry"});
    ASSERT_EQ(s.document().curveCount(), 1U);
    const document::Curve& dry = s.document().layers[0].curves[0];
    EXPECT_TRUE(isTwoCurveInk(dry));
    EXPECT_EQ(dry.data.get<ink::WorldSpline>(ink::kSplineKey), nullptr);
    EXPECT_EQ(s.document().toolState.get<FirstStroke>(kSymmetricFirstKey), nullptr);
    const document::Id dryId = dry.id;
    s.apply(timedStroke(c.camera, mirroredX(c.curve), 400, "symmetric", {}, 3, 600.0));
    s.document().validate();
    EXPECT_EQ(modelCurves(s.document()).size(), 2U);
    EXPECT_EQ(inkCurves(s.document()), 1U);
    EXPECT_EQ(s.document().findCurve(dryId), nullptr);
  }
  // The mirror drawn while the first curve is still wet (elsewhere: not along it) dries it and
  // builds the pair at once.
  {
    session::Session s = sessionWithCamera(c.camera);
    s.apply(timedStroke(c.camera, c.curve, 400, "symmetric", {}, 1, 0.0));
    s.apply(timedStroke(c.camera, mirroredX(c.curve), 400, "symmetric", {}, 3, 500.0));
    EXPECT_EQ(modelCurves(s.document()).size(), 2U);
    EXPECT_EQ(inkCurves(s.document()), 1U);
  }
}

// The tools themselves take a click as the tap: it dries the wet curve, as their dry command.
TEST(TwoCurveInk, AClickWithTheToolsDriesTheWetCurve) {
  const SymmetricCase c = symmetricCases()[0];
  for (const std::string tool : {"symmetric", "epipolar"}) {
    session::Session s = sessionWithCamera(c.camera);
    s.apply(timedStroke(c.camera, c.curve, 500, tool, {}, 1, 0.0));
    ASSERT_EQ(s.document().curveCount(), 1U) << tool;
    s.apply(skein::testing::strokeThrough({{640, 400}}, tool, nlohmann::json::object()));
    EXPECT_EQ(s.document().curveCount(), 0U) << tool;
    const std::string key = tool == "symmetric" ? kSymmetricFirstKey : kEpipolarFirstKey;
    const auto* first = s.document().toolState.get<FirstStroke>(key);
    ASSERT_NE(first, nullptr) << tool;
    EXPECT_TRUE(first->later.empty()) << tool;
    s.document().validate();
  }
}

TEST(TwoCurveInk, AutosEpipolarMethodInksEachCurveAndATapDriesIt) {
  const nlohmann::json options = {{"method", "epipolar"}};
  const SymmetricCase c = symmetricCases()[0];
  session::Session s = sessionWithCamera(c.camera);
  s.apply(timedStroke(c.camera, c.curve, 500, "auto", options, 1, 0.0));
  s.apply(timedStroke(c.camera, c.curve, 480, "auto", options, 2, 1000.0));
  EXPECT_EQ(s.document().curveCount(), 1U);
  EXPECT_EQ(s.document().layers[0].curves[0].tool, "auto.epipolar");
  // A tap (a click) dries it: it becomes the pending first curve.
  s.apply(skein::testing::strokeThrough({{640, 400}}, "auto", options));
  EXPECT_EQ(s.timings().back().outcome.gesture, "tap");
  EXPECT_EQ(s.document().curveCount(), 0U);
  const auto* first = s.document().toolState.get<FirstStroke>(gestures::kAutoFirstKey);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->later.size(), 1U);
  s.apply(timedStroke(c.camera, mirroredX(c.curve), 500, "auto", options, 3, 2000.0));
  s.apply(timedStroke(c.camera, mirroredX(c.curve), 470, "auto", options, 4, 3000.0));
  const std::vector<const document::Curve*> pair = modelCurves(s.document());
  ASSERT_EQ(pair.size(), 2U);
  EXPECT_EQ(pair[0]->type, "symmetric");
  EXPECT_EQ(pair[0]->tool, "auto");
  EXPECT_EQ(pair[1]->strokes.size(), 2U);
  expectNoisy(pair[0]->points, c.curve);
  expectNoisy(pair[1]->points, mirroredX(c.curve));
  // The model's own ink is untouched by the 2D curves: a plain auto stroke later is ink.
  s.apply(skein::testing::strokeThrough({{640, 400}}, "auto", options));
  EXPECT_EQ(s.document().curveCount(), 2U);
  EXPECT_EQ(s.document().toolState.get<FirstStroke>(gestures::kAutoFirstKey), nullptr);
}

TEST(TwoCurveInk, ThePreviewWhileTheFirstCurveIsWetShowsItsRecedingLines) {
  const SymmetricCase c = symmetricCases()[0];
  session::Session s = sessionWithCamera(c.camera);
  s.apply(timedStroke(c.camera, c.curve, 400, "symmetric", {}, 1, 0.0));
  const auto mirror = timedStroke(c.camera, mirroredX(c.curve), 400, "symmetric", {}, 3, 500.0);
  const auto op = s.beginStroke(mirror, c.camera);
  op->extend(mirror.stroke.points);
  EXPECT_EQ(op->preview().curvesOf(PreviewRole::Guide).size(), 2U);
  EXPECT_EQ(op->preview().curvesOf(PreviewRole::Construction).size(), 1U);
  // The epipolar tool: while the first curve is wet its guides are empty in its own view, and
  // the epipolar lines from another.
  const TwoViewCase v = twoViewCases()[0];
  session::Session e = sessionWithCamera(v.first);
  e.apply(timedStroke(v.first, v.curve, 400, "epipolar", {}, 1, 0.0));
  EXPECT_FALSE(e.tools().get("epipolar").poll(e.toolContext()).has_value());
  e.apply(session::CameraEvent{v.second});
  EXPECT_EQ(e.tools()
                .get("epipolar")
                .guides(e.toolContext(),
                        *e.tools()
                             .get("epipolar")
                             .parseOptions(json::JsonReader(nlohmann::json::object(), "")))
                .size(),
            2U);
}

}  // namespace
}  // namespace skein::tools::methods3d
