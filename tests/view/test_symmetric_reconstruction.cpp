// Single-view symmetric epipolar reconstruction against known curves and their mirrors
// (plane x = 0) projected into one camera.

#include "methods3d_test_util.h"
#include "skein/error.h"
#include "skein/geometry/curve_fit.h"
#include "skein/view/symmetric_reconstruction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace skein::view {
namespace {

using namespace testing;

struct Case {
  std::string name;
  Curve3 curve;
  Camera camera;
};

std::vector<Case> cases() {
  return {
      {"helix/perspective", helixPiece(), perspectiveFrom({3.5, 2.0, 5.0})},
      {"helix/orthographic", helixPiece(), orthographicFrom({3.5, 2.0, 5.0})},
      {"arc/perspective", tiltedArc(), perspectiveFrom({-2.5, 1.5, 5.5})},
      {"arc/orthographic", tiltedArc(), orthographicFrom({2.0, -1.5, 5.0})},
      {"s/perspective", sCurve(), perspectiveFrom({4.0, 1.0, 4.0})},
      {"s/orthographic", sCurve(), orthographicFrom({3.5, 1.0, 4.0})},
  };
}

TEST(SymmetricReconstruction, CleanStrokesComeBackWithinHalfAPercent) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    // Different sample counts: the strokes are not sampled alike.
    const auto first = strokeOf(c.camera, c.curve, 200);
    const auto second = strokeOf(c.camera, mirroredX(c.curve), 173);
    const SymmetricCurves r = reconstructSymmetric(c.camera, first, second);
    const double size = sizeOf(c.curve);
    ASSERT_EQ(r.curve.size(), r.mirror.size());
    EXPECT_GE(r.curve.size(), 150U)
        << "matched " << r.stats.matched << " interpolated " << r.stats.interpolated
        << " unmatched " << r.stats.unmatched << " dropped " << r.stats.dropped;
    const Error3 e = errorTo(r.curve, c.curve);
    const Error3 m = errorTo(r.mirror, mirroredX(c.curve));
    EXPECT_LT(e.max, 0.005 * size) << "max " << e.max / size;
    EXPECT_LT(m.max, 0.005 * size);
    // The ends are reached: the first and last kept points are near the curve's ends.
    EXPECT_LT((r.curve.front() - c.curve(0.0)).norm(), 0.02 * size);
    EXPECT_LT((r.curve.back() - c.curve(1.0)).norm(), 0.02 * size);
  }
}

TEST(SymmetricReconstruction, OnePixelNoiseStaysWithinOnePercent) {
  // Noisy pen samples are fitted first (as the ink engine does), then reconstructed.
  for (const Case& c : cases()) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(c.name + " seed " + std::to_string(seed));
      const auto first =
          geometry::fitCurve<2>(noisy(strokeOf(c.camera, c.curve, 300), 1.0, seed)).curve;
      const auto second =
          geometry::fitCurve<2>(noisy(strokeOf(c.camera, mirroredX(c.curve), 280), 1.0, seed + 10))
              .curve;
      const SymmetricCurves r =
          reconstructSymmetric(c.camera, first, second, defaultSymmetryPlane(), {}, 300);
      const double size = sizeOf(c.curve);
      const Error3 e = errorTo(r.curve, c.curve);
      EXPECT_LT(e.rms, 0.01 * size) << "rms " << e.rms / size << " max " << e.max / size;
      // The largest errors sit at the fitted ends and in ill-conditioned runs.
      EXPECT_LT(e.max, 0.07 * size) << "max " << e.max / size;
      EXPECT_GE(r.curve.size(), 250U);
    }
  }
}

