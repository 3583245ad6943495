// Two-view epipolar reconstruction against known curves projected into two cameras, the guide
// lines and the stroke surface's crossings with existing curves.

#include "methods3d_test_util.h"
#include "skein/error.h"
#include "skein/geometry/curve_fit.h"
#include "skein/view/two_view_reconstruction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace skein::view {
namespace {

using namespace testing;

struct Pair {
  std::string name;
  Curve3 curve;
  Camera first;
  Camera second;
};

std::vector<Pair> pairs() {
  return {
      {"helix/persp-persp", helixPiece(), perspectiveFrom({4.0, 1.5, 5.0}),
       perspectiveFrom({-1.5, 4.5, 4.0})},
      {"helix/ortho-persp", helixPiece(), orthographicFrom({0.5, 1.0, 6.0}),
       perspectiveFrom({5.0, 3.0, 1.0})},
      {"arc/persp-ortho", tiltedArc(), perspectiveFrom({-2.0, 2.0, 5.5}),
       orthographicFrom({5.0, -1.0, 2.0})},
      {"arc/ortho-ortho", tiltedArc(), orthographicFrom({1.0, 0.5, 6.0}),
       orthographicFrom({4.5, 3.5, -1.0})},
      {"s/persp-persp", sCurve(), perspectiveFrom({5.0, 1.0, 3.0}),
       perspectiveFrom({0.5, 2.0, 6.0})},
      {"s/ortho-ortho", sCurve(), orthographicFrom({5.0, 1.0, 3.0}),
       orthographicFrom({-1.0, 5.0, 4.0})},
  };
}

TEST(TwoViewReconstruction, CleanStrokesComeBackWithinHalfAPercent) {
  for (const Pair& p : pairs()) {
    SCOPED_TRACE(p.name);
    const auto a = strokeOf(p.first, p.curve, 190);
    const auto b = strokeOf(p.second, p.curve, 210);
    const TwoViewCurve r = reconstructTwoView(p.first, a, p.second, b);
    const double size = sizeOf(p.curve);
    EXPECT_GE(r.curve.size(), 180U)
        << "matched " << r.stats.matched << " interpolated " << r.stats.interpolated
        << " unmatched " << r.stats.unmatched << " dropped " << r.stats.dropped;
    EXPECT_LT(errorTo(r.curve, p.curve).max, 0.005 * size);
    EXPECT_LT((r.curve.front() - p.curve(0.0)).norm(), 0.02 * size);
    EXPECT_LT((r.curve.back() - p.curve(1.0)).norm(), 0.02 * size);
    // Every point lies on the second stroke surface: it projects onto its own sample.
    for (std::size_t k = 0; k < r.curve.size(); ++k) {
      const Vec2 px = p.second.project(r.curve[k]).head<2>();
      EXPECT_LT((px - b[static_cast<std::size_t>(r.sampleIndex[k])]).norm(), 1e-6);
    }
  }
}

TEST(TwoViewReconstruction, OnePixelNoiseStaysWithinOnePercent) {
  for (const Pair& p : pairs()) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(p.name + " seed " + std::to_string(seed));
      const auto a = geometry::fitCurve<2>(noisy(strokeOf(p.first, p.curve, 300), 1.0, seed)).curve;
      const auto b =
          geometry::fitCurve<2>(noisy(strokeOf(p.second, p.curve, 320), 1.0, seed + 20)).curve;
      const TwoViewCurve r = reconstructTwoView(p.first, a, p.second, b, {}, 300);
      const double size = sizeOf(p.curve);
      const Error3 e = errorTo(r.curve, p.curve);
      EXPECT_LT(e.rms, 0.01 * size) << "rms " << e.rms / size << " max " << e.max / size;
      EXPECT_LT(e.max, 0.07 * size) << "max " << e.max / size;
      EXPECT_GE(r.curve.size(), 250U);
    }
  }
}

TEST(TwoViewReconstruction, DifferentExtentsKeepTheCommonPart) {
  const Pair p = pairs()[0];
  // The first stroke covers u in [0.1, 1], the second [0, 0.7]: the curve covers [0.1, 0.7].
  const auto a = strokeOf(p.first, p.curve, 180, 0.1, 1.0);
  const auto b = strokeOf(p.second, p.curve, 160, 0.0, 0.7);
  const TwoViewCurve r = reconstructTwoView(p.first, a, p.second, b);
  const double size = sizeOf(p.curve);
  EXPECT_GT(r.stats.unmatched, 10);
  EXPECT_LT(errorTo(r.curve, p.curve).max, 0.005 * size);
  EXPECT_LT((r.curve.front() - p.curve(0.1)).norm(), 0.03 * size);
  EXPECT_LT((r.curve.back() - p.curve(0.7)).norm(), 0.03 * size);
}

TEST(TwoViewReconstruction, OppositeDrawingDirections) {
  const Pair p = pairs()[4];
  const auto a = strokeOf(p.first, p.curve, 200);
  auto b = strokeOf(p.second, p.curve, 200);
  std::reverse(b.begin(), b.end());
  const TwoViewCurve r = reconstructTwoView(p.first, a, p.second, b);
  EXPECT_LT(errorTo(r.curve, p.curve).max, 0.005 * sizeOf(p.curve));
  EXPECT_LT((r.curve.front() - p.curve(1.0)).norm(), 0.02 * sizeOf(p.curve));
}

