// Multi-stroke inking through the session, with ground truth: a known arc on the ground plane,
// projected into the camera, drawn several times with seeded noise as timed stroke events.
#include "skein/session/session.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/ink/wet_curve.h"

#include "support/polyline_distance.h"
#include "support/session_builders.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace skein::tools::ink {
namespace {

using skein::testing::farthestFrom;
using skein::testing::projectAll;
using skein::testing::rmsFrom;

const view::Camera kCamera = view::Camera::lookAt({0, 4, 5}, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800);

// The true curve: an arc of radius 1.2 on the view plane through the origin (where the ink tool
// draws), spanned by the camera's right and up axes.
std::vector<Vec3> arc(double from = 0.0, double to = 1.0, int n = 120) {
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double s = from + (to - from) * i / (n - 1);
    const double a = 0.2 * std::numbers::pi + 0.6 * std::numbers::pi * s;
    out.push_back(1.2 * std::cos(a) * kCamera.right() +
                  (0.6 - 1.2 * std::sin(a)) * kCamera.trueUp());
  }
  return out;
}

// A stroke through the projected curve with pixel noise, beginning at `atMs`, 8 ms a sample.
session::StrokeEvent noisyStroke(const std::vector<Vec3>& curve, double sigma, unsigned seed,
                                 std::optional<double> atMs, bool reversed = false) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Vec2> pixels = projectAll(kCamera, curve);
  if (reversed) {
    std::reverse(pixels.begin(), pixels.end());
  }
  session::StrokeEvent e;
  e.tool = "ink";  // on the view plane through the origin
  e.options = {{"point", {0, 0, 0}}};
  e.atMs = atMs;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    e.stroke.points.push_back(
        {pixels[i] + Vec2(noise(rng), noise(rng)), 8.0 * static_cast<double>(i), 1.0});
  }
  return e;
}

session::Session groundSession() {
  session::Session s(session::SceneSpec{});
  s.apply(session::CameraEvent{kCamera, 0.0});
  return s;
}

TEST(Ink, StrokesAlongTheWetCurveRefineItInPlace) {
  session::Session s = groundSession();
  const std::vector<Vec3> truth = arc();
  const double size = 2 * 1.2;
  // Three strokes ~1 s apart (each ~1 s long), the second drawn back to front.
  s.apply(noisyStroke(truth, 2.0, 1, 1000.0));
  s.document().validate();
  ASSERT_EQ(s.document().curveCount(), 1U);
  const double firstError = rmsFrom(s.document().layers[0].curves[0].points, truth);
  s.apply(noisyStroke(truth, 2.0, 2, 2500.0, true));
  s.apply(noisyStroke(truth, 2.0, 3, 4000.0));
  s.document().validate();
  ASSERT_EQ(s.document().curveCount(), 1U);  // one curve, refined
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_EQ(c.id, "c1");
  EXPECT_EQ(c.strokes.size(), 3U);
  const StrokeCurves* strokes = c.data.get<StrokeCurves>(kStrokeCurvesKey);
  ASSERT_NE(strokes, nullptr);
  EXPECT_EQ(strokes->curves.size(), 3U);  // the intermediate stroke curves, shown faintly
  const WetCurve* wet = s.document().toolState.get<WetCurve>(kWetCurveKey);
  ASSERT_NE(wet, nullptr);
  EXPECT_EQ(wet->curve, "c1");
  EXPECT_EQ(wet->estimate.strokeCount, 3);
  // The average of three noisy strokes is on the plane and closer to the truth than one stroke.
  for (const Vec3& p : c.points) {
    EXPECT_NEAR(kCamera.forward().dot(p), 0.0, 1e-9);
  }
  // Averaging (older strokes weigh less: 1/4, 1/2, 1) leaves 0.65 of one stroke's noise.
  EXPECT_LE(farthestFrom(c.points, truth), 0.015 * size);
  EXPECT_LE(rmsFrom(c.points, truth), 0.005 * size);
  EXPECT_LE(firstError, 0.005 * size);
  EXPECT_GT(wetCurveWetness(s.document(), 5000.0), 0.0);
  EXPECT_EQ(wetCurveWetness(s.document(), 1e9), 0.0);
  // Undo steps back one stroke: the curve as it was after two strokes, still c1.
  s.apply(session::CommandEvent{"undo", nlohmann::json::object(), 6000.0});
  EXPECT_EQ(s.document().layers[0].curves[0].strokes.size(), 2U);
  EXPECT_EQ(s.document().toolState.get<WetCurve>(kWetCurveKey)->estimate.strokeCount, 2);
  s.document().validate();
}

