#include "methods3d_bench.h"

#include "skein/geometry/extruded_surface.h"
#include "skein/view/auto_tumble.h"
#include "skein/view/sketchability.h"
#include "skein/view/stroke_projection.h"
#include "skein/view/symmetric_reconstruction.h"
#include "skein/view/two_view_reconstruction.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace skein::bench {
namespace {

using geometry::Polyline2;

// Three quarters of a helix turn beside the plane x = 0 (about 1.4 units across).
Vec3 helix(double u) {
  const double t = 1.5 * std::numbers::pi * u;
  return {0.8 + 0.4 * std::cos(t), -0.5 + 0.8 * u, 0.4 * std::sin(t)};
}

view::Camera cameraFrom(const Vec3& eye) {
  return view::Camera::lookAt(eye, Vec3::Zero(), Vec3::UnitY(), 40.0, 1280, 800);
}

Polyline2 strokeOf(const view::Camera& camera, const std::function<Vec3(double)>& f, int n) {
  Polyline2 out;
  for (int i = 0; i < n; ++i) {
    out.push_back(camera.project(f(static_cast<double>(i) / (n - 1))).head<2>());
  }
  return out;
}

}  // namespace

void registerMethods3dBenchmarks() {
  benchmark::RegisterBenchmark("Methods3d/Symmetric/500", [](benchmark::State& state) {
    const view::Camera camera = cameraFrom({3.5, 2.0, 5.0});
    const Polyline2 first = strokeOf(camera, helix, 500);
    const Polyline2 second = strokeOf(
        camera, [](double u) { return Vec3(helix(u).cwiseProduct(Vec3(-1, 1, 1))); }, 500);
    view::SymmetricCurves r;
    for (auto _ : state) {
      r = view::reconstructSymmetric(camera, first, second);
      benchmark::DoNotOptimize(r);
    }
    state.counters["points"] = static_cast<double>(r.curve.size());
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Methods3d/TwoView/500", [](benchmark::State& state) {
    const view::Camera a = cameraFrom({4.0, 1.5, 5.0});
    const view::Camera b = cameraFrom({-1.5, 4.5, 4.0});
    const Polyline2 sa = strokeOf(a, helix, 500);
    const Polyline2 sb = strokeOf(b, helix, 500);
    view::TwoViewCurve r;
    for (auto _ : state) {
      r = view::reconstructTwoView(a, sa, b, sb);
      benchmark::DoNotOptimize(r);
    }
    state.counters["points"] = static_cast<double>(r.curve.size());
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Methods3d/OrthoPlane/500", [](benchmark::State& state) {
    const view::Camera camera = cameraFrom({3.0, 2.5, 4.0});
    const auto onPlane = [](double u) { return Vec3(-0.6 + 1.2 * u, 0.3 * std::sin(6 * u), 0.1); };
    const Polyline2 stroke = strokeOf(camera, onPlane, 500);
    const geometry::Plane plane = view::orthographicPlane({0, 0, 0.1}, geometry::Axis::Z);
    for (auto _ : state) {
      benchmark::DoNotOptimize(view::projectStroke(camera, stroke, plane));
    }
  })->Unit(benchmark::kMillisecond);
  // An extruded surface with a 200-point generator (a fitted curve's polyline).
  benchmark::RegisterBenchmark("Methods3d/Extrude/500", [](benchmark::State& state) {
    const view::Camera camera = cameraFrom({0.5, 1.5, 5.0});
    Polyline3 generator;
    for (int i = 0; i < 200; ++i) {
      const double a = (20.0 + 120.0 * i / 199.0) * std::numbers::pi / 180.0;
      generator.emplace_back(std::cos(a), 0.0, std::sin(a));
    }
    const geometry::ExtrudedSurface surface =
        geometry::ExtrudedSurface::fromCurve(generator, Vec3(0.4, 1.0, -0.3));
    const auto onSurface = [&](double u) {
      const double a = (30.0 + 100.0 * u) * std::numbers::pi / 180.0;
      return Vec3(Vec3(std::cos(a), 0.0, std::sin(a)) + (0.8 * u - 0.3) * surface.direction);
    };
    const Polyline2 stroke = strokeOf(camera, onSurface, 500);
    for (auto _ : state) {
      benchmark::DoNotOptimize(view::projectStroke(camera, stroke, surface));
    }
  })->Unit(benchmark::kMillisecond);
  // Auto-tumble from sketchability 0.3 on an orthographic plane (12 steps, 5 evaluations each).
  benchmark::RegisterBenchmark("Methods3d/AutoTumble/Plane", [](benchmark::State& state) {
    const geometry::Plane xy = geometry::Plane::fromPointNormal(Vec3::Zero(), Vec3::UnitZ());
    const double off = std::acos(0.3);
    const view::Camera start =
        cameraFrom(6.0 * Vec3(std::sin(off) * 0.6, std::sin(off) * 0.8, std::cos(off)));
    for (auto _ : state) {
      benchmark::DoNotOptimize(view::autoTumble(
          start, [&](const view::Camera& c) { return view::orthoPlaneSketchability(c, xy); }));
    }
  })->Unit(benchmark::kMicrosecond);
}

}  // namespace skein::bench
