// Oversketching, repair strokes and automatic connection through the session, with ground truth:
// known arcs on the view plane through the origin (where the ink tool draws) projected into the
// camera, drawn as stroke events with seeded pixel noise; C1 continuity of the resulting world
// B-splines is checked numerically at every knot.
#include "skein/error.h"
#include "skein/session/session.h"
#include "skein/tools/ink/curve_join.h"
#include "skein/tools/ink/ink_service.h"
#include "skein/tools/ink/ink_tool.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/tool_registry.h"

#include "support/polyline_distance.h"
#include "support/session_builders.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>

namespace skein::tools::ink {
namespace {
// A namespace of its own: a unity batch (cmake/unity.cmake) compiles this file with other
// tests whose helpers have the same names.
namespace curve_join {

using skein::testing::farthestFrom;
using skein::testing::projectAll;
using skein::testing::rmsFrom;

const view::Camera kCamera = view::Camera::lookAt({0, 4, 5}, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800);

// The world point of the true circle (radius 1.2, on the view plane through the origin) at arc
// parameter s (s in [0, 1] is the arc the tests draw; beyond it the circle goes on), pushed
// `offset` towards the centre.
Vec3 onCircle(double s, double offset = 0.0) {
  const double a = 0.2 * std::numbers::pi + 0.6 * std::numbers::pi * s;
  const double r = 1.2 - offset;
  return r * std::cos(a) * kCamera.right() + (0.6 - r * std::sin(a)) * kCamera.trueUp();
}

std::vector<Vec3> arc(double from, double to, const std::function<double(double)>& offset = {},
                      int n = 160) {
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double s = from + (to - from) * i / (n - 1);
    out.push_back(onCircle(s, offset ? offset(s) : 0.0));
  }
  return out;
}

// World units per pixel on the view plane through the origin.
double pixel() {
  return kCamera.pixelSizeAt(kCamera.viewDepth(Vec3::Zero()));
}

session::StrokeEvent inkStrokeEvent(const std::vector<Vec3>& curve, double sigma, unsigned seed,
                                    std::optional<double> atMs, bool reversed = false,
                                    const std::string& tool = "ink") {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Vec2> pixels = projectAll(kCamera, curve);
  if (reversed) {
    std::reverse(pixels.begin(), pixels.end());
  }
  session::StrokeEvent e;
  e.tool = tool;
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

const geometry::BSpline3& splineOf(const document::Curve& c) {
  const auto* s = c.data.get<WorldSpline>(kSplineKey);
  if (s == nullptr) {
    throw std::logic_error("curve " + c.id + " has no spline");
  }
  return s->spline;
}

// The worst tangent-angle gap (radians) and speed ratio gap over the spline's interior knots:
// derivatives an epsilon to the left and right of each.
struct KnotGaps {
  double angle = 0.0;
  double speed = 0.0;  // |1 - |left| / |right||
  int knots = 0;
};
KnotGaps knotGaps(const geometry::BSpline3& c) {
  KnotGaps g;
  const double eps = 1e-9 * (c.endParameter() - c.startParameter());
  for (double k : c.knots) {
    if (!(k > c.startParameter() && k < c.endParameter())) {
      continue;
    }
    const Vec3 left = c.derivative(k - eps);
    const Vec3 right = c.derivative(k + eps);
    g.angle = std::max(g.angle,
                       std::acos(std::clamp(left.normalized().dot(right.normalized()), -1.0, 1.0)));
    g.speed = std::max(g.speed, std::abs(1.0 - left.norm() / right.norm()));
    ++g.knots;
  }
  return g;
}

double curvature(const geometry::BSpline3& c, double t) {
  const Vec3 d1 = c.derivative(t, 1);
  return d1.cross(c.derivative(t, 2)).norm() / std::pow(d1.norm(), 3.0);
}

double maxCurvature(const geometry::BSpline3& c) {
  double worst = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    worst = std::max(worst, curvature(c, c.startParameter() +
                                             (c.endParameter() - c.startParameter()) * i / 4000));
  }
  return worst;
}

TEST(Oversketch, ReplacesThePartDrawnOverWithC1Blends) {
  session::Session s = groundSession();
  const std::vector<Vec3> truth = arc(0.0, 1.0);
  s.apply(inkStrokeEvent(truth, 0.5, 1, 1000.0));
  s.document().validate();
  const document::Curve before = s.document().layers[0].curves[0];
  // Long after (dry): a stroke over the middle half that pushes it 0.15 (26 px) towards the centre.
  const auto bump = [](double x) {
    return x > 0.35 && x < 0.65
               ? 0.15 * std::pow(std::sin(std::numbers::pi * (x - 0.35) / 0.3), 2.0)
               : 0.0;
  };
  const std::vector<Vec3> drawn = arc(0.25, 0.75, bump);
  s.apply(inkStrokeEvent(drawn, 0.5, 2, 9000.0));
  s.document().validate();
  ASSERT_EQ(s.document().curveCount(), 1U);
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_EQ(c.id, "c1");  // replaced in place
  EXPECT_EQ(c.strokes.size(), 2U);
  EXPECT_EQ(c.data.get<StrokeCurves>(kStrokeCurvesKey), nullptr);  // dry
  EXPECT_EQ(s.document().toolState.find(kWetCurveKey), nullptr);
  // The expected shape: the true arc with the bump, within 3 px (the blend zones are 40 px).
  const std::vector<Vec3> expected = arc(0.0, 1.0, bump, 400);
  EXPECT_LT(farthestFrom(c.points, expected), 3.0 * pixel());
  EXPECT_LT(farthestFrom(expected, c.points), 3.0 * pixel());
  // The parts not drawn over are the old curve's exactly: its spline over the first and last 15 %
  // of its parameters (the tail's parameters shifted).
  const geometry::BSpline3& old = splineOf(before);
  const geometry::BSpline3& now = splineOf(c);
  const double range = old.endParameter() - old.startParameter();
  const double shift = now.endParameter() - old.endParameter();
  for (int i = 0; i <= 20; ++i) {
    const double t = old.startParameter() + 0.15 * range * i / 20;
    EXPECT_LT((now.evaluate(t) - old.evaluate(t)).norm(), 1e-9);
    const double u = old.endParameter() - 0.15 * range * i / 20;
    EXPECT_LT((now.evaluate(u + shift) - old.evaluate(u)).norm(), 1e-9);
  }
  // C1 at every knot (the junctions are knots of multiplicity 3), the same speed on both sides.
  const geometry::BSpline3& spline = splineOf(c);
  const KnotGaps g = knotGaps(spline);
  EXPECT_GT(g.knots, 0);
  EXPECT_LT(g.angle, 1e-5);
  EXPECT_LT(g.speed, 1e-5);
  // No hook: curvature within 1.5 x the bumped truth's (the bump's sin^2 bends most) or the
  // blend's (the arc's plus ~1 px of offset over 40 px, 6 / 40^2 per px).
  const double bumpCurvature = 0.15 * 2.0 * std::numbers::pi * std::numbers::pi /
                               std::pow(0.3 * 0.6 * std::numbers::pi * 1.2, 2.0);
  const double blend = 1.0 / 1.2 + 6.0 / (40.0 * 40.0) / pixel();
  EXPECT_LT(maxCurvature(spline), 1.5 * std::max(bumpCurvature + 1.0 / 1.2, blend));
  // On the view plane.
  for (const Vec3& p : c.points) {
    EXPECT_NEAR(kCamera.forward().dot(p), 0.0, 1e-9);
  }
  // Undo steps back to the old curve exactly; redo gives the oversketch again.
  const document::Document after = s.document();
  s.apply(session::CommandEvent{"undo", nlohmann::json::object(), 10000.0});
  EXPECT_EQ(s.document().layers[0].curves[0], before);
  s.apply(session::CommandEvent{"redo", nlohmann::json::object(), 10100.0});
  EXPECT_EQ(s.document(), after);
  s.document().validate();
}

TEST(Oversketch, DrawnBackToFrontKeepsTheCurvesDirection) {
  session::Session s = groundSession();
  s.apply(inkStrokeEvent(arc(0.0, 1.0), 0.5, 1, std::nullopt));
  const Vec3 start = splineOf(s.document().layers[0].curves[0]).evaluate(0.0);
  const auto dent = [](double x) { return x > 0.4 && x < 0.6 ? 0.05 : 0.0; };
  s.apply(inkStrokeEvent(arc(0.3, 0.7, dent), 0.5, 2, std::nullopt, true));
  ASSERT_EQ(s.document().curveCount(), 1U);
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_LT((splineOf(c).evaluate(0.0) - start).norm(), 1e-9);
  EXPECT_LT(knotGaps(splineOf(c)).angle, 1e-5);
  s.document().validate();
}

TEST(Oversketch, RunningOffTheEndExtendsTheCurve) {
  session::Session s = groundSession();
  s.apply(inkStrokeEvent(arc(0.0, 0.6), 0.5, 1, 1000.0));
  s.apply(inkStrokeEvent(arc(0.4, 1.0), 0.5, 2, 9000.0));  // dry by then: extends it
  s.document().validate();
  ASSERT_EQ(s.document().curveCount(), 1U);
  const document::Curve& c = s.document().layers[0].curves[0];
  const std::vector<Vec3> truth = arc(0.0, 1.0, {}, 400);
  EXPECT_LT(farthestFrom(c.points, truth), 2.0 * pixel());
  EXPECT_LT(farthestFrom(truth, c.points), 2.0 * pixel());
  const KnotGaps g = knotGaps(splineOf(c));
  EXPECT_LT(g.angle, 1e-5);
  EXPECT_LT(g.speed, 1e-5);
  EXPECT_LT(maxCurvature(splineOf(c)), 1.5 * (1.0 / 1.2 + 6.0 / 1600.0 / pixel()));
}

TEST(Oversketch, ARedrawOfTheWholeCurveReplacesIt) {
  session::Session s = groundSession();
  s.apply(inkStrokeEvent(arc(0.0, 1.0), 0.5, 1, 1000.0));
  const std::vector<Vec3> redrawn = arc(-0.05, 1.05, [](double) { return 0.03; });  // 5 px in
  s.apply(inkStrokeEvent(redrawn, 0.5, 2, 9000.0));
  ASSERT_EQ(s.document().curveCount(), 1U);
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_EQ(c.id, "c1");
  EXPECT_LT(farthestFrom(c.points, redrawn), 1.0 * pixel());
  EXPECT_LT(farthestFrom(redrawn, c.points), 1.5 * pixel());
  s.document().validate();
}

TEST(Oversketch, AStrokeCrossingACurveOrFarFromItIsANewCurve) {
  session::Session s = groundSession();
  s.apply(inkStrokeEvent(arc(0.0, 1.0), 0.5, 1, std::nullopt));
  // A straight stroke across the arc's middle.
  const Vec3 m = onCircle(0.5);
  std::vector<Vec3> across;
  for (int i = 0; i < 100; ++i) {
    across.emplace_back(m + (i / 99.0 - 0.5) * 0.8 * kCamera.trueUp());
  }
  s.apply(inkStrokeEvent(across, 0.5, 2, std::nullopt));
  EXPECT_EQ(s.document().curveCount(), 2U);
  // A parallel arc 0.2 (35 px) inside: not on the curve.
  s.apply(inkStrokeEvent(arc(0.1, 0.9, [](double) { return 0.2; }), 0.5, 3, std::nullopt));
  EXPECT_EQ(s.document().curveCount(), 3U);
  // Strokes of 6 samples 4 px long on the curve, and at its end: too short to oversketch or to
  // connect; new curves, no error.
  const auto shortStroke = [](const Vec2& from) {
    std::vector<Vec2> px;
    for (int i = 0; i < 6; ++i) {
      px.emplace_back(from + Vec2(0.8 * i, 0.1 * i));
    }
    return skein::testing::strokeThrough(px, "ink", {{"point", {0, 0, 0}}});
  };
  s.apply(shortStroke(kCamera.project(onCircle(0.3)).head<2>()));
  s.apply(shortStroke(kCamera.project(onCircle(1.0)).head<2>()));
  EXPECT_EQ(s.document().curveCount(), 5U) << s.timings()[s.timings().size() - 2].outcome.detail
                                           << " / " << s.timings().back().outcome.detail;
  s.document().validate();
}

TEST(Oversketch, OnlyCurvesOnTheStrokesSurfaceAreOversketched) {
  session::Session s = groundSession();
  s.apply(inkStrokeEvent(arc(0.0, 1.0), 0.5, 1, std::nullopt));
  // The same pixels on the view plane through another point: the old curve is not on it.
  session::StrokeEvent e = inkStrokeEvent(arc(0.2, 0.8), 0.5, 2, std::nullopt);
  const Vec3 behind = -0.5 * kCamera.forward();
  e.options = {{"point", {behind.x(), behind.y(), behind.z()}}};
  s.apply(e);
  EXPECT_EQ(s.document().curveCount(), 2U);
}

TEST(Repair, AStrokeOverTheGapJoinsTwoTangentCurves) {
  session::Session s = groundSession();
  s.apply(inkStrokeEvent(arc(0.0, 0.45), 0.5, 1, std::nullopt));
  s.apply(inkStrokeEvent(arc(0.55, 1.0), 0.5, 2, std::nullopt, true));  // the other way round
  ASSERT_EQ(s.document().curveCount(), 2U);
  const document::Document before = s.document();
  s.apply(inkStrokeEvent(arc(0.35, 0.65), 0.5, 3, std::nullopt));
  s.document().validate();
  ASSERT_EQ(s.document().curveCount(), 1U);
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_EQ(c.id, "c1");
  EXPECT_EQ(c.strokes.size(), 3U);
  const std::vector<Vec3> truth = arc(0.0, 1.0, {}, 400);
  EXPECT_LT(farthestFrom(c.points, truth), 2.0 * pixel());
  EXPECT_LT(farthestFrom(truth, c.points), 2.0 * pixel());
  const KnotGaps g = knotGaps(splineOf(c));
  EXPECT_LT(g.angle, 1e-5);
  EXPECT_LT(g.speed, 1e-5);
  EXPECT_LT(maxCurvature(splineOf(c)), 1.5 * (1.0 / 1.2 + 6.0 / 1600.0 / pixel()));
  // It runs the first curve's way.
  EXPECT_LT((splineOf(c).evaluate(0.0) - splineOf(before.layers[0].curves[0]).evaluate(0.0)).norm(),
            1e-9);
  s.apply(session::CommandEvent{"undo", nlohmann::json::object(), std::nullopt});
  EXPECT_EQ(s.document(), before);
}

// A document with two tangent dry ink curves and a surface bounded by the second, and the context
// to ink a stroke on it directly.
TEST(Repair, ACurveASurfaceIsBuiltOnIsKept) {
  session::Session s = groundSession();
  s.apply(inkStrokeEvent(arc(0.0, 0.45), 0.5, 1, std::nullopt));
  s.apply(inkStrokeEvent(arc(0.55, 1.0), 0.5, 2, std::nullopt));
  document::Document doc = s.document();
  document::Edit surface;
  surface.additions.push_back({"base", 0,
                               document::Surface{doc.allocateId(document::ItemKind::Surface),
                                                 {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()},
                                                 {Vec3i(0, 1, 2)},
                                                 {"c2"}}});
  document::applyEdit(doc, surface);
  const auto run = [&s](const document::Document& d) {
    const session::StrokeEvent e = inkStrokeEvent(arc(0.35, 0.65), 0.5, 3, std::nullopt);
    const ToolContext context{d, s.rayScene(), kCamera, s.cache(), std::nullopt};
    const Projector project = [](const std::vector<Vec2>& px) {
      Polyline3 out;
      for (const Vec2& p : px) {
        const geometry::Ray r = kCamera.rayThroughPixel(p);
        const double t = -kCamera.forward().dot(r.origin) / kCamera.forward().dot(r.direction);
        out.push_back(r.origin + t * r.direction);
      }
      return out;
    };
    StrokeOutcome outcome;
    const std::string layer = "base";
    return inkStroke(context, ToolRequest{e.stroke, ToolOptions{}, layer, &outcome}, "ink",
                     "view_plane", "planar", project);
  };
  // c2 bounds the surface: c2 is kept (replaced by the join) and c1 goes.
  const document::Edit joined = run(doc);
  ASSERT_EQ(joined.removals.size(), 1U);
  EXPECT_EQ(joined.removals[0], "c1");
  document::Document after = doc;
  document::applyEdit(after, joined);
  after.validate();
  EXPECT_EQ(after.curveCount(), 1U);
  EXPECT_NE(after.findCurve("c2"), nullptr);
  // Both bound surfaces: no join, the stroke is a new curve.
  document::Edit second;
  second.additions.push_back({"base", 0,
                              document::Surface{doc.allocateId(document::ItemKind::Surface),
                                                {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()},
                                                {Vec3i(0, 1, 2)},
                                                {"c1"}}});
  document::applyEdit(doc, second);
  const document::Edit none = run(doc);
  EXPECT_TRUE(none.removals.empty());
  EXPECT_EQ(none.additions.size(), 1U);
}

// The junction of a joined spline with an old curve's end point `p` (tangent `d` there, along the
// old curve): the spline's interior knot nearest `p`, the distance to it, and the worst angle
// between the spline's left and right derivatives there and the old tangent (either way round).
struct Junction {
  double gap = std::numeric_limits<double>::infinity();
  double angle = std::numeric_limits<double>::infinity();
};
Junction junctionAt(const geometry::BSpline3& c, const Vec3& p, const Vec3& d) {
  Junction j;
  const double eps = 1e-9 * (c.endParameter() - c.startParameter());
  for (double k : c.knots) {
    if (!(k > c.startParameter() && k < c.endParameter()) ||
        !((c.evaluate(k) - p).norm() < j.gap)) {
      continue;
    }
    j.gap = (c.evaluate(k) - p).norm();
    const auto angle = [](const Vec3& a, const Vec3& b) {
      return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0));
    };
    const Vec3 left = c.derivative(k - eps);
    const Vec3 right = c.derivative(k + eps);
    j.angle = std::max({angle(left, right), angle(left, d), angle(right, d)});
  }
  return j;
}

