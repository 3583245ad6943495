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

// A stroke along x, `length` px long, drawn as a cosine wave of `amplitude` px and `wavelength`
// px, one sample every `spacing` px of x. Its ends are crests or troughs when the length is a
// multiple of half the wavelength (so no inflection sits at an end).
Polyline2 wave(double length, double amplitude, double wavelength, double spacing = 2.0) {
  const int n = static_cast<int>(std::lround(length / spacing)) + 1;
  return sampled(
      [=](double u) {
        const double x = length * u;
        return Vec2(100 + x, 300 + amplitude * std::cos(2 * std::numbers::pi * x / wavelength));
      },
      0, 1, n);
}

// The curvature sign changes of such a wave: two per wavelength, where it crosses its axis.
int waveInflections(double length, double wavelength) {
  return static_cast<int>(std::lround(2.0 * length / wavelength));
}

struct WaveCase {
  double length;
  double amplitude;
  double wavelength;
};
const std::vector<WaveCase> kWaves = {{1000, 30, 250}, {1000, 30, 200}, {1000, 5, 200},
                                      {1000, 80, 400}, {400, 10, 100},  {400, 60, 200},
                                      {2000, 30, 500}, {300, 3, 100}};

TEST(CurveFit, CleanWavesAreFollowedWithinTolerance) {
  // Drawn waves are what the user meant: on clean input the fit follows them, whatever their
  // amplitude and wavelength, within the tolerance (0.5 px averaged over errorWindow; at a crest
  // up to 1.25 px, measured 0.3 to 1.1).
  for (const WaveCase& w : kWaves) {
    const std::string name = std::to_string(static_cast<int>(w.length)) + "/" +
                             std::to_string(static_cast<int>(w.amplitude)) + "/" +
                             std::to_string(static_cast<int>(w.wavelength));
    const Polyline2 truth = wave(w.length, w.amplitude, w.wavelength, 0.25);
    const CurveFit<2> fit = fitCurve(wave(w.length, w.amplitude, w.wavelength));
    fit.curve.validate();
    const Deviation d = deviation(fit.curve, truth, 4000);
    EXPECT_LE(d.max, 1.25) << name;
    EXPECT_LE(d.rms, 0.5) << name;
    EXPECT_LE(coverageGap(fit.curve, truth), 1.25) << name;
    EXPECT_TRUE(fit.corners.empty()) << name;
    EXPECT_LE(fit.noise, 0.05) << name;
    EXPECT_EQ(signChanges(curvature(fit.curve, 4000)), waveInflections(w.length, w.wavelength))
        << name;
    RecordProperty("clean_wave_" + name, std::to_string(d.max) + " px max, " +
                                             std::to_string(fit.controlPointCount) + " cps");
  }
}

TEST(CurveFit, NoisyWavesStayFairAndCloseToTheTruth) {
  // With sigma = 1 px noise the fit neither drops the drawn waves nor adds wiggles: its
  // curvature changes sign where the true wave's does and nowhere else.
  for (const WaveCase& w : kWaves) {
    if (w.amplitude < 10) {
      continue;  // a few pixels of wave under 1 px of noise: covered below
    }
    const Polyline2 truth = wave(w.length, w.amplitude, w.wavelength, 0.25);
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const std::string name = std::to_string(static_cast<int>(w.length)) + "/" +
                               std::to_string(static_cast<int>(w.amplitude)) + "/" +
                               std::to_string(static_cast<int>(w.wavelength)) + "#" +
                               std::to_string(seed);
      const CurveFit<2> fit =
          fitCurve(noisy(wave(w.length, w.amplitude, w.wavelength), kSigma, seed));
      const Deviation d = deviation(fit.curve, truth, 4000);
      // The noise is averaged out, not fitted: sub-pixel RMS to the truth (measured 0.38 to
      // 0.80; the largest where crests of radius 17 px meet 1 px of noise).
      EXPECT_LE(d.rms, 0.85 * kSigma) << name;
      EXPECT_LE(d.max, 4.0 * kSigma) << name;
      EXPECT_NEAR(fit.noise, kSigma, 0.25 * kSigma) << name;
      EXPECT_TRUE(fit.corners.empty()) << name;
      // Curvature lobes weaker than a tenth of the wave's (a bend of under a fifth of a pixel
      // over the 30 px around an inflection) are not counted.
      const double peak = w.amplitude * std::pow(2 * std::numbers::pi / w.wavelength, 2);
      EXPECT_EQ(lobeSignChanges(curvature(fit.curve, 4000), 0.1 * peak),
                waveInflections(w.length, w.wavelength))
          << name;
      RecordProperty("noisy_wave_" + name, std::to_string(d.rms) + " px rms, " +
                                               std::to_string(d.max) + " px max, " +
                                               std::to_string(fit.controlPointCount) + " cps");
    }
  }
}

