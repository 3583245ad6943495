// Pulling a curve's end to a point (geometry/curve_end_pull.h): the end lands exactly, the
// displacement follows the smoothstep falloff, and nothing beyond the falloff moves.

#include "skein/error.h"
#include "skein/geometry/bspline.h"
#include "skein/geometry/curve_end_pull.h"
#include "skein/geometry/surface_crossings.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skein::geometry {
namespace {

// 101 points along the x axis from 0 to 10 (arc length = x).
PolylineN<3> line() {
  PolylineN<3> p;
  for (int i = 0; i <= 100; ++i) {
    p.emplace_back(0.1 * i, 0.0, 0.0);
  }
  return p;
}

TEST(EndPullWeight, IsOneAtTheEndZeroFromTheFalloffAndFlatAtBoth) {
  EXPECT_EQ(endPullWeight(0.0, 2.0), 1.0);
  EXPECT_EQ(endPullWeight(2.0, 2.0), 0.0);
  EXPECT_EQ(endPullWeight(5.0, 2.0), 0.0);
  EXPECT_NEAR(endPullWeight(1.0, 2.0), 0.5, 1e-15);
  // 1 - (3 x^2 - 2 x^3) at x = 0.25: 1 - 0.15625.
  EXPECT_NEAR(endPullWeight(0.5, 2.0), 0.84375, 1e-15);
  const double h = 1e-6;
  EXPECT_NEAR((endPullWeight(h, 2.0) - 1.0) / h, 0.0, 1e-5);
  EXPECT_NEAR(endPullWeight(2.0 - h, 2.0) / h, 0.0, 1e-5);
}

TEST(PullPolylineEnd, MovesTheEndExactlyAndTheRestByTheWeight) {
  const PolylineN<3> p = line();
  const Vec3 target(10.3, 0.7, -0.2);
  const Vec3 delta = target - p.back();
  const PolylineN<3> q = pullPolylineEnd<3>(p, CurveEnd::End, target, 2.0);
  ASSERT_EQ(q.size(), p.size());
  EXPECT_EQ(q.back(), target);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double s = 10.0 - p[i].x();
    const double x = std::min(1.0, s / 2.0);
    const double w = s >= 2.0 ? 0.0 : 1.0 - x * x * (3.0 - 2.0 * x);
    EXPECT_LT((q[i] - (p[i] + w * delta)).norm(), 1e-12) << i;
    if (s > 2.0 + 1e-9) {
      EXPECT_EQ(q[i], p[i]) << i;  // bit for bit
    }
  }
  const PolylineN<3> r = pullPolylineEnd<3>(p, CurveEnd::Start, Vec3(0, 1, 0), 2.0);
  EXPECT_EQ(r.front(), Vec3(0, 1, 0));
  EXPECT_EQ(r.back(), p.back());
  EXPECT_NEAR(r[10].y(), 0.5, 1e-12);  // s = 1, half the falloff
}

TEST(PullSplineEnd, EndsExactlyAtTheTargetAndLeavesTheFarPartAlone) {
  std::vector<VecN<3>> controls;
  for (int i = 0; i < 12; ++i) {
    controls.emplace_back(static_cast<double>(i), std::sin(0.5 * i), 0.0);
  }
  const BSpline<3> c = clampedUniformBSpline<3>(3, controls, 0.0, 1.0);
  const Vec3 target(0.2, -0.4, 0.3);
  const BSpline<3> d = pullSplineEnd<3>(c, CurveEnd::Start, target, 2.5);
  d.validate();
  EXPECT_EQ(d.knots, c.knots);
  EXPECT_LT((d.evaluate(d.startParameter()) - target).norm(), 1e-12);
  // The second control point moves by the weight at the arc length to its Greville abscissa
  // (1/27 here: knots 0, 0, 1/9), measured by dense sampling.
  const Vec3 delta = target - c.controlPoints[0];
  double arc = 0.0;
  const int n = 20000;
  for (int i = 1; i <= n; ++i) {
    const double t = (1.0 / 27.0) * i / n;
    arc += (c.evaluate(t) - c.evaluate(t - (1.0 / 27.0) / n)).norm();
  }
  EXPECT_NEAR((d.controlPoints[1] - c.controlPoints[1] - endPullWeight(arc, 2.5) * delta).norm(),
              0.0, 1e-3);
  // Control points well beyond 2.5 of arc stay, and so does the curve after their support.
  for (std::size_t i = 5; i < controls.size(); ++i) {
    EXPECT_EQ(d.controlPoints[i], c.controlPoints[i]) << i;
  }
  EXPECT_EQ(d.evaluate(0.9), c.evaluate(0.9));
  const BSpline<3> e = pullSplineEnd<3>(c, CurveEnd::End, Vec3(11.5, 0.0, 0.0), 2.5);
  EXPECT_LT((e.evaluate(e.endParameter()) - Vec3(11.5, 0.0, 0.0)).norm(), 1e-12);
  EXPECT_EQ(e.controlPoints[0], c.controlPoints[0]);
}

TEST(PullCurveEnd, BadInputIsAClearError) {
  EXPECT_THROW(pullPolylineEnd<3>({Vec3::Zero()}, CurveEnd::End, Vec3::Ones(), 1.0), InputError);
  EXPECT_THROW(pullPolylineEnd<3>(line(), CurveEnd::End, Vec3::Ones(), 0.0), InputError);
  EXPECT_THROW(pullPolylineEnd<3>(line(), CurveEnd::End, Vec3(NAN, 0, 0), 1.0), InputError);
}

TEST(LiesOn, PlaneAndExtrudedSurface) {
  const Plane plane{Vec3::Zero(), Vec3::UnitZ()};
  EXPECT_TRUE(liesOn({Vec3(0, 0, 1e-4), Vec3(1, 2, -1e-4)}, plane, 1e-3));
  EXPECT_FALSE(liesOn({Vec3(0, 0, 1e-4), Vec3(1, 2, 0.1)}, plane, 1e-3));
  EXPECT_FALSE(liesOn({}, plane, 1.0));
  const ExtrudedSurface s =
      ExtrudedSurface::fromCurve({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 1)}, Vec3::UnitY());
  EXPECT_TRUE(liesOn({Vec3(0.5, 3, 0), Vec3(1, -2, 0.5)}, s, 1e-9));
  EXPECT_FALSE(liesOn({Vec3(0.5, 3, 0), Vec3(0.5, -2, 0.5)}, s, 1e-3));
}

}  // namespace
}  // namespace skein::geometry
