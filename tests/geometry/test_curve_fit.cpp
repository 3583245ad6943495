#include "skein/geometry/curve_fit.h"

#include "curve_test_util.h"

#include "skein/error.h"

#include <gtest/gtest.h>

namespace skein::geometry {
namespace {

using namespace testing;

constexpr double kSigma = 1.0;  // pixels of pen noise

// An arc of radius 200 px turning 2 radians: 400 px long, 500 samples.
Polyline2 trueArc(int n = 500) {
  return sampled(arc({300, 300}, 200, 0.2, 2.2), 0, 1, n);
}

// An S: 0.8 of a sine period (phase 0.1 to 0.9), 400 px wide and 120 px high, 500 samples;
// its only inflection is in the middle.
Polyline2 trueS(int n = 500) {
  return sampled(
      [](double u) {
        return Vec2(50 + 400 * u, 200 + 60 * std::sin(2 * std::numbers::pi * (0.1 + 0.8 * u)));
      },
      0, 1, n);
}

TEST(CurveFit, NoisyArcIsCloseToTheTrueArcWithFewControlPoints) {
  const Polyline2 truth = trueArc(4000);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const CurveFit<2> fit = fitCurve(noisy(trueArc(), kSigma, seed));
    fit.curve.validate();
    const Deviation d = deviation(fit.curve, truth);
    EXPECT_LE(d.rms, 1.5 * kSigma) << seed;
    EXPECT_LE(d.rms, 0.5 * kSigma) << seed;                 // noise is averaged out, not fitted
    EXPECT_LE(coverageGap(fit.curve, truth), 2.0) << seed;  // the whole arc, ends included
    EXPECT_LE(fit.controlPointCount, 12) << seed;
    EXPECT_TRUE(fit.corners.empty()) << seed;
    EXPECT_EQ(fit.controlPointCount, static_cast<int>(fit.curve.controlPoints.size()));
    EXPECT_GT(fit.rmsError, 0.5 * kSigma);  // against the noisy samples: about sigma
    EXPECT_LT(fit.rmsError, 2.0 * kSigma);
    EXPECT_NEAR(fit.noise, kSigma, 0.2 * kSigma) << seed;
    RecordProperty("arc_rms_to_truth_" + std::to_string(seed), std::to_string(d.rms));
  }
}

TEST(CurveFit, NoisyArcIsFair) {
  const double trueCurvature = 1.0 / 200.0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const CurveFit<2> fit = fitCurve(noisy(trueArc(), kSigma, seed));
    const std::vector<double> k = curvature(fit.curve, 400);
    EXPECT_EQ(signChanges(k), 0) << seed;  // no wiggle that was not drawn
    for (const double v : k) {
      EXPECT_GT(v, 0.0);
    }
    // The true arc's curvature is constant: the fit's varies in total by less than it.
    EXPECT_LE(totalVariation(k), trueCurvature) << seed;
    RecordProperty("arc_curvature_variation_" + std::to_string(seed),
                   std::to_string(totalVariation(k) / trueCurvature));
  }
}

TEST(CurveFit, NoisySCurveHasOneInflectionAndTheTrueCurvatureVariation) {
  const Polyline2 truth = trueS(4000);
  const double trueVariation = totalVariation(curvature(truth));
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const CurveFit<2> fit = fitCurve(noisy(trueS(), kSigma, seed));
    const Deviation d = deviation(fit.curve, truth);
    EXPECT_LE(d.rms, 1.5 * kSigma) << seed;
    EXPECT_LE(d.rms, 0.5 * kSigma) << seed;
    EXPECT_TRUE(fit.corners.empty()) << seed;
    EXPECT_LE(fit.controlPointCount, 16) << seed;
    const std::vector<double> k = curvature(fit.curve, 400);
    EXPECT_EQ(signChanges(k), 1) << seed;
    // The curvature's total variation is close to the true one (measured 0.81 to 1.11).
    EXPECT_NEAR(totalVariation(k), trueVariation, 0.25 * trueVariation) << seed;
    RecordProperty("s_curvature_variation_" + std::to_string(seed),
                   std::to_string(totalVariation(k) / trueVariation));
  }
}

TEST(CurveFit, VShapeHasExactlyOneCornerAtTheApex) {
  const Vec2 apex(250, 400);
  const std::vector<Vec2> corners = {{100, 100}, apex, {400, 100}};  // legs of 335 px, 53 deg
  const Polyline2 truth = legs(corners, 4000);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const CurveFit<2> fit = fitCurve(noisy(legs(corners, 400), kSigma, seed));
    ASSERT_EQ(fit.corners.size(), 1u) << seed;
    EXPECT_LE((fit.corners[0].point - apex).norm(), 3.0) << seed;
    EXPECT_LE((fit.curve.evaluate(fit.corners[0].parameter) - apex).norm(), 3.0) << seed;
    const Deviation d = deviation(fit.curve, truth);
    EXPECT_LE(d.rms, 1.5 * kSigma) << seed;
    EXPECT_LE(d.rms, 0.5 * kSigma) << seed;
    EXPECT_LE(fit.controlPointCount, 10) << seed;
    // C0 at the corner: the knot is triple, and the tangents either side differ.
    const auto& knots = fit.curve.knots;
    EXPECT_EQ(std::count(knots.begin(), knots.end(), fit.corners[0].parameter), 3);
    const Vec2 before = fit.curve.derivative(fit.corners[0].parameter - 1e-6).normalized();
    const Vec2 after = fit.curve.derivative(fit.corners[0].parameter).normalized();
    EXPECT_LT(before.dot(after), 0.0);
  }
}

