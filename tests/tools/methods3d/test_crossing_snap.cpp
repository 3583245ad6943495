// Snapping sketch-surface strokes to where existing curves cross the surface (crossing_snap.h):
// a known curve crossing the plane (or the extruded surface), and strokes of a known curve on the
// surface ending a few pixels off the crossing's image, replayed through Session::apply.

#include "methods3d_tool_test_util.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/tools/methods3d/crossing_snap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::tools::methods3d {
namespace {
// A namespace of its own: a unity batch (cmake/unity.cmake) compiles this file with other
// tests whose helpers have the same names.
namespace crossing_snap {

using namespace testing;
using view::testing::distanceTo;
using view::testing::perspectiveFrom;

// Looks at the origin from `direction` at 3.6 units (perspective, 40 degrees), 1280 x 800.
view::Camera nearPerspective(const Vec3& direction) {
  return view::Camera::lookAt(3.6 * direction.normalized(), Vec3::Zero(), Vec3::UnitY(), 40.0, 1280,
                              800);
}

// The curve that crosses the sketch surface: drawn with the plane tool (which projects every
// sample exactly) on the plane through `point` with `normal`, seen from `from`.
void addCrossingCurve(session::Session& s, const Curve3& f, const Vec3& point, const Vec3& normal,
                      const view::Camera& from) {
  s.apply(session::CameraEvent{from});
  s.apply(skein::testing::strokeThrough(
      skein::testing::projectAll(from, view::testing::sample3(f, 300)), "plane",
      skein::testing::planeOptions(point, normal)));
}

// The crossing curve for the plane z = 0: in the plane x = 0.2, from z = -0.5 to 0.5.
Curve3 crossingPlaneCurve() {
  return [](double u) {
    return Vec3(0.2, -0.35 + 0.6 * u, -0.5 + u + 0.1 * std::sin(std::numbers::pi * u));
  };
}

// Where a polyline crosses z = 0 (the first sign change, interpolated), computed here.
Vec3 crossingWithZ0(const Polyline3& poly) {
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const double a = poly[i].z();
    const double b = poly[i + 1].z();
    if ((a > 0.0) != (b > 0.0)) {
      return poly[i] + a / (a - b) * (poly[i + 1] - poly[i]);
    }
  }
  ADD_FAILURE() << "no crossing";
  return Vec3::Zero();
}

// A curve on z = 0 that ends (u = 1) at x, run backwards when `reversed`.
Curve3 curveEndingAt(const Vec3& x, bool reversed) {
  return [x, reversed](double v) {
    const double u = reversed ? 1.0 - v : v;
    const double w = 1.0 - u;
    return Vec3(x + Vec3(-0.75 * w + 0.12 * std::sin(std::numbers::pi * u),
                         -0.45 * w - 0.1 * std::sin(std::numbers::pi * u), 0.0));
  };
}

// The camera the strokes on z = 0 are drawn in (sketchability about 0.9).
view::Camera planeCamera() {
  return nearPerspective({1.0, 1.5, 4.5});
}

// A session with the crossing curve (when `withCurve`), then the plane camera.
session::Session planeSession(bool withCurve) {
  session::Session s = sessionWithCamera(planeCamera());
  if (withCurve) {
    addCrossingCurve(s, crossingPlaneCurve(), {0.2, 0, 0}, {1, 0, 0},
                     nearPerspective({4.0, 1.0, 1.5}));
    s.apply(session::CameraEvent{planeCamera()});
  }
  return s;
}

// The stroke of `f` in `camera`, every pixel moved by `offset`.
session::StrokeEvent shiftedStroke(const view::Camera& camera, const Curve3& f, const Vec2& offset,
                                   const std::string& tool, const nlohmann::json& options) {
  geometry::Polyline2 px = view::testing::strokeOf(camera, f, 300);
  std::vector<Vec2> pixels;
  for (const Vec2& p : px) {
    pixels.emplace_back(p + offset);
  }
  return skein::testing::strokeThrough(pixels, tool, options);
}

const document::Curve& newest(const session::Session& s) {
  return s.document().layers[0].curves.back();
}

Vec3 splineEnd(const document::Curve& c, bool start) {
  const auto* spline = c.data.get<ink::WorldSpline>(ink::kSplineKey);
  EXPECT_NE(spline, nullptr);
  if (spline == nullptr) {
    return Vec3::Zero();
  }
  return spline->spline.evaluate(start ? spline->spline.startParameter()
                                       : spline->spline.endParameter());
}

TEST(CrossingSnap, AStrokeEndingFivePixelsOffTheCrossingEndsExactlyAtIt) {
  // The orthographic plane z = 0, and the plane tool's plane z = 0.
  for (const auto& [name, options] :
       {std::pair<std::string, nlohmann::json>{"ortho_plane",
                                               {{"axis", "z"}, {"point", {0, 0, 0}}}},
        std::pair<std::string, nlohmann::json>{
            "plane", skein::testing::planeOptions(Vec3::Zero(), Vec3::UnitZ())}}) {
    for (const bool reversed : {false, true}) {
      SCOPED_TRACE(name + (reversed ? ": stroke starting at the crossing"
                                    : ": stroke ending at the crossing"));
      session::Session s = planeSession(true);
      const document::Curve crossed = s.document().layers[0].curves[0];
      const Vec3 x = crossingWithZ0(crossed.points);
      // The marker the app draws is the crossing.
      const Tool& tool = s.tools().get(name);
      const std::vector<Vec3> markers =
          tool.markers(s.toolContext(), *parseToolOptions(tool, options));
      ASSERT_EQ(markers.size(), 1U);
      EXPECT_LT((markers[0] - x).norm(), 1e-12);

      const auto e =
          shiftedStroke(planeCamera(), curveEndingAt(x, reversed), {3.0, -4.0}, name, options);
      s.apply(e);
      s.document().validate();
      ASSERT_EQ(s.document().curveCount(), 2U);
      const document::Curve& c = newest(s);
      const Vec3& end = reversed ? c.points.front() : c.points.back();
      EXPECT_LT((end - x).norm(), 1e-9);
      EXPECT_LT((splineEnd(c, reversed) - x).norm(), 1e-9);
      for (const Vec3& p : c.points) {
        EXPECT_NEAR(p.z(), 0.0, 1e-9);  // still on the plane
      }
      const std::string& detail = s.timings().back().outcome.detail;
      EXPECT_NE(detail.find(std::string("snapped ") + (reversed ? "start" : "end")),
                std::string::npos)
          << detail;
      EXPECT_NE(detail.find(crossed.id), std::string::npos) << detail;

      // Away from the snapped end, the curve is the one drawn without the crossing curve.
      session::Session plain = planeSession(false);
      plain.apply(e);
      const document::Curve& u = newest(plain);
      ASSERT_EQ(u.points.size(), c.points.size());
      const double pull = ((reversed ? u.points.front() : u.points.back()) - x).norm();
      EXPECT_GT(pull, 1e-4);  // it did move
      std::size_t same = 0;
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        EXPECT_LE((c.points[i] - u.points[i]).norm(), pull * (1.0 + 1e-9));
        same += c.points[i] == u.points[i] ? 1 : 0;
      }
      EXPECT_GT(same, c.points.size() / 2);
    }
  }
}

