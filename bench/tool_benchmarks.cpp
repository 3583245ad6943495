#include "tool_benchmarks.h"

#include "gate_case.h"

#include "skein/session/auto_tumble_events.h"
#include "skein/session/session.h"
#include "skein/tools/gestures/axis_widget.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <exception>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>

namespace skein::bench {
namespace {

const view::Camera kCamera = view::Camera::lookAt({1, 2, 5}, {0, 0, 0}, {0, 1, 0}, 40, 1600, 1000);

session::SceneSpec sphereScene() {
  session::SceneSpec scene;
  scene.layers.push_back({"base", {{"builtin:sphere", {{"radius", 1.0}}, Mat4::Identity()}}});
  return scene;
}

// A wavy stroke of n samples across the lower half of the view, 4 ms apart.
session::StrokeEvent wavyStroke(const std::string& tool, const nlohmann::json& options, int n) {
  session::StrokeEvent e;
  e.tool = tool;
  e.options = options;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    e.stroke.points.push_back(
        {{300 + 1000 * s, 700 + 60 * std::sin(3 * std::numbers::pi * s)}, 4.0 * i, 1.0});
  }
  return e;
}

void registerStroke(const std::string& tool, const nlohmann::json& options, int samples) {
  const std::string name = "Stroke/" + tool + "/";
  benchmark::RegisterBenchmark((name + "apply/" + std::to_string(samples)).c_str(),
                               [tool, options, samples](benchmark::State& state) {
                                 session::Session s(sphereScene());
                                 s.apply(session::CameraEvent{kCamera});
                                 const session::StrokeEvent e = wavyStroke(tool, options, samples);
                                 for (auto _ : state) {
                                   s.apply(e);
                                   state.PauseTiming();
                                   s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
                                   state.ResumeTiming();
                                 }
                               })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark((name + "live/" + std::to_string(samples)).c_str(),
                               [tool, options, samples](benchmark::State& state) {
                                 session::Session s(sphereScene());
                                 s.apply(session::CameraEvent{kCamera});
                                 const session::StrokeEvent e = wavyStroke(tool, options, samples);
                                 for (auto _ : state) {
                                   const auto live = s.beginStroke(e, kCamera);
                                   for (const document::StrokePoint& p : e.stroke.points) {
                                     live->extend(std::span(&p, 1));
                                     benchmark::DoNotOptimize(live->preview());
                                   }
                                   s.apply(live->event(), live.get());
                                   state.PauseTiming();
                                   s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
                                   state.ResumeTiming();
                                 }
                               })
      ->Unit(benchmark::kMillisecond);
}

// An oversketch: a dry ink curve (the wavy stroke), then a stroke of n samples over its middle
// half, 20 px off in its middle; each run applies the stroke and undoes it.
void registerOversketch(int samples) {
  benchmark::RegisterBenchmark(
      ("Stroke/ink/oversketch/" + std::to_string(samples)).c_str(),
      [samples](benchmark::State& state) {
        session::Session s(sphereScene());
        s.apply(session::CameraEvent{kCamera});
        s.apply(wavyStroke("ink", nlohmann::json::object(), 500));
        session::StrokeEvent e;
        e.tool = "ink";
        for (int i = 0; i < samples; ++i) {
          const double u = static_cast<double>(i) / (samples - 1);
          const double x = 0.25 + 0.5 * u;
          const double bump = 20.0 * std::pow(std::sin(std::numbers::pi * u), 2.0);
          e.stroke.points.push_back(
              {{300 + 1000 * x, 700 + 60 * std::sin(3 * std::numbers::pi * x) - bump},
               4.0 * i,
               1.0});
        }
        for (auto _ : state) {
          s.apply(e);
          state.PauseTiming();
          if (s.document().curveCount() != 1) {
            state.SkipWithError("the stroke did not oversketch the curve");
            break;
          }
          s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
          state.ResumeTiming();
        }
      })
      ->Unit(benchmark::kMillisecond);
}

// A stroke of n samples along a 3D curve f(u), u in [0, 1], as `camera` sees it, 4 ms apart.
session::StrokeEvent strokeAlong(const view::Camera& camera, const std::string& tool,
                                 const std::function<Vec3(double)>& f, int n) {
  session::StrokeEvent e;
  e.tool = tool;
  e.options = nlohmann::json::object();
  for (int i = 0; i < n; ++i) {
    const Vec3 p = f(static_cast<double>(i) / (n - 1));
    e.stroke.points.push_back({camera.project(p).head<2>(), 4.0 * i, 1.0});
  }
  return e;
}

// Applies `e` after `setUp` in each run, then undoes it (the undo is not timed); fails the
// benchmark when the stroke is refused.
void registerAfter(const std::string& name, const std::function<void(session::Session&)>& setUp,
                   const session::StrokeEvent& e) {
  benchmark::RegisterBenchmark(name.c_str(), [setUp, e](benchmark::State& state) {
    session::Session s(sphereScene());
    s.apply(session::CameraEvent{kCamera});
    setUp(s);
    for (auto _ : state) {
      try {
        s.apply(e);
      } catch (const std::exception& error) {
        state.SkipWithError(error.what());
        break;
      }
      state.PauseTiming();
      s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
      state.ResumeTiming();
    }
  })->Unit(benchmark::kMillisecond);
}

// The helix of the symmetric and two-view strokes, beside x = 0, at u in [0, 1].
Vec3 helixAt(double u) {
  const double t = 1.5 * std::numbers::pi * u;
  return {0.8 + 0.4 * std::cos(t), -0.5 + 0.8 * u, 0.4 * std::sin(t)};
}

// Its mirror image in the plane x = 0.
Vec3 mirroredHelixAt(double u) {
  const Vec3 p = helixAt(u);
  return {-p.x(), p.y(), p.z()};
}

// The issue-7 tools, 500-sample strokes: an extrusion of a 300-point generator (a curve on the
// ground drawn with the plane tool), the second stroke of a symmetric pair (helix beside x = 0
// and its mirror) and of a two-view pair (the second view 40 degrees round).
void registerMethods3d() {
  const auto helix = &helixAt;
  const auto mirror = &mirroredHelixAt;
  const auto arc = [](double u) {
    const double a = 0.2 + 1.8 * u;
    return Vec3(1.6 * std::cos(a), 0.0, 1.6 * std::sin(a));
  };
  const auto onWall = [](const Vec3& d) {
    return [d](double u) {
      const double a = 0.6 + 1.0 * u;  // the part of the wall facing the camera
      return Vec3(Vec3(1.6 * std::cos(a), 0.0, 1.6 * std::sin(a)) +
                  (0.3 + 0.4 * std::sin(1.4 * std::numbers::pi * u)) * d);
    };
  };
  const auto drawGenerator = [arc](session::Session& s) {
    session::StrokeEvent g = strokeAlong(kCamera, "plane", arc, 300);
    g.options = {{"plane", {{"point", {0, 0, 0}}, {"normal", {0, 1, 0}}}}};
    s.apply(g);
  };
  session::StrokeEvent ortho = strokeAlong(kCamera, "ortho_extrude", onWall(Vec3::UnitY()), 500);
  ortho.options = {{"curve", "c1"}, {"axis", "y"}};
  registerAfter("Stroke/ortho_extrude/apply/500", drawGenerator, ortho);
  // The same stroke with 20 more curves crossing the wall (radial, on planes y = const): the
  // crossings are computed and the stroke's ends snapped.
  const auto drawCrossingCurves = [drawGenerator](session::Session& s) {
    drawGenerator(s);
    for (int i = 0; i < 20; ++i) {
      const double y = 0.05 + 0.04 * i;
      const double a = 0.65 + 0.045 * i;
      session::StrokeEvent c = strokeAlong(
          kCamera, "plane",
          [y, a](double u) {
            const double r = 1.2 + 0.8 * u;
            return Vec3(r * std::cos(a), y, r * std::sin(a));
          },
          300);
      c.options = {{"plane", {{"point", {0, y, 0}}, {"normal", {0, 1, 0}}}}};
      s.apply(c);
    }
  };
  registerAfter("Stroke/ortho_extrude/apply_20_crossings/500", drawCrossingCurves, ortho);
  const Vec3 d = Vec3(0.3, 1.0, 0.2).normalized();
  session::StrokeEvent oblique = strokeAlong(kCamera, "oblique_extrude", onWall(d), 500);
  oblique.options = {{"curve", "c1"}, {"direction", {d.x(), d.y(), d.z()}}};
  registerAfter("Stroke/oblique_extrude/apply/500", drawGenerator, oblique);

  const session::StrokeEvent first = strokeAlong(kCamera, "symmetric", helix, 500);
  registerAfter(
      "Stroke/symmetric/first/500", [](session::Session& /*s*/) {}, first);
  registerAfter(
      "Stroke/symmetric/pair/500", [first](session::Session& s) { s.apply(first); },
      strokeAlong(kCamera, "symmetric", mirror, 500));

  view::Camera other = kCamera;
  other.eye = Eigen::AngleAxisd(40.0 * std::numbers::pi / 180.0, Vec3::UnitY()) * kCamera.eye;
  const session::StrokeEvent firstView = strokeAlong(kCamera, "epipolar", helix, 500);
  registerAfter(
      "Stroke/epipolar/pair/500",
      [firstView, other](session::Session& s) {
        s.apply(firstView);
        s.apply(session::CameraEvent{other});
      },
      strokeAlong(other, "epipolar", helix, 500));

  // auto with the method chosen by a span across the global x and z axes (the ground plane through
  // the origin): recognition, the method's sketchability check skipped (same camera), ortho_plane.
  registerAfter(
      "Stroke/auto/ortho_plane/500",
      [](session::Session& s) {
        const tools::gestures::AxisWidgetImage w =
            tools::gestures::axisWidgetImage(kCamera, Vec3::Zero());
        const Vec2 a = 0.5 * (w.axes[0].start + w.axes[0].end);
        const Vec2 b = 0.5 * (w.axes[2].start + w.axes[2].end);
        session::StrokeEvent span;
        span.tool = "auto";
        for (int i = 0; i < 40; ++i) {
          const double t = i / 39.0;
          const double f = t * t * t * (10 - 15 * t + 6 * t * t);  // slows to a stop
          span.stroke.points.push_back({a + 0.3 * (a - b) + f * 1.6 * (b - a), 15.0 * i, 1.0});
        }
        s.apply(span);
        if (s.document().toolState.find("auto.method") == nullptr) {
          throw std::logic_error("the span chose no method: " + s.timings().back().outcome.detail);
        }
      },
      wavyStroke("auto", nlohmann::json::object(), 500));
  // Auto-tumble as camera events (session::autoTumbleEvents): the extrusion along y of the
  // 300-point generator seen from 75 degrees above (nearly edge-on), and a pending two-view first
  // stroke (500 samples) seen from its own view, where every probe re-reads the stroke.
  benchmark::RegisterBenchmark(
      "Session/autoTumbleEvents/ortho_extrude",
      [drawGenerator](benchmark::State& state) {
        session::Session s(sphereScene());
        s.apply(session::CameraEvent{kCamera});
        drawGenerator(s);
        const double up = 75.0 * std::numbers::pi / 180.0;
        s.apply(session::CameraEvent{
            view::Camera::lookAt(6.0 * Vec3(0.6 * std::cos(up), std::sin(up), 0.8 * std::cos(up)),
                                 {0, 0, 0}, {0, 0, -1}, 40, 1600, 1000)});
        const nlohmann::json options = {{"curve", "c1"}, {"axis", "y"}};
        for (auto _ : state) {
          benchmark::DoNotOptimize(session::autoTumbleEvents(s, "ortho_extrude", options));
        }
        state.counters["cameras"] = static_cast<double>(
            session::autoTumbleEvents(s, "ortho_extrude", options).events.size());
      })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Session/autoTumbleEvents/epipolar", [firstView](
                                                                        benchmark::State& state) {
    session::Session s(sphereScene());
    s.apply(session::CameraEvent{kCamera});
    s.apply(firstView);
    for (auto _ : state) {
      benchmark::DoNotOptimize(session::autoTumbleEvents(s, "epipolar", nlohmann::json::object()));
    }
    state.counters["cameras"] = static_cast<double>(
        session::autoTumbleEvents(s, "epipolar", nlohmann::json::object()).events.size());
  })->Unit(benchmark::kMillisecond);
  // Timed strokes (4 ms apart: 2 s each, 2.5 s between starts) that refine a wet curve: the
  // first curve's second stroke, and a stroke refining the mirror, which rebuilds the pair.
  const auto at = [](session::StrokeEvent e, double ms) {
    e.atMs = ms;
    return e;
  };
  registerAfter(
      "Stroke/symmetric/refine_first/500",
      [first, at](session::Session& s) { s.apply(at(first, 0)); }, at(first, 2500));
  const session::StrokeEvent mirrored = strokeAlong(kCamera, "symmetric", mirror, 500);
  registerAfter(
      "Stroke/symmetric/refine_pair/500",
      [first, mirrored, at](session::Session& s) {
        s.apply(at(first, 0));
        s.apply(at(mirrored, 2500));
      },
      at(mirrored, 5000));
}

}  // namespace

