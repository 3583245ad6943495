#include "skein/geometry/bspline.h"

#include "curve_test_util.h"

#include "skein/error.h"

#include <gtest/gtest.h>

namespace skein::geometry {
namespace {

using testing::distanceTo;

BSpline2 bezierAsSpline() {
  return {3, {0, 0, 0, 0, 1, 1, 1, 1}, {{0, 0}, {1, 2}, {3, 2}, {4, 0}}};
}

TEST(BSpline, CubicBezierPointAndDerivativesByHand) {
  const BSpline2 c = bezierAsSpline();
  EXPECT_NO_THROW(c.validate());
  // (P0 + 3 P1 + 3 P2 + P3) / 8
  EXPECT_TRUE(c.evaluate(0.5).isApprox(Vec2(2.0, 1.5), 1e-14));
  // 3/4 ((P1 - P0) + 2 (P2 - P1) + (P3 - P2))
  EXPECT_TRUE(c.derivative(0.5).isApprox(Vec2(4.5, 0.0), 1e-14));
  // 3 ((P2 - 2 P1 + P0) + (P3 - 2 P2 + P1))
  EXPECT_NEAR((c.derivative(0.5, 2) - Vec2(0.0, -12.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(c.derivative(0.5, 4), Vec2::Zero());
  EXPECT_EQ(c.evaluate(0.0), Vec2(0, 0));
  EXPECT_EQ(c.evaluate(1.0), Vec2(4, 0));
  EXPECT_EQ(c.evaluate(-3.0), Vec2(0, 0));  // clamped to the range
}

TEST(BSpline, QuadraticAtInteriorKnotByHand) {
  // At the simple knot u3 = 1: C = ((u4 - u3) P1 + (u3 - u1) P2) / (u4 - u1) = (P1 + P2) / 2.
  const BSpline2 c{2, {0, 0, 0, 1, 2, 2, 2}, {{0, 0}, {2, 4}, {6, 0}, {8, 2}}};
  c.validate();
  EXPECT_TRUE(c.evaluate(1.0).isApprox(Vec2(4, 2), 1e-14));
  EXPECT_EQ(c.startParameter(), 0.0);
  EXPECT_EQ(c.endParameter(), 2.0);
}

TEST(BSpline, DerivativesMatchFiniteDifferences3D) {
  const BSpline3 c{3,
                   {0, 0, 0, 0, 0.3, 0.5, 0.5, 1.2, 1.2, 1.2, 1.2},
                   {{0, 0, 0}, {1, 2, 0}, {2, 2, 1}, {3, 0, 2}, {4, -1, 1}, {5, 1, 0}, {6, 0, 0}}};
  c.validate();
  for (const double t : {0.1, 0.4, 0.7, 1.1}) {
    const double h = 1e-6;
    const Vec3 fd = (c.evaluate(t + h) - c.evaluate(t - h)) / (2 * h);
    EXPECT_NEAR((c.derivative(t) - fd).norm(), 0.0, 1e-6) << t;
    const Vec3 fd2 = (c.derivative(t + h) - c.derivative(t - h)) / (2 * h);
    EXPECT_NEAR((c.derivative(t, 2) - fd2).norm(), 0.0, 1e-4) << t;
    const auto all = c.derivatives(t, 3);
    ASSERT_EQ(all.size(), 4u);
    EXPECT_NEAR((all[0] - c.evaluate(t)).norm(), 0.0, 1e-12);
  }
}

TEST(BSpline, ValidateNamesTheBrokenRule) {
  const auto message = [](const BSpline2& c) {
    try {
      c.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  BSpline2 c = bezierAsSpline();
  c.degree = 0;
  EXPECT_NE(message(c).find("degree"), std::string::npos);
  c = bezierAsSpline();
  c.knots.pop_back();
  EXPECT_NE(message(c).find("knots"), std::string::npos);
  c = bezierAsSpline();
  c.knots = {0, 0, 0, 0.5, 1, 1, 1, 1};
  c.controlPoints.push_back({5, 5});
  c.knots.insert(c.knots.begin() + 4, 0.2);  // 0.5 then 0.2: decreasing
  EXPECT_NE(message(c).find("non-decreasing"), std::string::npos);
  c = bezierAsSpline();
  c.knots = {0, 0, 0, 0.5, 1, 1, 1, 1};
  EXPECT_NE(message(c).find("clamped"), std::string::npos);
  c = bezierAsSpline();
  c.controlPoints[1].x() = std::nan("");
  EXPECT_NE(message(c).find("not finite"), std::string::npos);
  c = bezierAsSpline();
  c.knots = {0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_FALSE(message(c).empty());
  c = {3,
       {0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1},
       {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}, {6, 0}, {7, 0}}};
  EXPECT_NE(message(c).find("repeated"), std::string::npos);
}

TEST(BSpline, KnotInsertionKeepsTheCurve) {
  const BSpline2 c = clampedUniformBSpline<2>(3, {{0, 0}, {1, 3}, {3, 4}, {5, 1}, {7, 2}, {8, 0}});
  c.validate();
  BSpline2 d = insertKnot(c, 0.4, 2);
  d.validate();
  EXPECT_EQ(d.controlPoints.size(), c.controlPoints.size() + 2);
  for (int i = 0; i <= 50; ++i) {
    EXPECT_NEAR((d.evaluate(i / 50.0) - c.evaluate(i / 50.0)).norm(), 0.0, 1e-12);
  }
  EXPECT_THROW(insertKnot(d, 0.4, 2), InputError);  // multiplicity 4 > degree
  EXPECT_THROW(insertKnot(c, 1.0), InputError);
}

TEST(BSpline, CubicBeziersReproduceTheCurve) {
  const BSpline2 c{3,
                   {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.9, 1, 1, 1, 1},
                   {{0, 0}, {1, 3}, {3, 4}, {5, 1}, {7, 2}, {8, 0}, {9, 3}, {10, 1}}};
  c.validate();
  const auto beziers = toCubicBeziers(c);
  ASSERT_EQ(beziers.size(), 4u);  // spans [0, .2], [.2, .5], [.5, .9], [.9, 1]
  EXPECT_EQ(beziers.front().startParameter, 0.0);
  EXPECT_EQ(beziers.back().endParameter, 1.0);
  for (std::size_t k = 0; k < beziers.size(); ++k) {
    const auto& b = beziers[k];
    if (k > 0) {
      EXPECT_EQ(b.points[0], beziers[k - 1].points[3]);
      EXPECT_EQ(b.startParameter, beziers[k - 1].endParameter);
    }
    for (int i = 0; i <= 10; ++i) {
      const double s = i / 10.0;
      const Vec2 bezier = std::pow(1 - s, 3) * b.points[0] +
                          3 * s * std::pow(1 - s, 2) * b.points[1] +
                          3 * s * s * (1 - s) * b.points[2] + s * s * s * b.points[3];
      const double t = b.startParameter + s * (b.endParameter - b.startParameter);
      EXPECT_NEAR((bezier - c.evaluate(t)).norm(), 0.0, 1e-12) << k << " " << s;
    }
  }
}

TEST(BSpline, LowDegreesAreElevatedAndHighDegreesRefused) {
  const BSpline2 q{2, {0, 0, 0, 1, 2, 2, 2}, {{0, 0}, {2, 4}, {6, 0}, {8, 2}}};
  const auto beziers = toCubicBeziers(q);
  ASSERT_EQ(beziers.size(), 2u);
  for (const auto& b : beziers) {
    for (const double s : {0.0, 0.3, 0.8}) {
      const Vec2 bezier = std::pow(1 - s, 3) * b.points[0] +
                          3 * s * std::pow(1 - s, 2) * b.points[1] +
                          3 * s * s * (1 - s) * b.points[2] + s * s * s * b.points[3];
      EXPECT_NEAR((bezier - q.evaluate(b.startParameter + s)).norm(), 0.0, 1e-12);
    }
  }
  const BSpline2 line{1, {0, 0, 1, 1}, {{0, 0}, {3, 3}}};
  EXPECT_TRUE(toCubicBeziers(line)[0].points[1].isApprox(Vec2(1, 1)));
  const BSpline2 quartic = clampedUniformBSpline<2>(4, {{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}});
  EXPECT_THROW(toCubicBeziers(quartic), InputError);
}

TEST(BSpline, PolylineStaysWithinTolerance) {
  // A quarter circle-like cubic plus a wiggly span.
  const BSpline2 c{
      3, {0, 0, 0, 0, 1, 2, 2, 2, 2}, {{0, 0}, {0, 50}, {50, 100}, {100, 100}, {100, 0}}};
  for (const double tol : {1.0, 0.1, 0.01}) {
    const Polyline2 p = c.polyline(tol);
    EXPECT_EQ(p.front(), c.evaluate(0));
    EXPECT_EQ(p.back(), c.evaluate(2));
    const skein::testing::PolylineDistance<2> toPolyline(p);
    double worst = 0;
    for (const Vec2& q : c.sample(2001)) {
      worst = std::max(worst, toPolyline.to(q));
    }
    EXPECT_LE(worst, tol) << tol;
  }
  EXPECT_LT(c.polyline(1.0).size(), c.polyline(0.01).size());
}

TEST(BSpline, SampleAndEquality) {
  const BSpline2 c = bezierAsSpline();
  const Polyline2 p = c.sample(5);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0], Vec2(0, 0));
  EXPECT_EQ(p[4], Vec2(4, 0));
  EXPECT_TRUE(p[2].isApprox(Vec2(2.0, 1.5)));
  BSpline2 d = c;
  EXPECT_TRUE(d == c);
  d.controlPoints[2].y() += 1e-9;
  EXPECT_FALSE(d == c);
}

}  // namespace
}  // namespace skein::geometry