// The end (or start) point of a curve's spline and its tangent there.
std::pair<Vec3, Vec3> endOf(const document::Curve& c, bool atEnd) {
  const geometry::BSpline3& s = splineOf(c);
  const double t = atEnd ? s.endParameter() : s.startParameter();
  return {s.evaluate(t), s.derivative(t)};
}

session::CommandEvent command(const std::string& name, double atMs) {
  return session::CommandEvent{name, nlohmann::json::object(), atMs};
}

// A session with c1, the arc from `from` to `to`, drawn at 1000 ms and dried by a tap at 3000 ms.
session::Session withDryArc(double from, double to) {
  session::Session s = groundSession();
  s.apply(inkStrokeEvent(arc(from, to), 0.5, 1, 1000.0));
  s.apply(command("ink_dry", 3000.0));
  return s;
}

TEST(Connection, ANewCurveStaysWetAndRefinableAndConnectsWhenItSettles) {
  session::Session s = withDryArc(0.0, 0.5);
  const document::Document dryFirst = s.document();
  const auto [end, tangent] = endOf(dryFirst.layers[0].curves[0], true);
  // A stroke from c1's end on along the circle (1.28 s long): a new curve, wet, naming c1.
  s.apply(inkStrokeEvent(arc(0.5, 1.0), 0.5, 2, 9000.0));
  s.document().validate();
  ASSERT_EQ(s.document().curveCount(), 2U);
  const auto* wet = s.document().toolState.get<WetCurve>(kWetCurveKey);
  ASSERT_NE(wet, nullptr);
  EXPECT_EQ(wet->curve, "c2");
  EXPECT_EQ(wet->connectable, std::vector<document::Id>{"c1"});
  // A second stroke along it before it dries (2.5 s < 1.28 + 1.5 s) averages with it: no
  // oversketch, c2 still wet, refined from two strokes.
  s.apply(inkStrokeEvent(arc(0.5, 1.0), 0.5, 3, 11500.0));
  s.document().validate();
  ASSERT_EQ(s.document().curveCount(), 2U);
  wet = s.document().toolState.get<WetCurve>(kWetCurveKey);
  ASSERT_NE(wet, nullptr);
  EXPECT_EQ(wet->estimate.strokeCount, 2);
  EXPECT_EQ(s.document().findCurve("c2")->strokes.size(), 2U);
  EXPECT_EQ(s.document().layers[0].curves[0], dryFirst.layers[0].curves[0]);  // not yet joined
  const document::Document refined = s.document();
  // It dries by time (2 x 2.5 s after the second stroke's end): the next event, long after,
  // finds it settled and connected.
  s.apply(inkStrokeEvent(arc(0.0, 1.0, [](double) { return 0.6; }), 0.5, 4, 30000.0));
  s.document().validate();
  ASSERT_EQ(s.document().curveCount(), 2U);  // the joined c1 and the new c3
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_EQ(c.id, "c1");
  EXPECT_EQ(c.strokes.size(), 3U);  // c1's stroke and both of c2's
  EXPECT_EQ(s.document().findCurve("c2"), nullptr);
  EXPECT_EQ(s.document().layers[0].curves[1].id, "c3");
  EXPECT_NE(s.timings().back().outcome.detail.find("settled: connected c2 to c1"),
            std::string::npos);
  const std::vector<Vec3> truth = arc(0.0, 1.0, {}, 400);
  EXPECT_LT(farthestFrom(c.points, truth), 2.0 * pixel());
  EXPECT_LT(farthestFrom(truth, c.points), 2.0 * pixel());
  // C1 at the join, numerically, and at every knot.
  const Junction j = junctionAt(splineOf(c), end, tangent);
  EXPECT_LT(j.gap, 1e-9);
  EXPECT_LT(j.angle, 1e-4);
  EXPECT_LT(knotGaps(splineOf(c)).angle, 1e-5);
  EXPECT_LT(knotGaps(splineOf(c)).speed, 1e-5);
  // Undo: the stroke c3 goes (the connection stays); again: the unconnected result, dry, two
  // strokes; again: before c2's second stroke.
  s.apply(command("undo", 31000.0));
  ASSERT_EQ(s.document().curveCount(), 1U);
  const document::Document connected = s.document();
  s.apply(command("undo", 31100.0));
  s.document().validate();
  ASSERT_EQ(s.document().curveCount(), 2U);
  EXPECT_EQ(s.document().toolState.find(kWetCurveKey), nullptr);  // dry: nothing to connect again
  EXPECT_EQ(s.document().findCurve("c2")->data.get<StrokeCurves>(kStrokeCurvesKey), nullptr);
  EXPECT_EQ(s.document().findCurve("c2")->points, refined.findCurve("c2")->points);
  EXPECT_EQ(s.document().layers[0].curves[0], dryFirst.layers[0].curves[0]);
  const document::Document unconnected = s.document();
  s.apply(command("undo", 31200.0));
  EXPECT_EQ(s.document().findCurve("c2")->strokes.size(), 1U);
  // Redo twice: the unconnected result, then the connection.
  s.apply(command("redo", 31300.0));
  EXPECT_EQ(s.document(), unconnected);
  s.apply(command("redo", 31400.0));
  EXPECT_EQ(s.document(), connected);
  // A stroke after the unconnected result does not connect it again.
  s.apply(command("undo", 31500.0));
  s.apply(inkStrokeEvent(arc(0.0, 1.0, [](double) { return 0.6; }), 0.5, 5, 40000.0));
  EXPECT_EQ(s.document().curveCount(), 3U);
  s.document().validate();
  // Replay: the model is a function of the events.
  session::Session r = withDryArc(0.0, 0.5);
  for (std::size_t i = 3; i < s.events().size(); ++i) {
    r.apply(s.events()[i]);
  }
  EXPECT_EQ(r.document(), s.document());
}

