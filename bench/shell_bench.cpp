#include "shell_bench.h"

#include "gate_case.h"

#include "skein/session/session.h"
#include "skein/tools/solid/curve_graph.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace skein::bench {
namespace {

// The unit sphere seen from 6 units away in a 1280 x 800 view: its silhouette is a circle of
// about 185 px around the centre.
const view::Camera kCamera = view::Camera::lookAt({0, 0, 6}, {0, 0, 0}, {0, 1, 0}, 40, 1280, 800);
const Vec2 kCentre(640, 400);
constexpr int kSamples = 120;

// A sphere of 316 segments around: 316 * 158 * 2 - 2 * 316 = 99,224 triangles.
session::SceneSpec sphereScene() {
  session::SceneSpec scene;
  scene.layers.push_back(
      {"base", {{"builtin:sphere", {{"radius", 1.0}, {"resolution", 316}}, Mat4::Identity()}}});
  return scene;
}

session::StrokeEvent strokeOf(const std::vector<Vec2>& pixels) {
  session::StrokeEvent e;
  e.tool = "shell";
  e.options = nlohmann::json::object();
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    e.stroke.points.push_back({pixels[i], 4.0 * static_cast<double>(i), 1.0});
  }
  return e;
}

std::vector<Vec2> arc(const Vec2& centre, double r, double a0, double a1) {
  std::vector<Vec2> out;
  for (int i = 0; i < kSamples; ++i) {
    const double a = a0 + (a1 - a0) * i / (kSamples - 1);
    out.emplace_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

std::vector<Vec2> line(const Vec2& a, const Vec2& b) {
  std::vector<Vec2> out;
  for (int i = 0; i < kSamples; ++i) {
    out.emplace_back(a + (b - a) * static_cast<double>(i) / (kSamples - 1));
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// `count` short strokes (6 samples, 16 px across) on a 36 px grid over the view, away from the
// sphere (outside 270 px of the centre) and 40 px clear of `avoid`'s samples, 20 px apart: they
// do not snap to each other or `avoid`, so each becomes one curve (an unmatched shell contour in
// the air) and `avoid`'s ends take their heights from the curve graph.
std::vector<session::StrokeEvent> gridStrokes(std::size_t count,
                                              const session::StrokeEvent& avoid) {
  auto clear = [&avoid](const Vec2& p) {
    return std::all_of(avoid.stroke.points.begin(), avoid.stroke.points.end(),
                       [&p](const auto& s) { return (s.position - p).norm() > 40; });
  };
  std::vector<session::StrokeEvent> out;
  for (double y = 18; y < 800 && out.size() < count; y += 36) {
    for (double x = 10; x + 16 < 1280 && out.size() < count; x += 36) {
      if ((Vec2(x + 8, y) - kCentre).norm() > 270 && clear(Vec2(x, y)) && clear(Vec2(x + 16, y))) {
        std::vector<Vec2> pixels;
        for (int i = 0; i < 6; ++i) {
          pixels.emplace_back(x + 16.0 * i / 5.0, y + 0.5 * (i % 2));
        }
        out.push_back(strokeOf(pixels));
      }
    }
  }
  return out;
}

// One stroke over the 100K sphere on a new layer "shell" (after `existingCurves` curves drawn on
// it: gridStrokes), timed with its stages; each iteration undoes it.
void registerShellStroke(const std::string& name, const session::StrokeEvent& stroke,
                         std::size_t existingCurves = 0) {
  const std::string suffix =
      existingCurves == 0 ? "/100K" : "/" + std::to_string(existingCurves) + "_curves/100K";
  benchmark::RegisterBenchmark(("Shell/" + name + suffix).c_str(), [stroke, existingCurves](
                                                                       benchmark::State& state) {
    session::Session s(sphereScene());
    s.apply(session::CameraEvent{kCamera});
    s.apply(session::CommandEvent{"add_layer", {{"layer", "shell"}}});
    s.apply(session::CommandEvent{"set_drawing_layer", {{"layer", "shell"}}});
    for (const session::StrokeEvent& e : gridStrokes(existingCurves, stroke)) {
      s.apply(e);
    }
    state.counters["curves"] = static_cast<double>(s.document().curveCount());
    // The first stroke in a view builds the view's contours and the base layer's ray scene.
    auto start = std::chrono::steady_clock::now();
    s.apply(stroke);
    const double firstMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const std::string detail = s.timings().back().outcome.detail;
    s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
    std::vector<double> wall;
    std::map<std::string, std::vector<double>> stages;
    for (auto _ : state) {
      start = std::chrono::steady_clock::now();
      s.apply(stroke);
      wall.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
      state.PauseTiming();
      for (const auto& [stage, ms] : s.timings().back().stages) {
        stages[stage].push_back(ms);
      }
      s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
      state.ResumeTiming();
    }
    state.SetLabel(detail);  // the pieces' types
    state.counters["median_ms"] = median(wall);
    state.counters["first_ms"] = firstMs;
    for (const auto& [stage, ms] : stages) {
      state.counters[stage + "_ms"] = median(ms);
    }
  })->Unit(benchmark::kMillisecond);
}

// The first stroke in a new view: every iteration moves the eye a little (a camera the cache has
// not seen), so the stroke also builds that view's occluding contours and their visibility.
void registerFirstStroke(const std::string& name, const session::StrokeEvent& stroke) {
  benchmark::RegisterBenchmark(
      ("Shell/" + name + "/first_in_view/100K").c_str(),
      [stroke](benchmark::State& state) {
        session::Session s(sphereScene());
        s.apply(session::CameraEvent{kCamera});
        s.apply(session::CommandEvent{"add_layer", {{"layer", "shell"}}});
        s.apply(session::CommandEvent{"set_drawing_layer", {{"layer", "shell"}}});
        s.apply(stroke);  // the base layer's ray scene and fields
        s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
        std::vector<double> wall;
        int k = 0;
        for (auto _ : state) {
          state.PauseTiming();
          ++k;
          const double dx = 1e-4 * k;
          s.apply(session::CameraEvent{
              view::Camera::lookAt({dx, 0, 6}, {dx, 0, 0}, {0, 1, 0}, 40, 1280, 800)});
          state.ResumeTiming();
          const auto start = std::chrono::steady_clock::now();
          s.apply(stroke);
          wall.push_back(
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count());
          state.PauseTiming();
          s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
          state.ResumeTiming();
        }
        state.counters["median_ms"] = median(wall);
      })
      ->Unit(benchmark::kMillisecond);
}

// The curve graph alone (solid::buildCurveGraph, as the shell context builds it per stroke):
// `count` 3-point curves with random ends in the unit cube, half of them starting at another's
// end (so nodes join), the tolerance 1 % of their bounding box's diagonal.
void registerCurveGraph(std::size_t count) {
  benchmark::RegisterBenchmark(
      ("Shell/curve_graph/" + std::to_string(count)).c_str(),
      [count](benchmark::State& state) {
        std::mt19937 random(17);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<document::Curve> curves(count);
        for (std::size_t k = 0; k < count; ++k) {
          const Vec3 a = k % 2 == 1 ? curves[k - 1].points.back()
                                    : Vec3(unit(random), unit(random), unit(random));
          const Vec3 b(unit(random), unit(random), unit(random));
          curves[k].id = "c" + std::to_string(k);
          curves[k].points = {a, 0.5 * (a + b), b};
        }
        std::vector<const document::Curve*> list;
        for (const document::Curve& c : curves) {
          list.push_back(&c);
        }
        const double tolerance = tools::solid::defaultTolerance(list);
        std::size_t nodes = 0;
        for (auto _ : state) {
          const tools::solid::CurveGraph g = tools::solid::buildCurveGraph(list, tolerance);
          nodes = g.nodes.size();
          benchmark::DoNotOptimize(nodes);
        }
        state.counters["nodes"] = static_cast<double>(nodes);
      })
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace

void registerShellBenchmarks() {
  // Gentle, across the sphere, both ends off: a tangent plane curve.
  registerShellStroke("tangent_plane",
                      strokeOf(arc(kCentre + Vec2(0, 700), 700, -std::numbers::pi / 2 - 0.5,
                                   -std::numbers::pi / 2 + 0.5)));
  // The same arc with shift: a shell projection onto the offset surface at max(d1, dn), its
  // ends bridged off the sphere (offset crossings on the sphere's distance field).
  session::StrokeEvent projection = strokeOf(
      arc(kCentre + Vec2(0, 700), 700, -std::numbers::pi / 2 - 0.5, -std::numbers::pi / 2 + 0.5));
  projection.stroke.modifiers = {"shift"};
  registerShellStroke("shell_projection", projection);
  // The shell projection again with 500 curves on the drawing layer: the context's curve graph
  // (and the loop search's) over them, per stroke.
  registerShellStroke("shell_projection", projection, 500);
  for (const std::size_t count : {500, 2000, 8000}) {
    registerCurveGraph(count);
  }
  // From inside the silhouette out along the projected normal: a normal plane curve.
  registerShellStroke("normal_plane",
                      strokeOf(line(kCentre + Vec2(100, -30), kCentre + Vec2(330, -99))));
  // Half a circle 25 px outside the silhouette: a matched shell contour.
  registerShellStroke("shell_contour", strokeOf(arc(kCentre, 210, -std::numbers::pi * 0.9,
                                                    -std::numbers::pi * 0.1)));
  // The matched contour again, as the first stroke in a new view (contours built once per view).
  registerFirstStroke("shell_contour", strokeOf(arc(kCentre, 210, -std::numbers::pi * 0.9,
                                                    -std::numbers::pi * 0.1)));
}

std::vector<GateCase> shellGateCases() {
  const std::vector<session::Event> setUp = {
      session::CameraEvent{kCamera}, session::CommandEvent{"add_layer", {{"layer", "shell"}}},
      session::CommandEvent{"set_drawing_layer", {{"layer", "shell"}}}};
  const session::StrokeEvent tangent = strokeOf(
      arc(kCentre + Vec2(0, 700), 700, -std::numbers::pi / 2 - 0.5, -std::numbers::pi / 2 + 0.5));
  session::StrokeEvent projection = tangent;
  projection.stroke.modifiers = {"shift"};
  return {{"shell/tangent_plane_100K", sphereScene(), setUp, tangent},
          {"shell/shell_projection_100K", sphereScene(), setUp, projection}};
}

}  // namespace skein::bench
