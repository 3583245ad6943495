#include "tool_benchmarks.h"

#include "skein/session/session.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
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

}  // namespace

void registerToolBenchmarks() {
  const nlohmann::json ground = {{"plane", {{"point", {0, 0, 0}}, {"normal", {0, 1, 0}}}}};
  registerStroke("plane", ground, 500);
  registerStroke("view_plane", nlohmann::json::object(), 500);
  registerStroke("ink", nlohmann::json::object(), 500);   // fit + project (untimed: no refining)
  registerStroke("auto", nlohmann::json::object(), 500);  // + gesture recognition
  registerOversketch(500);  // fit + find the curve it runs along + C1 splice in world
}

}  // namespace skein::bench