TEST(Connection, OneRollBackGivesTheUnconnectedResultASecondTheStateBeforeTheCurve) {
  for (const bool tap : {false, true}) {
    SCOPED_TRACE(tap ? "dried by a tap" : "dried by time");
    session::Session s = withDryArc(0.0, 0.5);
    const document::Document before = s.document();
    s.apply(inkStrokeEvent(arc(0.5, 1.0), 0.5, 2, 9000.0));
    const document::Document unconnectedWet = s.document();
    if (tap) {
      s.apply(command("ink_dry", 10500.0));  // a tap dries at once
      ASSERT_EQ(s.document().curveCount(), 1U);
    }
    // Long after: the undo finds the curve settled (connected), and gives the unconnected result.
    s.apply(command("undo", 20000.0));
    s.document().validate();
    ASSERT_EQ(s.document().curveCount(), 2U);
    EXPECT_EQ(s.document().toolState.find(kWetCurveKey), nullptr);
    EXPECT_EQ(s.document().findCurve("c2")->points, unconnectedWet.findCurve("c2")->points);
    EXPECT_EQ(s.document().findCurve("c2")->data.get<StrokeCurves>(kStrokeCurvesKey), nullptr);
    s.apply(command("undo", 20100.0));
    EXPECT_EQ(s.document().layers, before.layers);  // before the curve (ids are never reused)
    EXPECT_EQ(s.document().toolState, before.toolState);
    s.apply(command("redo", 20200.0));
    s.apply(command("redo", 20300.0));
    ASSERT_EQ(s.document().curveCount(), 1U);
    EXPECT_EQ(s.document().layers[0].curves[0].strokes.size(), 2U);
    s.document().validate();
  }
}

