#include "skein/geometry/stroke_average.h"

#include "curve_test_util.h"

#include "skein/error.h"

#include <gtest/gtest.h>

namespace skein::geometry {
namespace {

using namespace testing;

// The true curve: an arc of radius 200 px turning 2 radians (400 px long).
const auto kTrue = arc({300, 300}, 200, 0.2, 2.2);

// A hand-drawn stroke of the true curve over u in [u0, u1]: a slow wobble along the normal
// (amplitude about `wobble` px, one or two half waves), plus sigma = 1 px noise on each sample.
struct DrawnStroke {
  Polyline2 samples;  // as drawn (reversed when asked)
  Polyline2 smooth;   // the wobbled curve without noise, in the true curve's direction
};
DrawnStroke drawStroke(unsigned seed, double u0, double u1, bool reversed, double wobble = 2.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> amplitude(0.0, wobble);
  std::uniform_real_distribution<double> phase(0.0, std::numbers::pi);
  const double a = amplitude(rng);
  const double p = phase(rng);
  const int halfWaves = 1 + static_cast<int>(seed % 2);
  const int n = std::max(20, static_cast<int>(500 * (u1 - u0)));
  DrawnStroke out;
  out.smooth = sampled(
      [&](double u) {
        const Vec2 centre(300, 300);
        const Vec2 onArc = kTrue(u);
        const Vec2 normal = (onArc - centre).normalized();
        return Vec2(onArc + a * std::sin(halfWaves * std::numbers::pi * u + p) * normal);
      },
      u0, u1, n);
  out.samples = noisy(out.smooth, 1.0, seed + 1000);
  if (reversed) {
    std::reverse(out.samples.begin(), out.samples.end());
  }
  return out;
}

TEST(StrokeAverage, EqualWeightsGiveTheMeanOfTheStrokes) {
  StrokeAverageOptions options;
  options.decay = 1.0;
  std::vector<Polyline2> strokes;
  Polyline2 mean(500, Vec2::Zero());
  const int n = 6;
  for (int i = 0; i < n; ++i) {
    const DrawnStroke s = drawStroke(10 + i, 0, 1, i % 2 == 1);
    strokes.push_back(s.samples);
    for (std::size_t j = 0; j < mean.size(); ++j) {
      mean[j] += s.smooth[j] / n;
    }
  }
  const StrokeEstimate<2> e = averageStrokes(strokes, options);
  e.curve.validate();
  EXPECT_EQ(e.strokeCount, n);
  const Deviation d = deviation(e.curve, mean);
  EXPECT_LE(d.rms, 0.3);
  EXPECT_LE(d.max, 3.0);  // at the very ends, set by a few noisy samples of each stroke
  // Away from the ends (10 px), within a pixel.
  const Polyline2 interior(mean.begin() + 12, mean.end() - 12);
  const skein::testing::PolylineDistance<2> toCurve(e.curve.sample(2000));
  double worst = 0;
  for (const Vec2& p : interior) {
    worst = std::max(worst, toCurve.to(p));
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_LE(coverageGap(e.curve, mean), 1.5);
  for (const double w : e.weights) {
    EXPECT_NEAR(w, n, 1e-9);
  }
}

TEST(StrokeAverage, ConvergesToTheTrueCurveAsStrokesAreAdded) {
  StrokeAverageOptions options;
  options.decay = 1.0;
  const Polyline2 truth = sampled(kTrue, 0, 1, 4000);
  std::vector<Polyline2> strokes;
  std::vector<double> rms;
  for (int i = 0; i < 16; ++i) {
    // Every third stroke covers only the middle, every other one is drawn back to front.
    const bool partial = i % 3 == 2;
    strokes.push_back(
        drawStroke(100 + i, partial ? 0.15 : 0, partial ? 0.85 : 1, i % 2 == 1).samples);
    if (i == 0 || i == 3 || i == 15) {
      const StrokeEstimate<2> e = averageStrokes(strokes, options);
      rms.push_back(deviation(e.curve, truth).rms);
      EXPECT_LE(coverageGap(e.curve, truth), 3.0) << i;
    }
  }
  EXPECT_LT(rms[1], rms[0]);
  EXPECT_LT(rms[2], rms[1]);
  EXPECT_LT(rms[2], 0.5 * rms[0]);
  EXPECT_LT(rms[2], 0.6);
}

TEST(StrokeAverage, OlderStrokesLoseWeight) {
  // Two noiseless arcs of radii 203 and 197 about the same centre: with decay 0.5 the estimate
  // lies at (0.5 * 203 + 1 * 197) / 1.5 = 199 px; a third at 203 moves it to
  // (0.25 * 203 + 0.5 * 197 + 203) / 1.75 px.
  const auto ring = [](double r) { return sampled(arc({300, 300}, r, 0.2, 2.2), 0, 1, 500); };
  const StrokeAverageOptions options;  // decay 0.5
  EXPECT_EQ(options.decay, 0.5);
  const auto radiusAtMiddle = [](const StrokeEstimate<2>& e) {
    const BSpline2& c = e.curve;
    return (c.evaluate(0.5 * (c.startParameter() + c.endParameter())) - Vec2(300, 300)).norm();
  };
  const StrokeEstimate<2> two = averageStrokes<2>({ring(203), ring(197)}, options);
  EXPECT_NEAR(radiusAtMiddle(two), 199.0, 0.1);
  const StrokeEstimate<2> three = refineEstimate(two, ring(203), options);
  EXPECT_NEAR(radiusAtMiddle(three), (0.25 * 203 + 0.5 * 197 + 203) / 1.75, 0.1);
  EXPECT_NEAR(three.weights[three.weights.size() / 2], 1.75, 1e-9);
}

TEST(StrokeAverage, AlignsAPartialStrokeDrawnBackToFront) {
  const CurveFit<2> whole = fitCurve(drawStroke(1, 0, 1, false, 0).samples);
  const CurveFit<2> part = fitCurve(drawStroke(2, 0.25, 0.75, true, 0).samples);
  const StrokeAlignment al = alignStroke(whole.curve, part.curve);
  EXPECT_TRUE(al.reversed);
  EXPECT_NEAR(al.estimateLength, 400, 3);
  EXPECT_NEAR(al.estimateStart, 100, 3);
  EXPECT_NEAR(al.estimateEnd, 300, 3);
  EXPECT_EQ(al.strokeStart, 0.0);
  EXPECT_EQ(al.strokeEnd, al.strokeLength);
  EXPECT_FALSE(al.extendsStart);
  EXPECT_FALSE(al.extendsEnd);
  EXPECT_LT(al.meanDistance, 1.0);
  const StrokeAlignment forward = alignStroke(part.curve, whole.curve);
  EXPECT_TRUE(forward.reversed);
  EXPECT_TRUE(forward.extendsStart);
  EXPECT_TRUE(forward.extendsEnd);
}

TEST(StrokeAverage, AStrokeExtendsTheEstimatePastAnEnd) {
  const Polyline2 truth = sampled(kTrue, 0, 1, 4000);
  for (const bool reversed : {false, true}) {
    const Polyline2 first = drawStroke(3, 0, 0.6, false, 0).samples;
    const Polyline2 second = drawStroke(4, 0.4, 1, reversed, 0).samples;
    const StrokeEstimate<2> one = startEstimate(first);
    const StrokeAlignment al = alignStroke(one.curve, fitCurve(second).curve);
    EXPECT_EQ(al.reversed, reversed);
    EXPECT_TRUE(al.extendsEnd);
    EXPECT_FALSE(al.extendsStart);
    const StrokeEstimate<2> e = refineEstimate(one, second);
    EXPECT_LE(coverageGap(e.curve, truth), 2.0) << reversed;
    const Deviation d = deviation(e.curve, truth);
    EXPECT_LE(d.rms, 0.5) << reversed;
    EXPECT_LE(d.max, 2.0) << reversed;
    // The estimate keeps the first stroke's direction.
    EXPECT_LT((e.curve.evaluate(e.curve.startParameter()) - kTrue(0)).norm(), 3.0);
    EXPECT_LT((e.curve.evaluate(e.curve.endParameter()) - kTrue(1)).norm(), 3.0);
    // Past the first stroke's end, the second alone counts.
    EXPECT_NEAR(e.weights.back(), 1.0, 1e-9);
    EXPECT_NEAR(e.weights.front(), 0.5, 1e-9);
  }
}

TEST(StrokeAverage, AReversedStrokeGivesTheSameResult) {
  const Polyline2 first = drawStroke(20, 0, 1, false).samples;
  Polyline2 second = drawStroke(21, 0.1, 0.9, false).samples;
  const StrokeEstimate<2> forward = averageStrokes<2>({first, second});
  std::reverse(second.begin(), second.end());
  const StrokeEstimate<2> backward = averageStrokes<2>({first, second});
  // A stroke's own fit depends a little on its direction (where the chord-length anchors and
  // the new knots fall): the two estimates agree within a quarter pixel.
  EXPECT_LE(deviation(forward.curve, backward.curve.sample(4000)).max, 0.25);
  EXPECT_LE(deviation(backward.curve, forward.curve.sample(4000)).max, 0.25);
}

TEST(StrokeAverage, RefusesAStrokeThatDoesNotOverlap) {
  const StrokeEstimate<2> e = startEstimate(drawStroke(5, 0, 0.4, false, 0).samples);
  const Polyline2 far = sampled(arc({300, 300}, 200, 3.5, 4.5), 0, 1, 100);
  EXPECT_THROW(refineEstimate(e, far), InputError);
  EXPECT_THROW(averageStrokes<2>({}), InputError);
  StrokeAverageOptions bad;
  bad.decay = 0;
  EXPECT_THROW(startEstimate(far, bad), InputError);
}

TEST(StrokeAverage, IsDeterministic) {
  std::vector<Polyline2> strokes;
  for (int i = 0; i < 4; ++i) {
    strokes.push_back(drawStroke(30 + i, i == 2 ? 0.2 : 0, 1, i == 1).samples);
  }
  const StrokeEstimate<2> a = averageStrokes(strokes);
  const StrokeEstimate<2> b = averageStrokes(strokes);
  EXPECT_TRUE(a.curve == b.curve);
  EXPECT_EQ(a.weights, b.weights);
}

TEST(StrokeAverage, RefiningWithTheStrokesFitIsRefiningWithItsSamples) {
  // A caller that has fitted the stroke already (the ink service) passes that fit: the same
  // estimate bit for bit, and the same refusal of a stroke elsewhere.
  const StrokeEstimate<2> e = startEstimate(drawStroke(40, 0, 0.8, false).samples);
  for (const bool reversed : {false, true}) {
    const Polyline2 stroke = drawStroke(41, 0.3, 1, reversed).samples;
    const StrokeEstimate<2> fromSamples = refineEstimate(e, stroke);
    const StrokeEstimate<2> fromFit =
        refineEstimateWithCurve(e, fitCurve(stroke, StrokeAverageOptions{}.fit).curve);
    EXPECT_TRUE(fromSamples.curve == fromFit.curve);
    EXPECT_EQ(fromSamples.weights, fromFit.weights);
    EXPECT_EQ(fromFit.strokeCount, 2);
    // And it is a refinement: it runs on past the first stroke's end, near the true curve.
    const Polyline2 truth = sampled(kTrue, 0, 1, 4000);
    EXPECT_LE(coverageGap(fromFit.curve, truth), 3.0) << reversed;
    EXPECT_LE(deviation(fromFit.curve, truth).max, 4.0) << reversed;
  }
  const Polyline2 far = sampled(arc({300, 300}, 200, 3.5, 4.5), 0, 1, 100);
  EXPECT_THROW(refineEstimateWithCurve(e, fitCurve(far, StrokeAverageOptions{}.fit).curve),
               InputError);
}

}  // namespace
}  // namespace skein::geometry
