// skein_export_bench: the exporters on generated documents (no benchmark meshes needed): STEP of
// a structured patch (B-spline surface interpolation) and of a fitted curve, and GLB / PLY of a
// large triangle mesh. Takes Google Benchmark's flags (--benchmark_filter, ...).

#include "skein/io/cad_export.h"
#include "skein/io/glb_export.h"
#include "skein/io/ply_export.h"
#include "skein/mesh/primitives.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

namespace {

using skein::Vec3;
namespace document = skein::document;

// A document with one n x n structured patch: a quarter of a cylinder of radius 2.
document::Document patchDocument(std::uint32_t n) {
  document::Document doc;
  doc.addLayer("base");
  document::Surface s;
  s.id = doc.allocateId(document::ItemKind::Surface);
  s.grid = {n, n};
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = 0; j < n; ++j) {
      const double a = std::numbers::pi / 2 * j / (n - 1);
      s.vertices.emplace_back(2 * std::cos(a), 1.5 * i / (n - 1), 2 * std::sin(a));
    }
  }
  s.triangles.emplace_back(0, 1, static_cast<int>(n));
  doc.layer("base").surfaces.push_back(s);
  return doc;
}

// A document with one helix polyline of n points (no B-spline: fitted on export).
document::Document curveDocument(int n) {
  document::Document doc;
  doc.addLayer("base");
  document::Curve c;
  c.id = doc.allocateId(document::ItemKind::Curve);
  for (int k = 0; k < n; ++k) {
    const double t = 4 * std::numbers::pi * k / (n - 1);
    c.points.emplace_back(std::cos(t), 0.1 * t, std::sin(t));
  }
  doc.layer("base").curves.push_back(c);
  return doc;
}

document::Document meshDocument(int resolution) {
  document::Document doc;
  doc.addLayer("base");
  auto sphere = std::make_shared<const skein::mesh::TriangleMesh>(
      skein::mesh::sphere({1.0, Vec3::Zero(), resolution}));
  doc.layer("base").meshes.push_back(
      {doc.allocateId(document::ItemKind::Mesh), "builtin:sphere", sphere, 0});
  return doc;
}

void stepPatch(benchmark::State& state) {
  const document::Document doc = patchDocument(static_cast<std::uint32_t>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(skein::io::stepBytes(doc));
  }
}
BENCHMARK(stepPatch)->Arg(17)->Arg(33)->Arg(65)->Unit(benchmark::kMillisecond);

void stepFittedCurve(benchmark::State& state) {
  const document::Document doc = curveDocument(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(skein::io::stepBytes(doc));
  }
}
BENCHMARK(stepFittedCurve)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void glbSphere(benchmark::State& state) {
  const document::Document doc = meshDocument(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(skein::io::glbBytes(doc));
  }
  state.counters["triangles"] = static_cast<double>(doc.layers[0].meshes[0].mesh->triangles.size());
}
BENCHMARK(glbSphere)->Arg(512)->Unit(benchmark::kMillisecond);

void plySphere(benchmark::State& state) {
  const document::Document doc = meshDocument(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(skein::io::plyText(doc));
  }
}
BENCHMARK(plySphere)->Arg(512)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