// Tool "fussy": a stroke dries the wet curve (as a tap does), and fails when nothing is wet.
class FussyTool final : public Tool {
 public:
  std::string_view name() const override { return "fussy"; }
  std::vector<std::string> optionNames() const override { return {}; }
  OptionsPtr parseOptions(const json::JsonReader& /*options*/) const override {
    return std::make_shared<ToolOptions>();
  }
  document::Edit apply(const ToolContext& context, const ToolRequest& /*request*/,
                       StageTimes& /*stages*/) const override {
    if (context.document.toolState.find(kWetCurveKey) == nullptr) {
      throw InputError("fussy: expected a wet curve, found none");
    }
    return dryWetCurve(context.document);
  }
};

TEST(Connection, AnEventThatFailsAfterTheCurveSettledLeavesTheSessionAsItWas) {
  auto registry = std::make_shared<ToolRegistry>();
  registry->add(std::make_unique<InkTool>());
  registry->add(std::make_unique<FussyTool>());
  session::Session s(session::SceneSpec{}, {}, registry);
  s.apply(session::CameraEvent{kCamera, 0.0});
  s.apply(inkStrokeEvent(arc(0.0, 0.5), 0.5, 1, 1000.0));
  s.apply(command("ink_dry", 3000.0));
  s.apply(inkStrokeEvent(arc(0.5, 1.0), 0.5, 2, 9000.0));
  const document::Document before = s.document();
  const std::size_t events = s.events().size();
  // The fussy stroke dries c2, which settles (connects) first; made again for the settled
  // document, the stroke fails: the settling is taken back.
  session::StrokeEvent fussy = inkStrokeEvent(arc(0.2, 0.3), 0.0, 3, 9500.0);
  fussy.tool = "fussy";
  fussy.options = nlohmann::json::object();
  EXPECT_THROW(s.apply(fussy), InputError);
  EXPECT_EQ(s.document(), before);
  EXPECT_EQ(s.events().size(), events);
  // The undo steps are as they were: c2's step still makes it wet.
  s.apply(command("undo", 9600.0));
  EXPECT_EQ(s.document().curveCount(), 1U);
  s.apply(command("redo", 9700.0));
  EXPECT_EQ(s.document(), before);
  ASSERT_NE(s.document().toolState.get<WetCurve>(kWetCurveKey), nullptr);
  // It still settles when it dries.
  s.apply(command("ink_dry", 9800.0));
  EXPECT_EQ(s.document().curveCount(), 1U);
  s.document().validate();
}

