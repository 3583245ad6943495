#include "frame_bench.h"

#include "skein/document/document.h"
#include "skein/error.h"
#include "skein/render/headless_context.h"
#include "skein/render/renderer.h"
#include "skein/session/live_stroke.h"
#include "skein/session/session.h"
#include "skein/view/camera.h"

#include "quantile.h"

#include <nlohmann/json.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>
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

// A stroke of `count` samples across the middle of the mesh's box as `camera` sees it, from a
// quarter of its width to three quarters, waving a little.
std::vector<Vec2> strokeAcross(const geometry::BoundingBox& box, const view::Camera& camera,
                               int count) {
  Vec2 lo(1e300, 1e300);
  Vec2 hi(-1e300, -1e300);
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) != 0 ? box.max.x() : box.min.x(),
                      (k & 2) != 0 ? box.max.y() : box.min.y(),
                      (k & 4) != 0 ? box.max.z() : box.min.z());
    const Vec2 p = camera.project(corner).head<2>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo = lo.cwiseMax(Vec2::Zero());
  hi = hi.cwiseMin(Vec2(kWidth, kHeight));
  std::vector<Vec2> out;
  for (int i = 0; i < count; ++i) {
    const double u = static_cast<double>(i) / (count - 1);
    out.emplace_back(lo.x() + (0.25 + 0.5 * u) * (hi.x() - lo.x()),
                     0.5 * (lo.y() + hi.y()) + 0.05 * (hi.y() - lo.y()) * std::sin(6.0 * u));
  }
  return out;
}

double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

void registerInkLatencyBenchmark(const std::string& label, const session::MeshSpec& mesh,
                                 const std::string& tool) {
  try {
    const render::HeadlessContext probe(16, 16);
  } catch (const Error& e) {
    std::cout << "Frame/InkLatency/" << label << ": skipped, no headless OpenGL (" << e.what()
              << ")\n";
    return;
  }
  const std::string name = "Frame/InkLatency/" + tool + "/" + label;
  benchmark::RegisterBenchmark(
      name.c_str(),
      [mesh, tool](benchmark::State& state) {
        using Clock = std::chrono::steady_clock;
        session::SceneSpec scene;
        scene.layers.push_back({"base", {mesh}});
        session::Session s(scene);
        const mesh::TriangleMesh& shape = *s.document().layers.front().meshes.front().mesh;
        const view::Camera camera = cameraAround(shape, 0.0);
        s.apply(session::CameraEvent{camera});
        constexpr int kSamples = 125;  // 1 s at 125 Hz
        const std::vector<Vec2> path = strokeAcross(shape.bounds(), camera, kSamples);
        session::StrokeEvent header;
        header.tool = tool;
        header.options = nlohmann::json::object();
        if (tool == "shell") {
          s.apply(session::CommandEvent{"add_layer", {{"layer", "shell"}}});
          s.apply(session::CommandEvent{"set_drawing_layer", {{"layer", "shell"}}});
          // The fields and the view's contours, as the app's background work builds them.
          session::StrokeEvent whole = header;
          for (int i = 0; i < kSamples; ++i) {
            whole.stroke.points.push_back({path[static_cast<std::size_t>(i)], 8.0 * i, 1.0});
          }
          s.apply(whole);
          s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
        }
        render::HeadlessContext context(kWidth, kHeight);
        render::Renderer renderer;
        renderer.drawCached(s.document(), s.revision(), camera, {});
        std::vector<double> latency;
        std::vector<double> frames;
        for (auto _ : state) {
          const std::unique_ptr<session::LiveStroke> live = s.beginStroke(header, camera);
          std::mutex mutex;
          std::vector<std::pair<document::StrokePoint, Clock::time_point>> queued;
          const Clock::time_point start = Clock::now();
          std::thread pointer([&] {
            for (int i = 0; i < kSamples; ++i) {
              std::this_thread::sleep_until(start + std::chrono::milliseconds(8 * i));
              const std::lock_guard lock(mutex);
              queued.push_back({{path[static_cast<std::size_t>(i)], 8.0 * i, 1.0}, Clock::now()});
            }
          });
          std::size_t drawn = 0;
          while (drawn < static_cast<std::size_t>(kSamples)) {
            const Clock::time_point frameStart = Clock::now();
            std::vector<std::pair<document::StrokePoint, Clock::time_point>> batch;
            {
              const std::lock_guard lock(mutex);
              batch.swap(queued);
            }
            std::vector<document::StrokePoint> samples;
            for (const auto& [point, arrived] : batch) {
              samples.push_back(point);
            }
            live->extend(samples);
            render::Overlay overlay;
            std::vector<Vec2> pixels;
            for (const document::StrokePoint& p : live->event().stroke.points) {
              pixels.push_back(p.position);
            }
            overlay.strokes2d.push_back(std::move(pixels));
            overlay.previewCurves = live->preview().curvesOf(tools::PreviewRole::Result);
            context.bind();
            renderer.drawCached(s.document(), s.revision(), camera, {}, overlay);
            benchmark::DoNotOptimize(context.read());
            const Clock::time_point end = Clock::now();
            frames.push_back(msBetween(frameStart, end));
            for (const auto& [point, arrived] : batch) {
              latency.push_back(msBetween(arrived, end));
            }
            drawn += batch.size();
          }
          pointer.join();
        }
        state.counters["latency_median_ms"] = quantile(latency, 0.5);
        state.counters["latency_p95_ms"] = quantile(latency, 0.95);
        state.counters["frame_median_ms"] = quantile(frames, 0.5);
        state.counters["frame_p95_ms"] = quantile(frames, 0.95);
      })
      ->Unit(benchmark::kMillisecond)
      ->Iterations(2)
      ->UseRealTime();
}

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
