// The auto tool's axis widget through the session, from plain "auto" strokes: a span on the
// global axes or a lasso then a span or flick on the selection's widget chooses a 3D method, and
// the design strokes after it land on that sketch surface (checked against the known 3D curve
// whose projection made the stroke); a scratch-out over the widget goes back to the default;
// after a view change a method below sketchability 0.2 falls back; a lasso over crossing curves
// tightens them to one point.
#include "skein/tools/gestures/auto_tool.h"
#include "skein/view/sketchability.h"
#include "skein/view/stroke_projection.h"

#include "tools/gestures/gesture_corpus.h"
#include "tools/methods3d/methods3d_tool_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skein::tools::gestures {
namespace {
// A namespace of its own: a unity batch (cmake/unity.cmake) compiles this file with other
// tests whose helpers have the same names.
namespace auto_methods {

using geometry::Axis;
using methods3d::testing::expectClean;
using methods3d::testing::expectLiveEqualsReplay;
using methods3d::testing::sessionWithCamera;
using view::testing::Curve3;

const view::Camera kCamera =
    view::Camera::lookAt({3, 2.5, 6}, {0, 0, 0}, {0, 1, 0}, 40.0, 1600, 1000);

// The tip pixel of an axis of a widget at p, without the widget code: 80 px of world length at
// p's depth (focal length h / (2 tan(fov / 2)) px), projected.
Vec2 tipPx(const view::Camera& camera, const Vec3& p, Axis axis) {
  const Vec3 forward = (camera.target - camera.eye).normalized();
  const double focal =
      camera.height / (2.0 * std::tan(0.5 * camera.fovYDeg * std::numbers::pi / 180.0));
  const double world = 80.0 * forward.dot(p - camera.eye) / focal;
  return camera.project(p + world * geometry::axisVector(axis)).head<2>();
}

Vec2 px(const view::Camera& camera, const Vec3& p) {
  return camera.project(p).head<2>();
}

// A straight stroke from a to b: a span (600 ms, minimum-jerk, drawn to a stop) or a flick
// (90 ms, speeding up to the end).
document::Stroke lineStroke(const Vec2& a, const Vec2& b, bool flick) {
  document::Stroke s;
  const int n = flick ? 12 : 60;
  const double duration = flick ? 90.0 : 600.0;
  for (int i = 0; i < n; ++i) {
    const double t = i / double(n - 1);
    const double f = flick ? t * t : t * t * t * (10 - 15 * t + 6 * t * t);
    s.points.push_back({a + f * (b - a), duration * t, 1.0});
  }
  return s;
}

// A span across the axes a and b of the widget at p: from beyond 60 % of one to beyond 60 % of
// the other.
document::Stroke spanAcross(const view::Camera& camera, const Vec3& p, Axis a, Axis b) {
  const Vec2 o = px(camera, p);
  const Vec2 pa = o + 0.6 * (tipPx(camera, p, a) - o);
  const Vec2 pb = o + 0.6 * (tipPx(camera, p, b) - o);
  return lineStroke(pa + 0.3 * (pa - pb), pb + 0.3 * (pb - pa), false);
}

// A gesture of the corpus (the first recorded-like stroke of the class), centred at `centre`.
document::Stroke gestureAt(const std::string& label, const Vec2& centre) {
  document::Stroke s = corpus::generateClass(label).front().stroke;
  Vec2 lo = s.points.front().position;
  Vec2 hi = lo;
  for (const auto& p : s.points) {
    lo = lo.cwiseMin(p.position);
    hi = hi.cwiseMax(p.position);
  }
  const Vec2 middle = 0.5 * (lo + hi);
  for (auto& p : s.points) {
    p.position += centre - middle;
  }
  return s;
}

session::StrokeEvent autoEvent(document::Stroke stroke, nlohmann::json options = {}) {
  session::StrokeEvent e;
  e.tool = "auto";
  e.options = options.is_null() ? nlohmann::json::object() : std::move(options);
  e.stroke = std::move(stroke);
  return e;
}

// The design stroke of curve f in `camera`, 200 samples 8 ms apart, for "auto".
session::StrokeEvent curveEvent(const view::Camera& camera, const Curve3& f,
                                nlohmann::json options = {}) {
  return methods3d::testing::strokeEvent(camera, f, 200, "auto", std::move(options));
}

const StrokeOutcome& lastOutcome(const session::Session& s) {
  return s.timings().back().outcome;
}

const Method* methodOf(const session::Session& s) {
  return s.document().toolState.get<Method>(kMethodKey);
}

const Selection* selectionOf(const session::Session& s) {
  return s.document().toolState.get<Selection>(kSelectionKey);
}

// The document's items and tool state (undo gives them back; ids are never reused, so the id
// counters stay ahead).
void expectSameModel(const document::Document& a, const document::Document& b) {
  EXPECT_EQ(a.layers, b.layers);
  EXPECT_EQ(a.toolState, b.toolState);
}

const document::Curve& newestCurve(const session::Session& s) {
  return s.document().layers.back().curves.back();
}

// A 2-unit arc in the plane z = 0, bowing up in y.
const Curve3 kArcZ0 = [](double u) -> Vec3 {
  return Vec3(-1.0 + 2.0 * u, 0.5 * std::sin(std::numbers::pi * u), 0.0);
};

// The phrase so far: a span on the global x and y axes (the plane z = 0 through the origin), the
// arc drawn on it (c1), a lasso on its top (the selection and its widget).
session::Session arcAndLasso() {
  session::Session s = sessionWithCamera(kCamera);
  s.apply(autoEvent(spanAcross(kCamera, Vec3::Zero(), Axis::X, Axis::Y)));
  s.apply(curveEvent(kCamera, kArcZ0));
  s.apply(autoEvent(gestureAt("lasso", px(kCamera, kArcZ0(0.5)))));
  return s;
}

TEST(AutoMethods, ASpanOnTheGlobalAxesPicksThePrincipalPlaneThroughTheOrigin) {
  session::Session s = sessionWithCamera(kCamera);
  s.apply(autoEvent(spanAcross(kCamera, Vec3::Zero(), Axis::X, Axis::Y)));
  EXPECT_EQ(lastOutcome(s).gesture, "span") << lastOutcome(s).detail;
  const Method* m = methodOf(s);
  ASSERT_NE(m, nullptr) << lastOutcome(s).detail;
  EXPECT_EQ(m->tool, "ortho_plane");
  EXPECT_EQ(m->options["axis"], "z");
  EXPECT_EQ(m->options["point"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(m->gesture, "span");
  EXPECT_EQ(m->camera, kCamera);
  EXPECT_NE(lastOutcome(s).detail.find("chose ortho_plane"), std::string::npos);
  // The design stroke after it lands on z = 0, made by the ortho_plane tool.
  s.apply(curveEvent(kCamera, kArcZ0));
  const document::Curve& c = newestCurve(s);
  EXPECT_EQ(c.tool, "ortho_plane");
  expectClean(c.points, kArcZ0);
  for (const Vec3& p : c.points) {
    EXPECT_NEAR(p.z(), 0.0, 1e-9);
  }
  EXPECT_NE(lastOutcome(s).detail.find("method ortho_plane"), std::string::npos)
      << lastOutcome(s).detail;
  s.document().validate();
  // A short straight stroke away from the global axes is still a design stroke (no lasso).
  s.apply(autoEvent(lineStroke({100, 900}, {200, 900}, false)));
  EXPECT_EQ(lastOutcome(s).gesture, "none");
}

TEST(AutoMethods, LassoSpanStrokeReplaysFromPlainAutoStrokes) {
  const auto run = [](bool check) {
    session::Session s = arcAndLasso();
    const Selection* sel = selectionOf(s);
    EXPECT_NE(sel, nullptr);
    if (sel == nullptr) {
      return std::pair{s.document(), Vec3(Vec3::Zero())};
    }
    EXPECT_EQ(sel->curve, "c1");
    EXPECT_LT((sel->point - kArcZ0(0.5)).norm(), 0.05);
    const Vec3 p = sel->point;
    // A span across the widget's y and z axes: the plane x = p.x.
    s.apply(autoEvent(spanAcross(kCamera, p, Axis::Y, Axis::Z)));
    EXPECT_EQ(lastOutcome(s).gesture, "span");
    const Method* m = methodOf(s);
    EXPECT_NE(m, nullptr) << lastOutcome(s).detail;
    if (m != nullptr) {
      EXPECT_EQ(m->tool, "ortho_plane");
      EXPECT_EQ(m->options["axis"], "x");
      EXPECT_EQ(m->options["point"], nlohmann::json({p.x(), p.y(), p.z()}));
    }
    // A known curve in that plane, drawn as its projection, comes back on it.
    const Curve3 truth = [p](double u) -> Vec3 {
      return Vec3(p.x(), p.y() + 0.2 + 0.6 * std::sin(std::numbers::pi * u), p.z() - 1.0 + 2.0 * u);
    };
    s.apply(curveEvent(kCamera, truth));
    const document::Curve& c = newestCurve(s);
    EXPECT_EQ(c.tool, "ortho_plane");
    if (check) {
      expectClean(c.points, truth);  // RMS < 0.5 % of its size
      for (const Vec3& q : c.points) {
        EXPECT_NEAR(q.x(), p.x(), 1e-9);
      }
    }
    s.document().validate();
    return std::pair{s.document(), p};
  };
  const auto [first, p] = run(true);
  EXPECT_EQ(first, run(false).first);  // a pure function of the strokes
  // Drawn live (the ortho_plane tool's incremental preview inside auto's operation) = replay.
  session::Session live = arcAndLasso();
  session::Session replayed = arcAndLasso();
  live.apply(autoEvent(spanAcross(kCamera, p, Axis::Y, Axis::Z)));
  replayed.apply(autoEvent(spanAcross(kCamera, p, Axis::Y, Axis::Z)));
  const Curve3 truth = [p = p](double u) -> Vec3 {
    return Vec3(p.x(), p.y() + 0.1 + 0.5 * std::sin(std::numbers::pi * u), p.z() - 0.8 + 1.6 * u);
  };
  expectLiveEqualsReplay(live, replayed, curveEvent(kCamera, truth));
  EXPECT_EQ(newestCurve(live).tool, "ortho_plane");
}

TEST(AutoMethods, LassoAxisFlickStrokeGoesOntoTheOrthographicExtrusion) {
  session::Session s = arcAndLasso();
  const Selection* sel = selectionOf(s);
  ASSERT_NE(sel, nullptr);
  const Vec3 p = sel->point;
  // A flick along the z axis' image, across the widget.
  const Vec2 o = px(kCamera, p);
  const Vec2 dz = (tipPx(kCamera, p, Axis::Z) - o).normalized();
  s.apply(autoEvent(lineStroke(o - 20.0 * dz, o + 50.0 * dz, true)));
  ASSERT_EQ(lastOutcome(s).gesture, "flick") << lastOutcome(s).detail;
  const Method* m = methodOf(s);
  ASSERT_NE(m, nullptr) << lastOutcome(s).detail;
  EXPECT_EQ(m->tool, "ortho_extrude");
  EXPECT_EQ(m->options["axis"], "z");
  EXPECT_EQ(m->options["curve"], "c1");
  // An S-curve (a straight one would be a span: the widget is shown) on the arc extruded along
  // z, on its right half, which the view crosses steeply.
  const Curve3 truth = [](double u) -> Vec3 {
    const double a = 0.55 + 0.4 * u;
    return kArcZ0(a) + Vec3(0, 0, 0.5 + 0.6 * u + 0.25 * std::sin(2.0 * std::numbers::pi * u));
  };
  s.apply(curveEvent(kCamera, truth));
  const document::Curve& c = newestCurve(s);
  EXPECT_EQ(c.tool, "ortho_extrude")
      << lastOutcome(s).detail << " curves " << s.document().curveCount();
  EXPECT_EQ(c.type, "extruded");
  expectClean(c.points, truth);
  s.document().validate();
}

TEST(AutoMethods, AFlickFromTheWidgetOriginPicksTheObliqueExtrusion) {
  session::Session s = arcAndLasso();
  const Selection* sel = selectionOf(s);
  ASSERT_NE(sel, nullptr);
  const Vec3 p = sel->point;
  const Vec2 o = px(kCamera, p);
  // Down and to the right on screen: off every axis' image by more than 20 degrees here.
  const Vec2 d = Vec2(1.0, 2.0).normalized();
  for (const Axis a : {Axis::X, Axis::Y, Axis::Z}) {
    const Vec2 ad = (tipPx(kCamera, p, a) - o).normalized();
    ASSERT_LT(std::abs(ad.dot(d)), std::cos(20.0 * std::numbers::pi / 180.0))
        << geometry::axisName(a);
  }
  s.apply(autoEvent(lineStroke(o, o + 60.0 * d, true)));
  ASSERT_EQ(lastOutcome(s).gesture, "flick");
  const Method* m = methodOf(s);
  ASSERT_NE(m, nullptr) << lastOutcome(s).detail;
  EXPECT_EQ(m->tool, "oblique_extrude");
  const Vec3 dir(m->options["direction"][0], m->options["direction"][1],
                 m->options["direction"][2]);
  // In the view plane, pointing down the screen.
  EXPECT_NEAR(dir.dot(kCamera.forward()), 0.0, 1e-9);
  EXPECT_GT((px(kCamera, p + 0.01 * dir) - o).normalized().dot(d), 0.9999);
  // Turn to see the surface better (it is edge-on from where the direction was drawn), then draw
  // a curve on it.
  const view::Camera side = view::Camera::lookAt({6, 2, 1}, {0, 0, 0}, {0, 1, 0}, 40, 1600, 1000);
  s.apply(session::CameraEvent{side});
  const Curve3 truth = [dir](double u) -> Vec3 {
    const double a = 0.2 + 0.6 * u;
    return kArcZ0(a) + (0.3 * std::sin(std::numbers::pi * u) - 0.4) * dir;
  };
  s.apply(curveEvent(side, truth));
  const document::Curve& c = newestCurve(s);
  EXPECT_EQ(c.tool, "oblique_extrude") << lastOutcome(s).detail;
  expectClean(c.points, truth);
}

TEST(AutoMethods, AScratchOutOverTheWidgetGoesBackToTheDefault) {
  session::Session s = arcAndLasso();
  const Vec3 p = selectionOf(s)->point;
  s.apply(autoEvent(spanAcross(kCamera, p, Axis::Y, Axis::Z)));
  ASSERT_NE(methodOf(s), nullptr);
  const document::Document before = s.document();
  s.apply(autoEvent(gestureAt("scratch_out", px(kCamera, p))));
  ASSERT_EQ(lastOutcome(s).gesture, "scratch_out");
  EXPECT_EQ(methodOf(s), nullptr);
  EXPECT_EQ(selectionOf(s), nullptr);
  EXPECT_EQ(s.document().curveCount(), 1U);  // the curve under the widget stays
  EXPECT_EQ(s.document().layers[0].curves[0], before.layers[0].curves[0]);
  EXPECT_NE(lastOutcome(s).detail.find("back to the default method"), std::string::npos);
  // The next design stroke is inked as without a method (on the view plane).
  const Curve3 f = [](double u) -> Vec3 {
    return Vec3(-0.8 + 1.6 * u, -0.6, 0.4 * std::sin(std::numbers::pi * u));
  };
  s.apply(curveEvent(kCamera, f));
  EXPECT_NE(newestCurve(s).tool, "ortho_plane");
  // With "method": "epipolar" the default is the first stroke of an epipolar pair.
  s.apply(curveEvent(kCamera, [](double u) -> Vec3 { return Vec3(-0.8 + 1.6 * u, 0.9, 0.0); },
                     {{"method", "epipolar"}}));
  EXPECT_NE(s.document().toolState.find(kAutoFirstKey), nullptr);
  // Undo brings the widget and its method back.
  s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
  s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
  s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
  expectSameModel(s.document(), before);
}

TEST(AutoMethods, AScratchOutOverTheGlobalAxesErasesTheirMethod) {
  session::Session s = sessionWithCamera(kCamera);
  s.apply(autoEvent(spanAcross(kCamera, Vec3::Zero(), Axis::X, Axis::Y)));
  ASSERT_NE(methodOf(s), nullptr);
  s.apply(autoEvent(gestureAt("scratch_out", px(kCamera, Vec3::Zero()))));
  ASSERT_EQ(lastOutcome(s).gesture, "scratch_out");
  EXPECT_EQ(methodOf(s), nullptr) << lastOutcome(s).detail;
}

// A camera 7 units from the origin whose view vector makes sin = a with the plane z = 0.
view::Camera grazing(double a) {
  return view::Camera::lookAt(7.0 * Vec3(std::sqrt(1.0 - a * a), 0.0, a), {0, 0, 0}, {0, 0, 1},
                              40.0, 1600, 1000);
}

TEST(AutoMethods, AfterAViewChangeAMethodBelowSketchability02FallsBack) {
  const Curve3 f = [](double u) -> Vec3 {
    return Vec3(0.5 * std::sin(std::numbers::pi * u), -1.0 + 2.0 * u, 0.0);
  };
  for (const double delta : {1e-9, -1e-9}) {
    session::Session s = sessionWithCamera(kCamera);
    s.apply(autoEvent(spanAcross(kCamera, Vec3::Zero(), Axis::X, Axis::Y)));  // z = 0
    const view::Camera view = grazing(0.2 + delta);
    const double sk =
        view::orthoPlaneSketchability(view, view::orthographicPlane(Vec3::Zero(), Axis::Z));
    ASSERT_EQ(sk > 0.2, delta > 0) << sk;
    s.apply(session::CameraEvent{view});
    const document::Document before = s.document();
    s.apply(curveEvent(view, f));
    const document::Curve& c = newestCurve(s);
    const std::string& detail = lastOutcome(s).detail;
    if (delta > 0) {  // just above: still the plane
      EXPECT_EQ(c.tool, "ortho_plane") << detail;
      for (const Vec3& q : c.points) {
        EXPECT_NEAR(q.z(), 0.0, 1e-9);
      }
      EXPECT_NE(methodOf(s), nullptr);
      EXPECT_NE(detail.find("sketchability 0.2000 after a view change"), std::string::npos)
          << detail;
    } else {  // just below: the default method, and the method is dropped
      EXPECT_NE(c.tool, "ortho_plane") << detail;
      EXPECT_EQ(methodOf(s), nullptr);
      EXPECT_NE(detail.find("falls back to the default method"), std::string::npos) << detail;
      s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
      expectSameModel(s.document(), before);  // one step brings the method back
    }
    s.document().validate();
  }
}

// Where the pixel polylines a and b first cross.
std::optional<Vec2> imageCrossing(const geometry::Polyline2& a, const geometry::Polyline2& b) {
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    for (std::size_t j = 0; j + 1 < b.size(); ++j) {
      const Vec2 r = a[i + 1] - a[i];
      const Vec2 q = b[j + 1] - b[j];
      const double den = r.x() * q.y() - r.y() * q.x();
      if (den == 0.0) {
        continue;
      }
      const Vec2 w = b[j] - a[i];
      const double t = (w.x() * q.y() - w.y() * q.x()) / den;
      const double u = (w.x() * r.y() - w.y() * r.x()) / den;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1) {
        return a[i] + t * r;
      }
    }
  }
  return std::nullopt;
}

// The polyline with every segment cut into n pieces.
Polyline3 subdivided(const Polyline3& p, int n) {
  Polyline3 out;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    for (int k = 0; k < n; ++k) {
      out.push_back(p[i] + (k / double(n)) * (p[i + 1] - p[i]));
    }
  }
  out.push_back(p.back());
  return out;
}

TEST(AutoMethods, ALassoOverCrossingCurvesTightensThemToOnePoint) {
  session::Session s = sessionWithCamera(kCamera);
  // Two curves on parallel planes (z = 0 and z = 0.1) whose images cross.
  const Curve3 a = [](double u) -> Vec3 {
    return Vec3(-1.0 + 2.0 * u, 0.3 * std::sin(std::numbers::pi * u), 0.0);
  };
  const Curve3 b = [](double u) -> Vec3 {
    return Vec3(0.1 + 0.2 * std::sin(std::numbers::pi * u), -0.8 + 1.6 * u, 0.1);
  };
  s.apply(methods3d::testing::strokeEvent(kCamera, a, 200, "ortho_plane", {{"axis", "z"}}));
  s.apply(methods3d::testing::strokeEvent(kCamera, b, 200, "ortho_plane",
                                          {{"axis", "z"}, {"point", {0, 0, 0.1}}}));
  ASSERT_EQ(s.document().curveCount(), 2U);
  const document::Document before = s.document();
  const Polyline3 ca = before.layers[0].curves[0].points;
  const Polyline3 cb = before.layers[0].curves[1].points;
  const std::optional<Vec2> x = imageCrossing(skein::testing::projectAll(kCamera, ca),
                                              skein::testing::projectAll(kCamera, cb));
  ASSERT_TRUE(x);
  s.apply(autoEvent(gestureAt("lasso", *x)));
  ASSERT_EQ(lastOutcome(s).gesture, "lasso");
  const Selection* sel = selectionOf(s);
  ASSERT_NE(sel, nullptr);
  ASSERT_EQ(sel->tightened, (std::vector<document::Id>{"c1", "c2"})) << lastOutcome(s).detail;
  const Vec3 t = sel->point;
  const Polyline3& na = s.document().layers[0].curves[0].points;
  const Polyline3& nb = s.document().layers[0].curves[1].points;
  // Both pass through the common point.
  EXPECT_LT(view::testing::distanceTo(t, na), 1e-9);
  EXPECT_LT(view::testing::distanceTo(t, nb), 1e-9);
  // It is the midpoint of the curves' closest points (brute force on the finely cut polylines
  // near the crossing's rays).
  const Polyline3 fa = subdivided(ca, 20);
  const Polyline3 fb = subdivided(cb, 20);
  double best = 1e9;
  Vec3 mid = Vec3::Zero();
  for (const Vec3& p : fa) {
    for (const Vec3& q : fb) {
      if ((p - q).norm() < best) {
        best = (p - q).norm();
        mid = 0.5 * (p + q);
      }
    }
  }
  EXPECT_LT((t - mid).norm(), 2e-3) << "closest distance " << best;
  EXPECT_GT(best, 0.05);  // they were apart (planes 0.1 apart, seen obliquely)
  // Far points are untouched, bit for bit; near ones moved, smoothly.
  std::size_t far = 0;
  const auto worstTurnDeg = [](const Polyline3& p) {
    double worst = 0.0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const Vec3 d0 = (p[i] - p[i - 1]).normalized();
      const Vec3 d1 = (p[i + 1] - p[i]).normalized();
      worst =
          std::max(worst, std::acos(std::clamp(d0.dot(d1), -1.0, 1.0)) * 180.0 / std::numbers::pi);
    }
    return worst;
  };
  for (const auto& [orig, now] : {std::pair{&ca, &na}, std::pair{&cb, &nb}}) {
    for (const Vec3& p : *orig) {
      if ((p - t).norm() > 0.5) {
        ++far;
        EXPECT_NE(std::find(now->begin(), now->end(), p), now->end());
      }
    }
    // No kink: the largest turn at a vertex grows by at most 5 degrees.
    EXPECT_LT(worstTurnDeg(*now), worstTurnDeg(*orig) + 5.0)
        << worstTurnDeg(*now) << " vs " << worstTurnDeg(*orig);
  }
  EXPECT_GE(far, 10U);
  s.document().validate();
  // One undo step.
  s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
  EXPECT_EQ(s.document(), before);
  s.apply(session::CommandEvent{"redo", nlohmann::json::object()});
  // A lasso over the junction again selects it and moves nothing.
  const std::vector<document::Layer> tightened = s.document().layers;
  s.apply(autoEvent(gestureAt("lasso", px(kCamera, t))));
  ASSERT_NE(selectionOf(s), nullptr);
  EXPECT_EQ(selectionOf(s)->tightened.size(), 2U) << lastOutcome(s).detail;
  EXPECT_LT((selectionOf(s)->point - t).norm(), 1e-12);
  EXPECT_EQ(s.document().layers, tightened);
  // The widget at the tightened point offers only orthographic planes: a flick is ignored.
  const Vec2 o = px(kCamera, t);
  const Vec2 dz = (tipPx(kCamera, t, Axis::Z) - o).normalized();
  s.apply(autoEvent(lineStroke(o - 20.0 * dz, o + 50.0 * dz, true)));
  EXPECT_EQ(lastOutcome(s).gesture, "flick");
  EXPECT_EQ(methodOf(s), nullptr);
  EXPECT_NE(lastOutcome(s).detail.find("only orthographic planes"), std::string::npos)
      << lastOutcome(s).detail;
  s.apply(autoEvent(spanAcross(kCamera, t, Axis::X, Axis::Z)));
  ASSERT_NE(methodOf(s), nullptr) << lastOutcome(s).detail;
  EXPECT_EQ(methodOf(s)->options["axis"], "y");
  EXPECT_EQ(methodOf(s)->options["point"], nlohmann::json({t.x(), t.y(), t.z()}));
}

}  // namespace auto_methods
}  // namespace
}  // namespace skein::tools::gestures