TEST(Connection, ANewCurveEndingTangentiallyAtACurvesEndConnects) {
  struct Case {
    const char* name;
    double from, to;  // the dry curve c1
    double drawFrom, drawTo;
    bool reversed;   // the new stroke drawn back to front
    bool joinAtEnd;  // where the new curve meets c1: its end (else its start)
  };
  for (const Case& k : {Case{"into c1's start", 0.5, 1.0, 0.0, 0.5, false, false},
                        Case{"into c1's end", 0.0, 0.5, 0.5, 1.0, true, true}}) {
    SCOPED_TRACE(k.name);
    session::Session s = withDryArc(k.from, k.to);
    const document::Curve old = s.document().layers[0].curves[0];
    const auto [p, d] = endOf(old, k.joinAtEnd);
    const auto [far, farD] = endOf(old, !k.joinAtEnd);
    s.apply(inkStrokeEvent(arc(k.drawFrom, k.drawTo), 0.5, 2, 9000.0, k.reversed));
    ASSERT_EQ(s.document().curveCount(), 2U);  // wet, not yet connected
    EXPECT_EQ(s.document().toolState.get<WetCurve>(kWetCurveKey)->connectable,
              std::vector<document::Id>{"c1"});
    s.apply(command("ink_dry", 9500.0));
    s.document().validate();
    ASSERT_EQ(s.document().curveCount(), 1U);
    const document::Curve& c = s.document().layers[0].curves[0];
    EXPECT_EQ(c.id, "c1");
    // c1 keeps its direction: its other end is where it was.
    const geometry::BSpline3& spline = splineOf(c);
    const Vec3 kept =
        spline.evaluate(k.joinAtEnd ? spline.startParameter() : spline.endParameter());
    EXPECT_LT((kept - far).norm(), 1e-9);
    const Junction j = junctionAt(spline, p, d);
    EXPECT_LT(j.gap, 1e-9);
    EXPECT_LT(j.angle, 1e-4);
    EXPECT_LT(knotGaps(spline).angle, 1e-5);
    const std::vector<Vec3> truth = arc(0.0, 1.0, {}, 400);
    EXPECT_LT(farthestFrom(c.points, truth), 2.0 * pixel());
    EXPECT_LT(farthestFrom(truth, c.points), 2.0 * pixel());
  }
}

