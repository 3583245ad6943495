// Splicing with C1 blends, checked numerically: the kept parts are unchanged, the position and
// tangent gaps at the junctions vanish, the new part follows what was drawn away from the blends,
// and the curvature stays bounded (no hook). The old curves are built from chosen control points
// and the new parts from analytic offsets of them, independently of the code under test.
#include "skein/error.h"
#include "skein/geometry/curve_splice.h"

#include "curve_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace skein::geometry {
namespace {

using testing::distanceTo;

constexpr double kPi = std::numbers::pi;

// A cubic B-spline near an arc of radius 300 px over about 470 px, parameter 0 to 400.
BSpline2 oldCurve() {
  std::vector<Vec2> cps;
  for (int i = 0; i < 9; ++i) {
    const double a = 0.75 * kPi - 0.5 * kPi * i / 8.0;
    cps.emplace_back(300.0 * std::cos(a) + 640.0, 600.0 - 300.0 * std::sin(a));
  }
  return clampedUniformBSpline<2>(3, cps, 0.0, 400.0);
}

// The unit normal of a 2D curve at t.
Vec2 normalAt(const BSpline2& c, double t) {
  const Vec2 d = c.derivative(t).normalized();
  return {-d.y(), d.x()};
}

// The curvature of a 2D spline at t.
double curvature(const BSpline2& c, double t) {
  const Vec2 d1 = c.derivative(t, 1);
  const Vec2 d2 = c.derivative(t, 2);
  return std::abs(d1.x() * d2.y() - d1.y() * d2.x()) / std::pow(d1.norm(), 3.0);
}

double maxCurvature(const BSpline2& c) {
  double worst = 0.0;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {
    const double t = c.startParameter() + (c.endParameter() - c.startParameter()) * i / n;
    worst = std::max(worst, curvature(c, t));
  }
  return worst;
}

// The largest curvature of a densely sampled smooth polyline: circles through samples i - k, i,
// i + k.
double maxPolylineCurvature(const Polyline2& p, std::size_t k = 4) {
  double worst = 0.0;
  for (std::size_t i = k; i + k < p.size(); ++i) {
    const Vec2 a = p[i - k] - p[i];
    const Vec2 b = p[i + k] - p[i];
    const Vec2 c = p[i + k] - p[i - k];
    const double cross = std::abs(a.x() * b.y() - a.y() * b.x());
    worst = std::max(worst, 2.0 * cross / (a.norm() * b.norm() * c.norm()));
  }
  return worst;
}

double angleBetween(const Vec2& a, const Vec2& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

// The gaps at a junction at parameter j of `c`: position against `point`, tangent angle and
// speed ratio between the two sides (derivatives an epsilon left and right of j).
struct Gap {
  double position = 0.0;
  double angle = 0.0;
  double speedRatio = 1.0;
};
Gap gapAt(const BSpline2& c, double j, const Vec2& point) {
  constexpr double kEps = 1e-7;
  const Vec2 left = c.derivative(j - kEps);
  const Vec2 right = c.derivative(j + kEps);
  return {(c.evaluate(j) - point).norm(), angleBetween(left, right), left.norm() / right.norm()};
}

// The old curve from t0 to t1 displaced along its normal by offset(x), x in [0, 1].
Polyline2 displaced(const BSpline2& c, double t0, double t1,
                    const std::function<double(double)>& offset, int n = 400) {
  Polyline2 out;
  for (int i = 0; i <= n; ++i) {
    const double x = static_cast<double>(i) / n;
    const double t = t0 + (t1 - t0) * x;
    out.push_back(c.evaluate(t) + offset(x) * normalAt(c, t));
  }
  return out;
}

TEST(CurveSplice, SplitAndReverseKeepTheCurve) {
  const BSpline2 c = oldCurve();
  const BSpline2 head = splitHead(c, 123.0);
  const BSpline2 tail = splitTail(c, 123.0);
  const BSpline2 back = reversed(c);
  EXPECT_NO_THROW(head.validate());
  EXPECT_NO_THROW(tail.validate());
  EXPECT_DOUBLE_EQ(head.endParameter(), 123.0);
  EXPECT_DOUBLE_EQ(tail.startParameter(), 123.0);
  for (int i = 0; i <= 50; ++i) {
    const double t = 400.0 * i / 50;
    if (t <= 123.0) {
      EXPECT_LT((head.evaluate(t) - c.evaluate(t)).norm(), 1e-9);
    } else {
      EXPECT_LT((tail.evaluate(t) - c.evaluate(t)).norm(), 1e-9);
    }
    EXPECT_LT((back.evaluate(400.0 - t) - c.evaluate(t)).norm(), 1e-9);
  }
}

TEST(CurveSplice, OversketchReplacesTheMiddleWithC1Junctions) {
  const BSpline2 old = oldCurve();
  const double a = 100.0;
  const double b = 300.0;
  // Drawn 3 px off the curve over its first and last fifth, bulging 25 px out in between.
  const auto bump = [](double x) {
    return 3.0 + (x > 0.2 && x < 0.8 ? 25.0 * std::pow(std::sin(kPi * (x - 0.2) / 0.6), 2.0) : 0.0);
  };
  const Polyline2 part = displaced(old, a, b, bump);
  const CurveSpliceOptions options;  // blend 40 px
  const BSpline2 out = spliceCurves<2>(KeptPart<2>{&old, a}, part, KeptPart<2>{&old, b}, options);
  // The head is the old curve, exactly.
  for (int i = 0; i <= 40; ++i) {
    const double t = a * i / 40;
    EXPECT_LT((out.evaluate(t) - old.evaluate(t)).norm(), 1e-9) << t;
  }
  // The tail is the old curve shifted in parameter.
  const double shift = out.endParameter() - old.endParameter();
  for (int i = 0; i <= 40; ++i) {
    const double t = b + (400.0 - b) * i / 40;
    EXPECT_LT((out.evaluate(t + shift) - old.evaluate(t)).norm(), 1e-9) << t;
  }
  // C1 at both junctions: no position gap, no tangent gap, the same speed on both sides.
  for (const auto& [j, p] :
       {std::pair{a, old.evaluate(a)}, std::pair{b + shift, old.evaluate(b)}}) {
    const Gap g = gapAt(out, j, p);
    EXPECT_LT(g.position, 1e-9);
    EXPECT_LT(g.angle, 1e-4);
    EXPECT_NEAR(g.speedRatio, 1.0, 1e-4);
  }
  // Away from the blends the result follows the drawn part (within the fit tolerance).
  double worst = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double t = a + 45.0 + (b + shift - 45.0 - (a + 45.0)) * i / 200;
    worst = std::max(worst, distanceTo<2>(out.evaluate(t), part));
  }
  EXPECT_LT(worst, 0.15);
  // The bulge is there: the middle of the result is ~28 px off the old curve.
  const Vec2 mid = out.evaluate(0.5 * (a + b + shift));
  EXPECT_NEAR(distanceTo<2>(mid, old.polyline(0.01)), 28.0, 1.0);
  // No hook: the curvature stays within 20 % of the drawn part's (measured on its samples) or the
  // blend's (the old curve's plus a 3 px offset faded in over 40 px by smoothstep: 6 * 3 / 40^2).
  const double bound =
      1.2 * std::max(maxPolylineCurvature(part), maxCurvature(old) + 6.0 * 3.0 / (40.0 * 40.0));
  EXPECT_LT(maxCurvature(out), bound);
}

TEST(CurveSplice, ASloppyStrokeEndDoesNotHook) {
  const BSpline2 old = oldCurve();
  // 8 px off, with a 6 px hook back across the curve over the last 3 % of the stroke.
  const auto hooked = [](double x) { return 8.0 - (x > 0.97 ? 400.0 * (x - 0.97) : 0.0); };
  const Polyline2 part = displaced(old, 120.0, 280.0, hooked);
  const BSpline2 out =
      spliceCurves<2>(KeptPart<2>{&old, 120.0}, part, KeptPart<2>{&old, 280.0}, {});
  // The part's hook turns ~65 degrees; the result's tangent never turns more from the old curve's
  // (at the nearest point) than the blend of an 8 px offset over 40 px does (atan(1.5 * 8 / 40),
  // 16.7 degrees) plus 12 degrees.
  const Polyline2 dense = old.polyline(0.01);
  for (int i = 0; i <= 2000; ++i) {
    const double t = out.startParameter() + (out.endParameter() - out.startParameter()) * i / 2000;
    double best = std::numeric_limits<double>::infinity();
    double bestT = 0.0;
    for (int k = 0; k <= 800; ++k) {
      const double s = 400.0 * k / 800;
      const double d = (old.evaluate(s) - out.evaluate(t)).norm();
      if (d < best) {
        best = d;
        bestT = s;
      }
    }
    EXPECT_LT(angleBetween(out.derivative(t), old.derivative(bestT)),
              std::atan(1.5 * 8.0 / 40.0) + 12.0 * kPi / 180.0)
        << t;
  }
  EXPECT_GT(dense.size(), 2U);
}

TEST(CurveSplice, AStrokeRunningOffTheEndExtendsTheCurve) {
  const BSpline2 old = oldCurve();
  // From t = 300 along the curve (2 px off), on past its end for 150 px, bending as the curve
  // does (radius 300).
  Polyline2 part = displaced(
      old, 300.0, 400.0, [](double) { return 2.0; }, 100);
  const Vec2 e = old.evaluate(400.0);
  const Vec2 d = old.derivative(400.0).normalized();
  const Vec2 n = normalAt(old, 400.0);  // towards the centre
  for (int i = 1; i <= 150; ++i) {
    const double s = i;
    part.push_back(e + s * d + (2.0 + s * s / 600.0) * n);
  }
  const BSpline2 out = spliceCurves<2>(KeptPart<2>{&old, 300.0}, part, std::nullopt, {});
  const Gap g = gapAt(out, 300.0, old.evaluate(300.0));
  EXPECT_LT(g.position, 1e-9);
  EXPECT_LT(g.angle, 1e-4);
  EXPECT_NEAR(g.speedRatio, 1.0, 1e-4);
  EXPECT_LT((out.evaluate(out.endParameter()) - part.back()).norm(), 0.15);  // ends where drawn
  EXPECT_LT(maxCurvature(out), 2.0 * maxCurvature(old) + 6.0 * 2.0 / 1600.0);
}

TEST(CurveSplice, ConnectsAtAnEndWithoutOverlap) {
  const BSpline2 old = oldCurve();
  // A straight part from the old curve's end along its end tangent, then curving away.
  const Vec2 p0 = old.evaluate(400.0);
  const Vec2 d = old.derivative(400.0).normalized();
  const Vec2 n(-d.y(), d.x());
  Polyline2 part;
  for (int i = 0; i <= 200; ++i) {
    const double s = i;
    part.push_back(p0 + s * d + (s * s / 800.0) * n);
  }
  const BSpline2 out = spliceCurves<2>(KeptPart<2>{&old, 400.0}, part, std::nullopt, {});
  const Gap g = gapAt(out, 400.0, p0);
  EXPECT_LT(g.position, 1e-9);
  EXPECT_LT(g.angle, 1e-4);
  EXPECT_NEAR(g.speedRatio, 1.0, 1e-4);
  for (int i = 0; i <= 40; ++i) {
    EXPECT_LT((out.evaluate(10.0 * i) - old.evaluate(10.0 * i)).norm(), 1e-9);
  }
  EXPECT_LT((out.evaluate(out.endParameter()) - part.back()).norm(), 0.15);
}

TEST(CurveSplice, JoinsTwoCurvesInThreeDimensions) {
  // Two tangent 3D curves (helix pieces) that overlap; the repair part runs from one to the other.
  const auto helix = [](double u) {
    return Vec3(100.0 * std::cos(u), 100.0 * std::sin(u), 20.0 * u);
  };
  std::vector<Vec3> ca;
  std::vector<Vec3> cb;
  for (int i = 0; i < 8; ++i) {
    ca.push_back(helix(0.25 * i));
    cb.emplace_back(helix(1.2 + 0.25 * i) + Vec3(0.0, 0.0, 4.0));  // 4 units above the first
  }
  const BSpline3 a = clampedUniformBSpline<3>(3, ca, 0.0, 175.0);
  const BSpline3 b = clampedUniformBSpline<3>(3, cb, 0.0, 175.0);
  PolylineN<3> part;
  for (int i = 0; i <= 200; ++i) {
    const double u = 1.0 + 0.6 * i / 200.0;
    part.push_back(helix(u) + Vec3(0.0, 0.0, 2.0));
  }
  // Where the part's ends are closest on each curve.
  const auto closest = [](const BSpline3& c, const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    double t = 0.0;
    for (int k = 0; k <= 17500; ++k) {
      const double s = 0.01 * k;
      if ((c.evaluate(s) - p).norm() < best) {
        best = (c.evaluate(s) - p).norm();
        t = s;
      }
    }
    return t;
  };
  const double ta = closest(a, part.front());
  const double tb = closest(b, part.back());
  const BSpline3 out = spliceCurves<3>(KeptPart<3>{&a, ta}, part, KeptPart<3>{&b, tb}, {});
  const double shift = out.endParameter() - b.endParameter();
  const double jb = tb + shift;
  for (const auto& [j, p] : {std::pair{ta, a.evaluate(ta)}, std::pair{jb, b.evaluate(tb)}}) {
    const Vec3 left = out.derivative(j - 1e-7);
    const Vec3 right = out.derivative(j + 1e-7);
    EXPECT_LT((out.evaluate(j) - p).norm(), 1e-9);
    EXPECT_LT(std::acos(std::clamp(left.normalized().dot(right.normalized()), -1.0, 1.0)), 1e-4);
    EXPECT_NEAR(left.norm() / right.norm(), 1.0, 1e-4);
  }
  EXPECT_LT((out.evaluate(0.0) - a.evaluate(0.0)).norm(), 1e-9);
  EXPECT_LT((out.evaluate(out.endParameter()) - b.evaluate(175.0)).norm(), 1e-9);
}

TEST(CurveSplice, RejectsBadInput) {
  const BSpline2 old = oldCurve();
  const Polyline2 part = displaced(old, 100.0, 300.0, [](double) { return 1.0; });
  Polyline2 nan = part;
  nan[5].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(spliceCurves<2>(KeptPart<2>{&old, 100.0}, nan, std::nullopt, {}), InputError);
  EXPECT_THROW(
      spliceCurves<2>(KeptPart<2>{&old, 100.0}, Polyline2{part[0], part[0]}, std::nullopt, {}),
      InputError);
  EXPECT_THROW(spliceCurves<2>(KeptPart<2>{nullptr, 100.0}, part, std::nullopt, {}), InputError);
  BSpline2 quadratic = clampedUniformBSpline<2>(2, {{0, 0}, {1, 1}, {2, 0}}, 0.0, 1.0);
  EXPECT_THROW(spliceCurves<2>(KeptPart<2>{&quadratic, 0.5}, part, std::nullopt, {}), InputError);
  CurveSpliceOptions bad;
  bad.maxBlendShare = 0.8;
  EXPECT_THROW(spliceCurves<2>(std::nullopt, part, std::nullopt, bad), InputError);
  bad = {};
  bad.blendLength = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(spliceCurves<2>(std::nullopt, part, std::nullopt, bad), InputError);
  // No kept parts: the part's own fit.
  const BSpline2 alone = spliceCurves<2>(std::nullopt, part, std::nullopt, {});
  EXPECT_LT((alone.evaluate(alone.startParameter()) - part.front()).norm(), 0.15);
  EXPECT_LT((alone.evaluate(alone.endParameter()) - part.back()).norm(), 0.15);
}

}  // namespace
}  // namespace skein::geometry