TEST(SymmetricReconstruction, DifferentExtentsKeepTheCommonPart) {
  const Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  const Curve3 curve = helixPiece();
  // The first stroke covers u in [0, 0.8], the second [0.25, 1]: the pair covers [0.25, 0.8].
  const auto first = strokeOf(camera, curve, 200, 0.0, 0.8);
  const auto second = strokeOf(camera, mirroredX(curve), 150, 0.25, 1.0);
  const SymmetricCurves r = reconstructSymmetric(camera, first, second);
  const double size = sizeOf(curve);
  EXPECT_GT(r.stats.unmatched, 30);
  EXPECT_LT(errorTo(r.curve, curve).max, 0.005 * size);
  EXPECT_LT((r.curve.front() - curve(0.25)).norm(), 0.03 * size);
  EXPECT_LT((r.curve.back() - curve(0.8)).norm(), 0.03 * size);
  ASSERT_EQ(r.fates.size(), first.size());
  EXPECT_EQ(r.fates.front(), SampleFate::Unmatched);
}

TEST(SymmetricReconstruction, SecondStrokeDrawnBackwardsAndOffCentrePlane) {
  const Camera camera = perspectiveFrom({-3.0, 2.0, 5.0});
  // The plane x = 0.3 with a tilted normal.
  const geometry::Plane plane =
      geometry::Plane::fromPointNormal({0.3, 0.0, 0.0}, Vec3(1.0, 0.2, -0.1));
  const Curve3 curve = sCurve();
  const Curve3 mirror = [&](double u) { return mirrorPoint(plane, curve(u)); };
  const auto first = strokeOf(camera, curve, 200);
  auto second = strokeOf(camera, mirror, 190);
  std::reverse(second.begin(), second.end());
  const SymmetricCurves r = reconstructSymmetric(camera, first, second, plane);
  const double size = sizeOf(curve);
  EXPECT_LT(errorTo(r.curve, curve).max, 0.005 * size);
  EXPECT_LT(errorTo(r.mirror, mirror).max, 0.005 * size);
}

TEST(SymmetricReconstruction, FittedSplinesAreSampled) {
  const Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  const Curve3 curve = helixPiece();
  const auto first = strokeOf(camera, curve, 60);
  const auto second = strokeOf(camera, mirroredX(curve), 60);
  // Degree-1 splines through the samples: the same polylines.
  const auto spline = [](const geometry::Polyline2& p) {
    return geometry::clampedUniformBSpline<2>(1, p);
  };
  const SymmetricCurves r =
      reconstructSymmetric(camera, spline(first), spline(second), defaultSymmetryPlane(), {}, 400);
  EXPECT_LT(errorTo(r.curve, curve).max, 0.01 * sizeOf(curve));
}

TEST(SymmetricReconstruction, PartsAlongTheRecedingLinesAreInterpolatedOrDropped) {
  // A curve whose middle runs along the plane normal (x): its stroke follows the receding lines.
  const Curve3 curve = [](double u) {
    if (u < 0.3) {
      return Vec3(0.4, -0.5 + u, 0.1);  // along y
    }
    if (u < 0.7) {
      return Vec3(0.4 + 2.0 * (u - 0.3), -0.2, 0.1);  // along x, the normal
    }
    return Vec3(1.2, -0.2 + (u - 0.7), 0.1 + 0.5 * (u - 0.7));
  };
  const Camera camera = perspectiveFrom({3.0, 2.0, 5.0});
  const auto first = strokeOf(camera, curve, 300);
  const auto second = strokeOf(camera, mirroredX(curve), 300);
  const SymmetricCurves r = reconstructSymmetric(camera, first, second);
  EXPECT_GT(r.stats.interpolated + r.stats.dropped, 0);
  // The well-conditioned parts come back; the interpolated middle stays on the first stroke's
  // surface and between its ends.
  for (std::size_t k = 0; k < r.curve.size(); ++k) {
    EXPECT_TRUE(allFinite(r.curve[k]));
    const Vec3 px = camera.project(r.curve[k]);
    EXPECT_LT((px.head<2>() - first[static_cast<std::size_t>(r.sampleIndex[k])]).norm(), 1.0);
  }
  for (std::size_t k = 0; k < r.curve.size(); ++k) {
    if (r.fates[static_cast<std::size_t>(r.sampleIndex[k])] == SampleFate::Matched) {
      // Within 1 %: the tangent window straddles the curve's corners.
      EXPECT_LT(errorTo({r.curve[k]}, curve).max, 0.01 * sizeOf(curve)) << "sample " << k;
    }
  }
}