TEST(Connection, ANewCurveStartingAndEndingAtCurveEndsJoinsBoth) {
  for (const bool reversed : {false, true}) {
    SCOPED_TRACE(reversed ? "drawn back to front" : "drawn front to back");
    session::Session s = groundSession();
    s.apply(inkStrokeEvent(arc(0.0, 0.3), 0.5, 1, 1000.0));
    s.apply(inkStrokeEvent(arc(0.7, 1.0), 0.5, 2, 5000.0));  // c1 dries (another place)
    s.apply(command("ink_dry", 7000.0));
    const document::Curve c1 = *s.document().findCurve("c1");
    const document::Curve c2 = *s.document().findCurve("c2");
    // The gap between them, drawn tangent to both.
    s.apply(inkStrokeEvent(arc(0.3, 0.7), 0.5, 3, 9000.0, reversed));
    ASSERT_EQ(s.document().curveCount(), 3U);
    std::vector<document::Id> named =
        s.document().toolState.get<WetCurve>(kWetCurveKey)->connectable;
    std::sort(named.begin(), named.end());
    EXPECT_EQ(named, (std::vector<document::Id>{"c1", "c2"}));
    s.apply(command("ink_dry", 9500.0));
    s.document().validate();
    ASSERT_EQ(s.document().curveCount(), 1U);
    const document::Curve& c = s.document().layers[0].curves[0];
    EXPECT_EQ(c.id, "c1");  // the curve it starts with keeps its id, whichever way it was drawn
    EXPECT_EQ(c.strokes.size(), 3U);
    const geometry::BSpline3& spline = splineOf(c);
    EXPECT_LT((spline.evaluate(spline.startParameter()) - endOf(c1, false).first).norm(), 1e-9);
    EXPECT_LT((spline.evaluate(spline.endParameter()) - endOf(c2, true).first).norm(), 1e-9);
    for (const auto& [p, d] : {endOf(c1, true), endOf(c2, false)}) {
      const Junction j = junctionAt(spline, p, d);
      EXPECT_LT(j.gap, 1e-9);
      EXPECT_LT(j.angle, 1e-4);
    }
    EXPECT_LT(knotGaps(spline).angle, 1e-5);
    const std::vector<Vec3> truth = arc(0.0, 1.0, {}, 400);
    EXPECT_LT(farthestFrom(c.points, truth), 2.0 * pixel());
    EXPECT_LT(farthestFrom(truth, c.points), 2.0 * pixel());
    // One undo: the three curves, unconnected and dry.
    s.apply(command("undo", 9600.0));
    EXPECT_EQ(s.document().curveCount(), 3U);
    EXPECT_EQ(s.document().toolState.find(kWetCurveKey), nullptr);
    s.document().validate();
  }
}