TEST(CurveFit, NoisyStraightStrokeHasNoWiggle) {
  // Noise alone is not a wave: a noisy straight stroke stays (nearly) straight.
  const Polyline2 truth = wave(1000, 0, 100, 0.5);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const CurveFit<2> fit = fitCurve(noisy(wave(1000, 0, 100), kSigma, seed));
    EXPECT_LE(deviation(fit.curve, truth, 2000).max, 1.0 * kSigma) << seed;
    EXPECT_LE(fit.controlPointCount, 6) << seed;
  }
}

TEST(CurveFit, CleanTightBendsAndSCurvesAreFollowed) {
  // A hairpin (radius 25 px, 180 degrees, between two straight legs) and the S, clean: within
  // tolerance with the default options, and no corner at the smooth bend.
  Polyline2 hairpin;
  Polyline2 hairpinTruth;
  const auto hairpinAt = [](double s) {  // arc length s in [0, 400 + 25 pi]
    const double r = 25;
    const double bend = std::numbers::pi * r;
    if (s < 200) {
      return Vec2(300 - 200 + s, 300 - r);
    }
    if (s < 200 + bend) {
      const double a = -0.5 * std::numbers::pi + (s - 200) / r;
      return Vec2(300 + r * std::cos(a), 300 + r * std::sin(a));
    }
    return Vec2(300 - (s - 200 - bend), 300 + r);
  };
  const double total = 400 + 25 * std::numbers::pi;
  for (double s = 0; s <= total; s += 1.5) {
    hairpin.push_back(hairpinAt(s));
  }
  for (double s = 0; s <= total; s += 0.2) {
    hairpinTruth.push_back(hairpinAt(s));
  }
  const CurveFit<2> bend = fitCurve(hairpin);
  EXPECT_TRUE(bend.corners.empty());
  EXPECT_LE(deviation(bend.curve, hairpinTruth, 4000).max, 1.0);
  EXPECT_LE(coverageGap(bend.curve, hairpinTruth), 1.0);
  EXPECT_EQ(lobeSignChanges(curvature(bend.curve, 4000), 0.1 / 25), 0);  // straight legs: ~0

  const CurveFit<2> s = fitCurve(trueS());
  EXPECT_LE(deviation(s.curve, trueS(4000)).max, 0.75);
  EXPECT_EQ(signChanges(curvature(s.curve, 4000)), 1);
}

TEST(CurveFit, CleanCornersAreKeptAndTheLegsFollowed) {
  const std::vector<Vec2> zig = {{0, 0}, {100, 150}, {200, 0}, {300, 150}};
  const CurveFit<2> z = fitCurve(legs(zig, 150));
  ASSERT_EQ(z.corners.size(), 2U);
  EXPECT_LE((z.curve.evaluate(z.corners[0].parameter) - zig[1]).norm(), 1.0);
  EXPECT_LE((z.curve.evaluate(z.corners[1].parameter) - zig[2]).norm(), 1.0);
  EXPECT_LE(deviation(z.curve, legs(zig, 2000), 4000).max, 1.0);
}

TEST(CurveFit, IsTranslationInvariant) {
  // The same stroke far from the origin gives the same curve moved (pixels of a large canvas, or
  // a world polyline far out): nothing in the fit pulls towards the coordinate origin.
  for (const Polyline2& stroke : {noisy(trueS(), kSigma, 4), Polyline2{{0, 0}, {400, 30}}}) {
    const Vec2 shift(30000.0, -20000.0);
    Polyline2 moved = stroke;
    for (Vec2& p : moved) {
      p += shift;
    }
    const CurveFit<2> a = fitCurve(stroke);
    const CurveFit<2> b = fitCurve(moved);
    ASSERT_EQ(a.controlPointCount, b.controlPointCount);
    for (int i = 0; i <= 100; ++i) {
      const double t = a.curve.endParameter() * i / 100;
      EXPECT_LE((b.curve.evaluate(t) - shift - a.curve.evaluate(t)).norm(), 1e-6);
    }
  }
}