TEST(SymmetricReconstruction, StrokesAlongOneRecedingLineAreAnError) {
  // A straight curve along the normal: both strokes lie on one receding line.
  const Curve3 curve = [](double u) { return Vec3(0.3 + u, 0.2, 0.1); };
  const Camera camera = perspectiveFrom({3.0, 2.0, 5.0});
  EXPECT_THROW(reconstructSymmetric(camera, strokeOf(camera, curve, 100),
                                    strokeOf(camera, mirroredX(curve), 100)),
               InputError);
}

TEST(SymmetricReconstruction, DegenerateInputIsAnError) {
  const Camera camera = perspectiveFrom({3.5, 2.0, 5.0});
  const auto first = strokeOf(camera, helixPiece(), 100);
  const auto second = strokeOf(camera, mirroredX(helixPiece()), 100);
  // One-point and non-finite strokes.
  EXPECT_THROW(reconstructSymmetric(camera, {first[0]}, second), InputError);
  auto bad = first;
  bad[5].x() = std::nan("");
  try {
    reconstructSymmetric(camera, bad, second);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 5"), std::string::npos) << e.what();
  }
  // The eye in the plane of symmetry.
  const Camera inPlane = perspectiveFrom({0.0, 2.0, 5.0});
  EXPECT_THROW(reconstructSymmetric(inPlane, strokeOf(inPlane, helixPiece(), 100),
                                    strokeOf(inPlane, mirroredX(helixPiece()), 100)),
               InputError);
  // Orthographic along the normal, and parallel to the plane.
  const Camera alongNormal = orthographicFrom({5.0, 0.0, 0.0});
  EXPECT_THROW(reconstructSymmetric(alongNormal, first, second), InputError);
  const Camera parallel = orthographicFrom({0.0, 1.0, 5.0});
  EXPECT_THROW(reconstructSymmetric(parallel, first, second), InputError);
  // Strokes with no common extent.
  EXPECT_THROW(reconstructSymmetric(camera, strokeOf(camera, helixPiece(), 100, 0.0, 0.3),
                                    strokeOf(camera, mirroredX(helixPiece()), 100, 0.6, 1.0)),
               InputError);
  // A zero plane normal.
  EXPECT_THROW(
      reconstructSymmetric(camera, first, second, geometry::Plane{Vec3::Zero(), Vec3::Zero()}),
      InputError);
}

TEST(SymmetricReconstruction, RecedingLinesPassThroughTheEndsTowardsTheMirrorImages) {
  for (const Camera& camera :
       {perspectiveFrom({3.5, 2.0, 5.0}), orthographicFrom({3.5, 2.0, 5.0})}) {
    const Curve3 curve = helixPiece();
    const auto first = strokeOf(camera, curve, 100);
    const RecedingLines lines = recedingLines(camera, first);
    EXPECT_EQ(lines.vanishingPoint.has_value(), camera.projection == Projection::Perspective);
    for (std::size_t k = 0; k < 2; ++k) {
      const Vec3 end = curve(k == 0 ? 0.0 : 1.0);
      const ImageLine& line = lines.lines[k];
      EXPECT_LT((line.point - camera.project(end).head<2>()).norm(), 1e-9);
      // The mirror image of the end, and any point along the normal from it, is on the line.
      for (const Vec3& p : {Vec3(-end.x(), end.y(), end.z()), Vec3(end + 0.37 * Vec3::UnitX())}) {
        const Vec2 q = camera.project(p).head<2>();
        const Vec3 l = line.coefficients();
        EXPECT_LT(std::abs(l.x() * q.x() + l.y() * q.y() + l.z()), 1e-6);
      }
    }
    if (lines.vanishingPoint) {
      // The far image of a line along +x converges on the vanishing point.
      const double ahead = camera.forward().x() > 0 ? 1e7 : -1e7;
      const Vec2 far = camera.project(Vec3(ahead, 0.0, 0.0)).head<2>();
      EXPECT_LT((far - *lines.vanishingPoint).norm(), 1e-2);
    }
  }
}

}  // namespace
}  // namespace skein::view