TEST(Connection, StartingAtTheCurvesStartOrAcrossItsEnd) {
  session::Session s = groundSession();
  s.apply(inkStrokeEvent(arc(0.5, 1.0), 0.5, 1, std::nullopt));
  // From the start of c1 backwards along the circle: connects at its start; c1 keeps its way.
  const geometry::BSpline3& first = splineOf(s.document().layers[0].curves[0]);
  const Vec3 end = first.evaluate(first.endParameter());
  s.apply(inkStrokeEvent(arc(0.0, 0.5), 0.5, 2, std::nullopt, true));
  ASSERT_EQ(s.document().curveCount(), 1U);
  const document::Curve& c = s.document().layers[0].curves[0];
  EXPECT_LT((splineOf(c).evaluate(splineOf(c).endParameter()) - end).norm(), 1e-9);
  EXPECT_LT(farthestFrom(arc(0.0, 1.0, {}, 400), c.points), 2.0 * pixel());
  EXPECT_LT(knotGaps(splineOf(c)).angle, 1e-5);
  // A stroke leaving the end at a right angle does not connect.
  const Vec3 p = c.points.back();
  std::vector<Vec3> away;
  for (int i = 0; i < 80; ++i) {
    away.emplace_back(p + 0.005 * i * kCamera.trueUp());
  }
  s.apply(inkStrokeEvent(away, 0.3, 3, std::nullopt));
  EXPECT_EQ(s.document().curveCount(), 2U);
  s.document().validate();
}