void registerToolBenchmarks() {
  const nlohmann::json ground = {{"plane", {{"point", {0, 0, 0}}, {"normal", {0, 1, 0}}}}};
  registerStroke("plane", ground, 500);
  registerStroke("view_plane", nlohmann::json::object(), 500);
  registerStroke("ink", nlohmann::json::object(), 500);   // fit + project (untimed: no refining)
  registerStroke("auto", nlohmann::json::object(), 500);  // + gesture recognition
  registerOversketch(500);  // fit + find the curve it runs along + C1 splice in world
  registerStroke("ortho_plane", {{"axis", "y"}}, 500);  // fit + project onto the ground plane
  registerMethods3d();
}

std::vector<GateCase> toolGateCases() {
  const auto atCamera = [](std::vector<session::Event> more) {
    std::vector<session::Event> events = {session::CameraEvent{kCamera}};
    events.insert(events.end(), more.begin(), more.end());
    return events;
  };
  const nlohmann::json ground = {{"plane", {{"point", {0, 0, 0}}, {"normal", {0, 1, 0}}}}};
  std::vector<GateCase> cases;
  cases.push_back(
      {"plane/stroke_500", sphereScene(), atCamera({}), wavyStroke("plane", ground, 500)});
  cases.push_back({"ink/stroke_500", sphereScene(), atCamera({}),
                   wavyStroke("ink", nlohmann::json::object(), 500)});
  cases.push_back({"gestures/auto_stroke_500", sphereScene(), atCamera({}),
                   wavyStroke("auto", nlohmann::json::object(), 500)});
  // methods3d: the second stroke of a symmetric pair (a helix beside x = 0, then its mirror),
  // and an orthographic extrusion along y of a 300-point arc on the ground.
  const auto helix = &helixAt;
  const auto mirror = &mirroredHelixAt;
  cases.push_back({"methods3d/symmetric_pair_500", sphereScene(),
                   atCamera({strokeAlong(kCamera, "symmetric", helix, 500)}),
                   strokeAlong(kCamera, "symmetric", mirror, 500)});
  session::StrokeEvent generator = strokeAlong(
      kCamera, "plane",
      [](double u) {
        const double a = 0.2 + 1.8 * u;
        return Vec3(1.6 * std::cos(a), 0.0, 1.6 * std::sin(a));
      },
      300);
  generator.options = ground;
  session::StrokeEvent extrusion = strokeAlong(
      kCamera, "ortho_extrude",
      [](double u) {
        const double a = 0.6 + 1.0 * u;
        return Vec3(1.6 * std::cos(a), 0.3 + 0.4 * std::sin(1.4 * std::numbers::pi * u),
                    1.6 * std::sin(a));
      },
      500);
  extrusion.options = {{"curve", "c1"}, {"axis", "y"}};
  cases.push_back({"methods3d/ortho_extrude_500", sphereScene(), atCamera({generator}), extrusion});
  // solid: the 65 x 65 Coons patch of a closed 64-point circle drawn on the plane y = 0.
  session::StrokeEvent circle = strokeAlong(
      kCamera, "plane",
      [](double u) {
        const double a = 2.0 * std::numbers::pi * u;
        return Vec3(0.6 * std::cos(a), 0.0, 0.6 * std::sin(a));
      },
      64);
  circle.options = ground;
  cases.push_back({"solid/make_patch", sphereScene(), atCamera({circle}),
                   session::CommandEvent{"make_patch", {{"curves", {"c1"}}, {"resolution", 65}}}});
  return cases;
}

}  // namespace skein::bench