TEST(CrossingSnap, ARefinedWetCurveKeepsItsSnappedEnd) {
  session::Session s = planeSession(true);
  const Vec3 x = crossingWithZ0(s.document().layers[0].curves[0].points);
  const nlohmann::json options = {{"axis", "z"}, {"point", {0, 0, 0}}};
  // Timed strokes: the second, along the middle of the wet curve, refines it.
  session::StrokeEvent first =
      shiftedStroke(planeCamera(), curveEndingAt(x, false), {3.0, -4.0}, "ortho_plane", options);
  first.atMs = 10000.0;
  s.apply(first);
  ASSERT_LT((newest(s).points.back() - x).norm(), 1e-9);
  const Curve3 whole = curveEndingAt(x, false);
  const Curve3 middle = [&whole](double u) { return whole(0.1 + 0.6 * u); };
  session::StrokeEvent second =
      shiftedStroke(planeCamera(), middle, {1.0, 1.0}, "ortho_plane", options);
  second.atMs = *first.atMs + first.stroke.points.back().timeMs + 300.0;
  s.apply(second);
  ASSERT_EQ(s.document().curveCount(), 2U);  // refined in place, not a new curve
  EXPECT_EQ(newest(s).strokes.size(), 2U);
  EXPECT_LT((newest(s).points.back() - x).norm(), 1e-9);
}