TEST(CurveFit, IsScaleInvariant) {
  // The same stroke 10 times larger, with every length option 10 times larger, gives the same
  // curve 10 times larger: the fairness energy is on the normalised length and the noise
  // allowance scales with the noise.
  for (const Polyline2& stroke : {noisy(trueS(), kSigma, 4), wave(400, 30, 100)}) {
    Polyline2 big = stroke;
    for (Vec2& p : big) {
      p *= 10.0;
    }
    CurveFitOptions options;
    CurveFitOptions scaled;
    scaled.tolerance *= 10;
    scaled.errorWindow *= 10;
    scaled.cornerWindow *= 10;
    const CurveFit<2> a = fitCurve(stroke, options);
    const CurveFit<2> b = fitCurve(big, scaled);
    ASSERT_EQ(a.controlPointCount, b.controlPointCount);
    EXPECT_NEAR(b.noise, 10 * a.noise, 1e-6 * (1 + a.noise));
    for (int i = 0; i <= 100; ++i) {
      const double t = a.curve.endParameter() * i / 100;
      EXPECT_LE((b.curve.evaluate(10 * t) - 10 * a.curve.evaluate(t)).norm(), 1e-6 * 4000);
    }
  }
}

TEST(CurveFit, SparseSamplesAreTheShape) {
  // Few samples far apart cannot tell noise from shape: the curve passes through them.
  const Polyline2 four = {{100, 200}, {104, 203}, {180, 260}, {300, 330}};
  const CurveFit<2> fit = fitCurve(four);
  const Polyline2 dense = fit.curve.sample(4000);
  for (const Vec2& p : four) {
    EXPECT_LE(distanceTo(p, dense), 0.5);
  }
  EXPECT_EQ(fit.noise, 0.0);
  // A clean wave sampled every 25 px (a quarter of its wavelength) is followed too.
  const CurveFit<2> w = fitCurve(wave(400, 20, 100, 12.5));
  EXPECT_LE(deviation(w.curve, wave(400, 20, 100, 0.25), 4000).max, 1.5);
}

TEST(CurveFit, ScribblesStayNearTheirSamples) {
  // Twenty random points (a scribble, every turn a corner): the curve may not swing far outside
  // them (a fit that did would leave the sketch plane's visible part).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(50, 600);
  std::uniform_real_distribution<double> y(200, 470);
  for (int k = 0; k < 6; ++k) {
    Polyline2 scribble;
    for (int i = 0; i < 20; ++i) {
      const double px = x(rng);
      scribble.emplace_back(px, y(rng));
    }
    const CurveFit<2> fit = fitCurve(scribble);
    fit.curve.validate();
    for (const Vec2& p : fit.curve.sample(2000)) {
      EXPECT_GE(p.x(), 50 - 60.0) << k;
      EXPECT_LE(p.x(), 600 + 60.0) << k;
      EXPECT_GE(p.y(), 200 - 60.0) << k;
      EXPECT_LE(p.y(), 470 + 60.0) << k;
    }
  }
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
  // Short strokes of a few samples (a quick dab of the pen) stay on their chord: no loop.
  for (const Polyline2& dab : {Polyline2{{5, 5}, {8, 5}}, Polyline2{{5, 5}, {5.5, 5.2}},
                               Polyline2{{100, 300}, {500, 320}}, Polyline2{{10, 300}, {300, 310}},
                               Polyline2{{5, 5}, {6, 5}, {7, 5.5}}, Polyline2{{0, 0}, {3, 1}}}) {
    const CurveFit<2> fit = fitCurve(dab);
    fit.curve.validate();
    double chord = 0.0;
    for (std::size_t i = 1; i < dab.size(); ++i) {
      chord += (dab[i] - dab[i - 1]).norm();
    }
    const Polyline2 samples = fit.curve.sample(200);
    double length = 0.0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      length += (samples[i] - samples[i - 1]).norm();
    }
    EXPECT_LE(length, 1.05 * chord) << dab.size() << " samples, chord " << chord;
    // Two samples: the segment between them, wherever it is (far from the origin too).
    if (dab.size() == 2) {
      const Vec2 d = (dab[1] - dab[0]).normalized();
      for (const Vec2& p : samples) {
        EXPECT_LT(std::abs((p - dab[0]).x() * d.y() - (p - dab[0]).y() * d.x()), 1e-6);
      }
    }
    EXPECT_LE(fit.maxError, 0.5);
  }
}

TEST(CurveFit, IsDeterministic) {
  const Polyline2 stroke = noisy(trueS(), kSigma, 11);
  EXPECT_TRUE(fitCurve(stroke).curve == fitCurve(stroke).curve);
}

}  // namespace
}  // namespace skein::geometry
