#include "frame_bench.h"

#include "skein/document/document.h"
#include "skein/error.h"
#include "skein/render/headless_context.h"
#include "skein/render/renderer.h"
#include "skein/view/camera.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>
#include <utility>
#include <vector>

namespace skein::bench {
namespace {

constexpr int kWidth = 1600;  // the app's window
constexpr int kHeight = 1000;
constexpr std::size_t kStandInTriangles = 100'000;  // the app's (app.cpp)

document::Document sceneOf(std::shared_ptr<const mesh::TriangleMesh> mesh) {
  document::Document doc;
  doc.addLayer("base").meshes.push_back({"m1", "bench", std::move(mesh), 0});
  return doc;
}

// The camera looking at the mesh's box from the front, `turn` radians about its vertical axis.
view::Camera cameraAround(const mesh::TriangleMesh& mesh, double turn) {
  const geometry::BoundingBox box = mesh.bounds();
  const Vec3 centre = box.center();
  const double distance = 1.6 * box.diagonal();
  const Vec3 eye = centre + distance * Vec3(std::sin(turn), 0.25, std::cos(turn)).normalized();
  return view::Camera::lookAt(eye, centre, Vec3::UnitY(), 40.0, kWidth, kHeight);
}

// The stroke being drawn at frame `i`: one more sample a frame, along a diagonal.
render::Overlay strokeAt(long i) {
  render::Overlay o;
  std::vector<Vec2> stroke;
  for (long k = 0; k <= i % 200; ++k) {
    stroke.emplace_back(400.0 + 4.0 * static_cast<double>(k), 300.0 + 2.0 * static_cast<double>(k));
  }
  o.strokes2d.push_back(std::move(stroke));
  return o;
}

}  // namespace

void registerFrameBenchmarks(const std::string& label,
                             std::shared_ptr<const mesh::TriangleMesh> mesh) {
  try {
    const render::HeadlessContext probe(16, 16);
  } catch (const Error& e) {
    std::cout << "Frame/" << label << ": skipped, no headless OpenGL (" << e.what() << ")\n";
    return;
  }
  benchmark::RegisterBenchmark(("Frame/Full/" + label).c_str(), [mesh](benchmark::State& state) {
    render::HeadlessContext context(kWidth, kHeight);
    render::Renderer renderer;
    const document::Document doc = sceneOf(mesh);
    const view::Camera camera = cameraAround(*mesh, 0.0);
    renderer.draw(doc, camera, {});  // uploads and ambient occlusion, once
    long i = 0;
    for (auto _ : state) {
      context.bind();
      renderer.draw(doc, camera, {}, strokeAt(i++));
      benchmark::DoNotOptimize(context.read());
    }
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("Frame/Drawing/" + label).c_str(), [mesh](benchmark::State& state) {
    render::HeadlessContext context(kWidth, kHeight);
    render::Renderer renderer;
    const document::Document doc = sceneOf(mesh);
    const view::Camera camera = cameraAround(*mesh, 0.0);
    renderer.drawCached(doc, 1, camera, {});
    long i = 0;
    for (auto _ : state) {
      context.bind();
      renderer.drawCached(doc, 1, camera, {}, strokeAt(i++));
      benchmark::DoNotOptimize(context.read());
    }
    state.counters["scene_draws"] = static_cast<double>(renderer.sceneDraws());
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("Frame/Tumbling/" + label).c_str(), [mesh](
                                                                        benchmark::State& state) {
    render::HeadlessContext context(kWidth, kHeight);
    render::Renderer renderer;
    const document::Document doc = sceneOf(mesh);
    renderer.setStandIns(kStandInTriangles);
    renderer.drawCached(doc, 1, cameraAround(*mesh, 0.0), {});
    // The stand-in, made in the background, is waited for (a mesh at or below the limit is
    // drawn in full, as in the app).
    for (int k = 0;
         k < 6000 && mesh->triangles.size() > kStandInTriangles && !renderer.drawsStandIns(); ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    long i = 0;
    for (auto _ : state) {
      context.bind();
      renderer.drawCached(doc, 1, cameraAround(*mesh, 0.01 * static_cast<double>(++i)), {});
      benchmark::DoNotOptimize(context.read());
    }
    state.counters["stand_in"] = renderer.drawsStandIns() ? 1.0 : 0.0;
  })->Unit(benchmark::kMillisecond);
}

}  // namespace skein::bench