TEST(CrossingSnap, ThirtyPixelsOffOrFarAwayNothingChanges) {
  const Vec3 x = crossingWithZ0(planeSession(true).document().layers[0].curves[0].points);
  for (const Vec2& offset : {Vec2(18.0, -24.0), Vec2(-150.0, 90.0)}) {
    SCOPED_TRACE(offset.transpose());
    const auto e = shiftedStroke(planeCamera(), curveEndingAt(x, false), offset, "ortho_plane",
                                 {{"axis", "z"}, {"point", {0, 0, 0}}});
    session::Session s = planeSession(true);
    s.apply(e);
    session::Session plain = planeSession(false);
    plain.apply(e);
    const document::Curve& c = newest(s);
    const document::Curve& u = newest(plain);
    EXPECT_EQ(c.points, u.points);
    EXPECT_EQ(c.data, u.data);
    EXPECT_GT((c.points.back() - x).norm(), 1e-3);
    EXPECT_EQ(s.timings().back().outcome.detail.find("snapped"), std::string::npos);
  }
}

TEST(CrossingSnap, TheLiveStrokeMarksTheCrossingsAndEqualsReplay) {
  session::Session live = planeSession(true);
  session::Session replayed = planeSession(true);
  const Vec3 x = crossingWithZ0(live.document().layers[0].curves[0].points);
  const auto e = shiftedStroke(planeCamera(), curveEndingAt(x, false), {2.0, 2.0}, "ortho_plane",
                               {{"axis", "z"}, {"point", {0, 0, 0}}});
  const auto op = live.beginStroke(e, live.camera());
  op->extend(std::span(e.stroke.points).first(3));
  ASSERT_EQ(op->preview().markers.size(), 1U);
  EXPECT_LT((op->preview().markers[0] - x).norm(), 1e-12);
  session::Session fresh = planeSession(true);
  expectLiveEqualsReplay(fresh, replayed, e);
  EXPECT_LT((newest(fresh).points.back() - x).norm(), 1e-9);
}

// The generator of the extrusion: an arc of radius 0.8 in y = 0.
Curve3 generatorArc() {
  return [](double u) {
    const double a = 0.2 + 1.8 * u;
    return Vec3(0.8 * std::cos(a), 0.0, 0.8 * std::sin(a));
  };
}

// The curve crossing the arc's extrusion along y: in the plane z = 0.4, from inside to outside.
Curve3 crossingExtrusionCurve() {
  return [](double u) {
    return Vec3(0.3 + 0.8 * u, 0.25 + 0.1 * std::sin(std::numbers::pi * u), 0.4);
  };
}

// Distance from p to the extruded surface of `generator` along y: in the xz plane, to the
// generator's polyline.
double distanceToExtrusion(const Vec3& p, const Polyline3& generator) {
  Polyline3 flat;
  for (const Vec3& g : generator) {
    flat.emplace_back(g.x(), 0.0, g.z());
  }
  return distanceTo(Vec3(p.x(), 0.0, p.z()), flat);
}