TEST(CurveFit, LShapeAndZigzagCorners) {
  const Polyline2 l = noisy(legs({{100, 100}, {100, 400}, {400, 400}}, 300), kSigma, 7);
  const CurveFit<2> fit = fitCurve(l);
  ASSERT_EQ(fit.corners.size(), 1u);
  EXPECT_LE((fit.corners[0].point - Vec2(100, 400)).norm(), 3.0);
  const std::vector<Vec2> zig = {{0, 0}, {100, 150}, {200, 0}, {300, 150}};
  const CurveFit<2> z = fitCurve(noisy(legs(zig, 200), kSigma, 8));
  ASSERT_EQ(z.corners.size(), 2u);
  EXPECT_LE((z.corners[0].point - zig[1]).norm(), 3.0);
  EXPECT_LE((z.corners[1].point - zig[2]).norm(), 3.0);
  EXPECT_LE(deviation(z.curve, legs(zig, 2000)).rms, 0.5 * kSigma);
}

TEST(CurveFit, SmoothCurvesHaveNoCorners) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    EXPECT_TRUE(findCorners(noisy(trueS(), kSigma, seed)).empty()) << seed;
    EXPECT_TRUE(findCorners(noisy(trueArc(), kSigma, seed)).empty()) << seed;
    // A tight but smooth turn: radius 40 px.
    EXPECT_TRUE(findCorners(noisy(sampled(arc({0, 0}, 40, 0, 3), 0, 1, 200), kSigma, seed)).empty())
        << seed;
  }
}

TEST(CurveFit, CleanCurveIsFittedWithinTolerance) {
  CurveFitOptions options;
  options.tolerance = 0.1;
  options.smoothing = 1e-11;  // the fairness energy costs accuracy: less of it for clean input
  const CurveFit<2> fit = fitCurve(trueS(), options);
  EXPECT_LE(fit.maxError, 0.15);
  EXPECT_LE(deviation(fit.curve, trueS(4000)).max, 0.15);
  EXPECT_LE(fit.controlPointCount, options.maxControlPoints);
}

TEST(CurveFit, MaxControlPointsIsRespected) {
  CurveFitOptions options;
  options.tolerance = 0.01;
  options.maxControlPoints = 7;
  const CurveFit<2> fit = fitCurve(noisy(trueS(), kSigma, 3), options);
  EXPECT_LE(fit.controlPointCount, 7);
  fit.curve.validate();
}

TEST(CurveFit, Fits3DPolylines) {
  PolylineN<3> helix;
  PolylineN<3> truth;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int i = 0; i < 2000; ++i) {
    const double a = 4.0 * i / 1999;
    truth.push_back(Vec3(std::cos(a), std::sin(a), 0.2 * a));
    if (i % 4 == 0) {
      helix.push_back(truth.back() + Vec3(noise(rng), noise(rng), noise(rng)));
    }
  }
  CurveFitOptions options;
  options.tolerance = 0.005;
  options.errorWindow = 0.05;
  options.cornerWindow = 0.2;
  const CurveFit<3> fit = fitCurve(helix, options);
  EXPECT_TRUE(fit.corners.empty());
  EXPECT_LE(deviation(fit.curve, truth).rms, 0.01);
}

TEST(CurveFit, DegenerateInputs) {
  EXPECT_THROW(fitCurve(Polyline2{}), InputError);
  EXPECT_THROW(fitCurve(Polyline2{{1, 1}, {1, 1}, {1, 1}}), InputError);
  EXPECT_THROW(fitCurve(Polyline2{{1, 1}, {std::nan(""), 1}}), InputError);
  CurveFitOptions bad;
  bad.tolerance = 0;
  EXPECT_THROW(fitCurve(trueArc(), bad), InputError);
  bad = {};
  bad.maxControlPoints = 3;
  EXPECT_THROW(fitCurve(trueArc(), bad), InputError);
  // Two distinct points (and duplicates): a straight segment.
  const CurveFit<2> line = fitCurve(Polyline2{{0, 0}, {0, 0}, {10, 0}, {10, 0}});
  line.curve.validate();
  EXPECT_NEAR((line.curve.evaluate(line.curve.startParameter()) - Vec2(0, 0)).norm(), 0, 1e-6);
  EXPECT_NEAR((line.curve.evaluate(line.curve.endParameter()) - Vec2(10, 0)).norm(), 0, 1e-6);
  EXPECT_NEAR(line.curve.evaluate(3.0).y(), 0.0, 1e-9);
}

TEST(CurveFit, IsDeterministic) {
  const Polyline2 stroke = noisy(trueS(), kSigma, 11);
  EXPECT_TRUE(fitCurve(stroke).curve == fitCurve(stroke).curve);
}

}  // namespace
}  // namespace skein::geometry