TEST(TwoViewReconstruction, StrokesAlongTheEpipolarLinesAreGraceful) {
  // A straight curve through both eyes' epipolar plane: every sample is ill-conditioned.
  const Camera first = perspectiveFrom({4.0, 0.0, 4.0});
  const Camera second = perspectiveFrom({-4.0, 0.0, 4.0});
  // The plane y = 0 holds both eyes: a curve in it runs along the epipolar lines.
  const Curve3 flat = [](double u) { return Vec3(-0.5 + u, 0.0, 0.3 * std::sin(3.0 * u)); };
  EXPECT_THROW(
      reconstructTwoView(first, strokeOf(first, flat, 100), second, strokeOf(second, flat, 100)),
      InputError);
  // A curve that crosses the plane at a shallow angle midway: ill-conditioned there only.
  const Curve3 shallow = [](double u) {
    return Vec3(-0.6 + 1.2 * u, 0.6 * (u - 0.5) * (u - 0.5) * (u < 0.5 ? -1 : 1), 0.2);
  };
  const TwoViewCurve r = reconstructTwoView(first, strokeOf(first, shallow, 200), second,
                                            strokeOf(second, shallow, 200));
  EXPECT_GT(r.stats.interpolated + r.stats.dropped, 0);
  for (const Vec3& q : r.curve) {
    EXPECT_TRUE(allFinite(q));
  }
  EXPECT_LT(errorTo(r.curve, shallow).rms, 0.02 * sizeOf(shallow));
}

TEST(TwoViewReconstruction, DegenerateInputIsAnError) {
  const Pair p = pairs()[0];
  const auto a = strokeOf(p.first, p.curve, 100);
  const auto b = strokeOf(p.second, p.curve, 100);
  // The same camera twice: no baseline.
  try {
    reconstructTwoView(p.first, a, p.first, a);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("baseline"), std::string::npos) << e.what();
  }
  // Two orthographic views along one direction (opposite ways).
  const Camera front = orthographicFrom({0.0, 0.0, 5.0});
  const Camera back = orthographicFrom({0.0, 0.0, -5.0});
  EXPECT_THROW(
      reconstructTwoView(front, strokeOf(front, p.curve, 50), back, strokeOf(back, p.curve, 50)),
      InputError);
  EXPECT_THROW(reconstructTwoView(p.first, {a[0]}, p.second, b), InputError);
  auto bad = b;
  bad[3].y() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(reconstructTwoView(p.first, a, p.second, bad), InputError);
  Camera broken = p.second;
  broken.fovYDeg = 0.0;
  EXPECT_THROW(reconstructTwoView(p.first, a, broken, b), InputError);
}

TEST(TwoViewReconstruction, GuideLinesAreTheImagesOfTheEndRays) {
  for (const Pair& p : pairs()) {
    SCOPED_TRACE(p.name);
    const auto a = strokeOf(p.first, p.curve, 100);
    const std::array<ImageLine, 2> lines = epipolarGuideLines(p.first, a, p.second);
    for (std::size_t k = 0; k < 2; ++k) {
      const Vec3 end = p.curve(k == 0 ? 0.0 : 1.0);
      // The end point, and other points on its first-view ray, image onto the line.
      const Vec3 eyeSide = p.first.projection == Projection::Perspective
                               ? Vec3(p.first.eye)
                               : Vec3(end - 2.0 * p.first.forward());
      for (const double f : {0.0, 0.3, -0.4}) {
        const Vec3 q = end + f * (end - eyeSide);
        const Vec2 px = p.second.project(q).head<2>();
        const Vec3 l = lines[k].coefficients();
        EXPECT_LT(std::abs(l.x() * px.x() + l.y() * px.y() + l.z()), 1e-6);
      }
    }
  }
}

TEST(TwoViewReconstruction, StrokeSurfaceCrossingsFindTheCurvesThroughIt) {
  const Pair p = pairs()[0];
  const auto a = strokeOf(p.first, p.curve, 400);
  // Two existing curves built to pass through known points of the first curve, and one that
  // stays clear of its stroke surface.
  const Vec3 x1 = p.curve(0.3);
  const Vec3 x2 = p.curve(0.75);
  const std::vector<Polyline3> curves = {
      sample3([&](double u) { return Vec3(x1 + (u - 0.4) * Vec3(0.1, 1.0, -0.6)); }, 57),
      sample3([&](double u) { return Vec3(x2 + (u - 0.55) * Vec3(-0.8, 0.2, 0.9)); }, 33),
      sample3([](double u) { return Vec3(-3.0 + u, -2.0, 0.0); }, 20),
  };
  const auto hits = strokeSurfaceCrossings(p.first, a, curves);
  // Each hit is on its curve and images onto the stroke; the known points are among them (a
  // straight curve may cross the curved stroke surface again elsewhere); the far curve has none.
  bool found1 = false;
  bool found2 = false;
  for (const geometry::CurveCrossing& h : hits) {
    ASSERT_GE(h.curve, 0);
    ASSERT_LT(h.curve, 2);
    const Polyline3& c = curves[static_cast<std::size_t>(h.curve)];
    EXPECT_LT(distanceTo(h.point, c), 1e-9);
    double toStroke = std::numeric_limits<double>::infinity();
    const Vec2 px = p.first.project(h.point).head<2>();
    for (std::size_t i = 0; i + 1 < a.size(); ++i) {
      const Vec2 ab = a[i + 1] - a[i];
      const double f = std::clamp((px - a[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      toStroke = std::min(toStroke, (px - (a[i] + f * ab)).norm());
    }
    EXPECT_LT(toStroke, 1e-6);
    // Within the stroke's chord error (400 samples): well under a thousandth of the size.
    found1 = found1 || (h.curve == 0 && (h.point - x1).norm() < 1e-3 * sizeOf(p.curve));
    found2 = found2 || (h.curve == 1 && (h.point - x2).norm() < 1e-3 * sizeOf(p.curve));
  }
  EXPECT_TRUE(found1);
  EXPECT_TRUE(found2);
}

}  // namespace
}  // namespace skein::view