TEST(CrossingSnap, ExtrudedSurfaceStrokesSnapAndStayOnTheSurface) {
  const view::Camera camera = nearPerspective({3.5, 2.0, 5.0});
  for (const double px : {5.0, 30.0}) {
    SCOPED_TRACE(px);
    session::Session s = sessionWithCamera(perspectiveFrom({1.0, 4.0, 3.0}));
    addCrossingCurve(s, generatorArc(), {0, 0, 0}, {0, 1, 0}, perspectiveFrom({1.0, 4.0, 3.0}));
    addCrossingCurve(s, crossingExtrusionCurve(), {0, 0, 0.4}, {0, 0, 1},
                     nearPerspective({0.5, 0.6, 4.0}));
    s.apply(session::CameraEvent{camera});
    const document::Curve generator = s.document().layers[0].curves[0];
    const document::Curve crossed = s.document().layers[0].curves[1];
    const Tool& tool = s.tools().get("ortho_extrude");
    const nlohmann::json options = {{"curve", generator.id}, {"axis", "y"}};
    const std::vector<Vec3> markers =
        tool.markers(s.toolContext(), *parseToolOptions(tool, options));
    ASSERT_EQ(markers.size(), 1U);
    const Vec3 x = markers[0];
    // The marker lies on the crossed curve and on the surface (checked here independently).
    EXPECT_LT(distanceTo(x, crossed.points), 1e-9);
    EXPECT_LT(distanceToExtrusion(x, generator.points), 1e-9);
    // A curve on the exact cylinder ending at the crossing's angle and height.
    const double a1 = std::atan2(x.z(), x.x());
    const Curve3 onSurface = [a1, h1 = x.y()](double u) {
      const double a = 1.4 + (a1 - 1.4) * u;
      const double h = 0.7 * (1.0 - u) + h1 * u + 0.05 * std::sin(std::numbers::pi * u);
      return Vec3(0.8 * std::cos(a), h, 0.8 * std::sin(a));
    };
    const auto e = shiftedStroke(camera, onSurface, px * Vec2(0.6, 0.8), "ortho_extrude", options);
    s.apply(e);
    s.document().validate();
    const document::Curve& c = newest(s);
    for (const Vec3& p : c.points) {
      EXPECT_LT(distanceToExtrusion(p, generator.points), 1e-9);
    }
    // The generator runs along the new curve's own extrusion (both lie on the cylinder), part of
    // the way: no crossings from it there.
    for (const SurfaceCrossing& k : surfaceCrossings(
             s.document(), geometry::ExtrudedSurface::fromCurve(c.points, Vec3::UnitY()), c.id)) {
      EXPECT_NE(k.curve, generator.id) << k.point.transpose();
    }
    if (px < 12.0) {
      EXPECT_LT((c.points.back() - x).norm(), 1e-9);
      EXPECT_LT((splineEnd(c, false) - x).norm(), 1e-9);
      EXPECT_NE(s.timings().back().outcome.detail.find("snapped end"), std::string::npos);
    } else {
      EXPECT_GT((c.points.back() - x).norm(), 1e-3);
      EXPECT_EQ(s.timings().back().outcome.detail.find("snapped"), std::string::npos);
    }
  }
}

TEST(CrossingSnap, CurvesOnTheSurfaceHaveNoCrossings) {
  // Two curves drawn on z = 0 and one crossing it: only the crossing one is marked.
  session::Session s = planeSession(true);
  const Vec3 x = crossingWithZ0(s.document().layers[0].curves[0].points);
  s.apply(shiftedStroke(planeCamera(), curveEndingAt(x, false), {-150.0, 90.0}, "ortho_plane",
                        {{"axis", "z"}, {"point", {0, 0, 0}}}));
  s.apply(shiftedStroke(planeCamera(), curveEndingAt(x, false), {150.0, -60.0}, "ortho_plane",
                        {{"axis", "z"}, {"point", {0, 0, 0}}}));
  ASSERT_EQ(s.document().curveCount(), 3U);
  const std::vector<SurfaceCrossing> found =
      surfaceCrossings(s.document(), geometry::Plane{Vec3::Zero(), Vec3::UnitZ()});
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].curve, s.document().layers[0].curves[0].id);
}

}  // namespace crossing_snap
}  // namespace
}  // namespace skein::tools::methods3d