TEST(Ink, RefinementConvergesTowardsTheTrueCurve) {
  // Over many trials, three strokes averaged are closer to the truth than one: with weights
  // 1/4, 1/2, 1 the noise falls to sqrt(1/16 + 1/4 + 1) / (7/4) = 0.65 of one stroke's.
  const std::vector<Vec3> truth = arc();
  double one = 0.0;
  double three = 0.0;
  for (unsigned k = 0; k < 12; ++k) {
    session::Session s = groundSession();
    s.apply(noisyStroke(truth, 3.0, 3 * k + 1, 1000.0));
    one += rmsFrom(s.document().layers[0].curves[0].points, truth);
    s.apply(noisyStroke(truth, 3.0, 3 * k + 2, 2500.0, k % 2 == 0));
    s.apply(noisyStroke(truth, 3.0, 3 * k + 3, 4000.0));
    ASSERT_EQ(s.document().curveCount(), 1U);
    three += rmsFrom(s.document().layers[0].curves[0].points, truth);
  }
  EXPECT_LT(three, 0.85 * one) << "one stroke: " << one / 12 << ", three: " << three / 12;
}

// The arc moved by `by` (world).
std::vector<Vec3> moved(std::vector<Vec3> curve, const Vec3& by) {
  for (Vec3& p : curve) {
    p += by;
  }
  return curve;
}

TEST(Ink, AStrokeAfterTheInkDriedOrElsewhereStartsANewCurve) {
  session::Session s = groundSession();
  const std::vector<Vec3> truth = arc();
  s.apply(noisyStroke(truth, 1.0, 1, 1000.0));  // ends at ~1952 ms, dries at ~3452 ms
  // Long after, elsewhere: a new curve, and the first one is dry.
  s.apply(noisyStroke(moved(truth, 1.5 * kCamera.right()), 1.0, 2, 10000.0));
  ASSERT_EQ(s.document().curveCount(), 2U);
  const document::Curve& dried = s.document().layers[0].curves[0];
  EXPECT_EQ(dried.data.get<StrokeCurves>(kStrokeCurvesKey), nullptr);  // stroke curves gone
  EXPECT_NE(dried.data.get<WorldSpline>(kSplineKey), nullptr);         // the spline stays
  EXPECT_EQ(s.document().toolState.get<WetCurve>(kWetCurveKey)->curve, "c2");
  // In time, but far from the wet curve: a new curve.
  s.apply(noisyStroke(moved(truth, 1.5 * kCamera.trueUp()), 1.0, 3, 11200.0));
  EXPECT_EQ(s.document().curveCount(), 3U);
  // An untimed stroke comes long after: it dries what was wet and stays dry itself.
  s.apply(noisyStroke(moved(truth, -1.5 * kCamera.right()), 1.0, 4, std::nullopt));
  EXPECT_EQ(s.document().curveCount(), 4U);
  EXPECT_EQ(s.document().toolState.find(kWetCurveKey), nullptr);
  s.document().validate();
}

TEST(Ink, APartialStrokeRefinesPartAndAnExtendingOneGrowsTheCurve) {
  session::Session s = groundSession();
  s.apply(noisyStroke(arc(0.0, 0.7), 0.5, 1, 1000.0));
  s.apply(noisyStroke(arc(0.4, 1.0), 0.5, 2, 2400.0));  // overlaps, then goes on past the end
  ASSERT_EQ(s.document().curveCount(), 1U);
  const Polyline3& points = s.document().layers[0].curves[0].points;
  EXPECT_LE(farthestFrom(points, arc()), 0.01 * 2.4);
  EXPECT_LE(farthestFrom(arc(), points), 0.02 * 2.4);  // covers the whole arc now
}

TEST(Ink, DryingNowClearsTheWetState) {
  session::Session s = groundSession();
  s.apply(noisyStroke(arc(), 1.0, 1, 1000.0));
  const document::Edit dry = dryWetCurve(s.document());
  ASSERT_EQ(dry.replacements.size(), 1U);
  ASSERT_EQ(dry.stateChanges.size(), 1U);
  EXPECT_EQ(dry.stateChanges[0].value, nullptr);
  document::Document doc = s.document();
  document::applyEdit(doc, dry);
  doc.validate();
  EXPECT_EQ(doc.toolState.find(kWetCurveKey), nullptr);
  EXPECT_TRUE(dryWetCurve(doc).empty());
}

TEST(Ink, ReplayOfTimedStrokesIsDeterministic) {
  auto run = [] {
    session::Session s = groundSession();
    s.apply(noisyStroke(arc(), 2.0, 1, 1000.0));
    s.apply(noisyStroke(arc(), 2.0, 2, 2500.0, true));
    return s.document();
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace skein::tools::ink