TEST(CurveJoin, DecisionsInPixels) {
  // A straight curve from (100, 400) to (700, 400), parameter = x.
  SeenCurve line;
  for (int x = 100; x <= 700; x += 2) {
    line.pixels.emplace_back(x, 400.0);
    line.parameters.push_back(x);
  }
  const auto straight = [](Vec2 a, Vec2 b) {
    std::vector<Vec2> out;
    for (int i = 0; i <= 100; ++i) {
      out.emplace_back(a + (b - a) * i / 100.0);
    }
    return out;
  };
  // Along the middle, 5 px off: an oversketch with junctions near x = 200 and 500.
  std::optional<StrokeJoin> j = findStrokeJoin(straight({200, 405}, {500, 405}), {line});
  ASSERT_TRUE(j);
  ASSERT_TRUE(j->head && j->tail);
  EXPECT_NEAR(j->head->parameter, 200.0, 1.0);
  EXPECT_NEAR(j->tail->parameter, 500.0, 1.0);
  EXPECT_FALSE(j->reverseStroke);
  // Back to front: the same, reversed.
  j = findStrokeJoin(straight({500, 405}, {200, 405}), {line});
  ASSERT_TRUE(j);
  EXPECT_TRUE(j->reverseStroke);
  EXPECT_NEAR(j->head->parameter, 200.0, 1.0);
  // Past the end: extends (no tail).
  j = findStrokeJoin(straight({600, 403}, {800, 403}), {line});
  ASSERT_TRUE(j);
  EXPECT_TRUE(j->head && !j->tail);
  // Across, or along but 20 px off: nothing.
  EXPECT_FALSE(findStrokeJoin(straight({400, 300}, {400, 500}), {line}));
  EXPECT_FALSE(findStrokeJoin(straight({200, 420}, {500, 420}), {line}));
  // Starting at the end and going on: no oversketch, a connection.
  EXPECT_FALSE(findStrokeJoin(straight({702, 400}, {900, 410}), {line}));
  const std::optional<Connection> c = findConnection(straight({702, 400}, {900, 410}), {line});
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->atEnd);
  EXPECT_DOUBLE_EQ(c->parameter, 700.0);
  // Leaving at 45 degrees: no connection.
  EXPECT_FALSE(findConnection(straight({702, 400}, {900, 600}), {line}));
  // A curve connects at its start, its end, or both (two curves: a repair of them).
  std::optional<StrokeJoin> k = findCurveConnection(straight({702, 400}, {900, 410}), {line});
  ASSERT_TRUE(k);
  EXPECT_TRUE(k->head && !k->tail && !k->reverseStroke && !k->repair);
  k = findCurveConnection(straight({0, 405}, {98, 400}), {line});  // into the line's start
  ASSERT_TRUE(k);
  EXPECT_TRUE(!k->head && k->tail && !k->reverseStroke);
  EXPECT_DOUBLE_EQ(k->tail->parameter, 100.0);
  k = findCurveConnection(straight({900, 410}, {702, 400}), {line});  // into its end, backwards
  ASSERT_TRUE(k);
  EXPECT_TRUE(k->head && !k->tail && k->reverseStroke);
  EXPECT_DOUBLE_EQ(k->head->parameter, 700.0);
  SeenCurve after;  // a second line from (900, 400) to (1500, 400)
  for (int x = 900; x <= 1500; x += 2) {
    after.pixels.emplace_back(x, 400.0);
    after.parameters.push_back(x);
  }
  for (const bool backwards : {false, true}) {
    k = findCurveConnection(
        backwards ? straight({898, 400}, {702, 400}) : straight({702, 400}, {898, 400}),
        {line, after});
    ASSERT_TRUE(k);
    EXPECT_TRUE(k->repair);
    EXPECT_EQ(k->target, 0U);  // the curve it starts with: the head, either way drawn
    ASSERT_TRUE(k->head && k->tail);
    EXPECT_EQ(k->head->curve, 0U);
    EXPECT_EQ(k->tail->curve, 1U);
    EXPECT_TRUE(k->head->forward && k->tail->forward);
    EXPECT_EQ(k->reverseStroke, backwards);
  }
  EXPECT_FALSE(findCurveConnection(straight({400, 300}, {400, 200}), {line}));
  // Degenerate input: nothing, no crash.
  EXPECT_FALSE(findStrokeJoin({{1, 1}, {1, 1}}, {line}));
  EXPECT_FALSE(findConnection({{1, 1}}, {line}));
  EXPECT_FALSE(findStrokeJoin(straight({200, 405}, {500, 405}), {SeenCurve{}}));
}

}  // namespace curve_join
}  // namespace
}  // namespace skein::tools::ink
