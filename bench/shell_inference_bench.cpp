#include "shell_inference_bench.h"

#include "skein/mesh/primitives.h"
#include "skein/scene/distance_field.h"
#include "skein/scene/level_set_ray.h"
#include "skein/scene/ray_scene.h"
#include "skein/tools/shell/shell_inference.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <string>

namespace skein::bench {
namespace {

using geometry::Polyline2;
using tools::shell::CurveType;

constexpr int kSamples = 200;

// The shared fixture: a unit sphere of 99,224 triangles (resolution 316) and a camera.
struct ShellFixture {
  mesh::TriangleMesh sphere = mesh::sphere({1.0, Vec3::Zero(), 316});
  scene::RayScene rays;
  scene::DistanceField field{sphere};  // the default voxel: diagonal / 128
  tools::shell::ShellScene scene;
  ShellFixture() {
    rays.add(std::make_shared<mesh::TriangleMesh>(sphere));
    scene.camera =
        view::Camera::lookAt({1.5, 1.2, 4.5}, Vec3::Zero(), Vec3::UnitY(), 40.0, 1280, 800);
    scene.base = &rays;
  }
};

ShellFixture& fixture() {
  static ShellFixture f;
  return f;
}

Polyline2 strokeOf(const view::Camera& camera, const std::function<Vec3(double)>& f) {
  Polyline2 out;
  for (int i = 0; i < kSamples; ++i) {
    out.push_back(camera.project(f(static_cast<double>(i) / (kSamples - 1))).head<2>());
  }
  return out;
}

// A curve in front of the sphere at about `radius` from its centre, across the view.
Vec3 across(const view::Camera& camera, double radius, double u) {
  const Vec3 toEye = camera.eye.normalized();
  const double a = (u - 0.5) * 2.8;  // the ends beyond the silhouette
  return radius * (std::cos(a) * toEye + std::sin(a) * camera.right() +
                   0.2 * std::sin(std::numbers::pi * u) * camera.trueUp())
                      .normalized();
}

// With `field`, offset surfaces march on the sphere's distance field instead of the exact
// distance.
void registerType(const std::string& name, CurveType type, const std::function<Vec3(double)>& f,
                  bool field = false) {
  const std::string label =
      "ShellInference/" + name + (field ? "Field/" : "/") + std::to_string(kSamples);
  benchmark::RegisterBenchmark(label.c_str(), [type, f, field](benchmark::State& state) {
    const ShellFixture& fx = fixture();
    const Polyline2 stroke = strokeOf(fx.scene.camera, f);
    tools::shell::InferenceOptions options;
    if (field) {
      options.offsetDistance = scene::fieldDistance({&fx.field});
    }
    tools::shell::InferredCurve curve;
    for (auto _ : state) {
      curve =
          tools::shell::inferCurve(stroke, type, std::nullopt, fx.scene, {}, {}, false, options);
      benchmark::DoNotOptimize(curve);
    }
    state.counters["fell_back"] = curve.fellBack ? 1.0 : 0.0;
  })->Unit(benchmark::kMillisecond);
}

}  // namespace

void registerShellInferenceBenchmarks() {
  const view::Camera camera = fixture().scene.camera;
  // Off the sphere all along (an unmatched contour: S1, Sn and the minimum-skew view plane).
  registerType("ShellContour", CurveType::ShellContour, [camera](double u) {
    const double a = 2.0 * u;
    return Vec3(1.15 * (std::cos(a) * camera.right() + std::sin(a) * camera.trueUp()));
  });
  registerType("ShellProjection", CurveType::ShellProjection,
               [camera](double u) { return across(camera, 1.15, u); });
  registerType(
      "ShellProjection", CurveType::ShellProjection,
      [camera](double u) { return across(camera, 1.15, u); }, true);
  registerType("TangentPlane", CurveType::TangentPlane, [camera](double u) {
    const Vec3 n = camera.eye.normalized();
    return Vec3(1.15 * n + (u - 0.5) * 1.2 * camera.right());
  });
  registerType("NormalPlane", CurveType::NormalPlane, [camera](double u) {
    const Vec3 n = (camera.eye.normalized() + 0.6 * camera.right()).normalized();
    return Vec3(n * (1.0 + 0.8 * u) + 0.2 * u * u * camera.trueUp());
  });
  benchmark::RegisterBenchmark("ShellInference/Fitness/200", [camera](benchmark::State& state) {
    tools::shell::InferredCurve curve;
    for (int i = 0; i < kSamples; ++i) {
      curve.points.push_back(across(camera, 1.15, static_cast<double>(i) / (kSamples - 1)));
    }
    for (auto _ : state) {
      benchmark::DoNotOptimize(tools::shell::isFit(curve, camera));
    }
  })->Unit(benchmark::kMicrosecond);
}

}  // namespace skein::bench
