#include "bench_runner.h"
#include "tool_benchmarks.h"

#include "bare_embree.h"
#include "curve_bench.h"
#include "engine_stroke_bench.h"
#include "frame_bench.h"
#include "methods3d_bench.h"
#include "shell_bench.h"
#include "shell_inference_bench.h"

#include "skein/error.h"
#include "skein/mesh/mesh_import.h"
#include "skein/mesh/primitives.h"
#include "skein/scene/ray_scene.h"
#include "skein/session/scene_spec.h"
#include "skein/view/framing.h"

#include <benchmark/benchmark.h>

#include <array>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace skein::bench {
namespace {

// The benchmark meshes, as scripts/fetch_bench_meshes.sh names them.
struct MeshCase {
  const char* label;
  const char* file;
};
constexpr std::array<MeshCase, 3> kMeshes = {
    {{"10K", "dragon11k.ply"}, {"70K", "bunny70k.obj"}, {"870K", "dragon870k.ply"}}};
// What a quick run uses when none of them is there (no file: built by builtinSphere()).
constexpr MeshCase kBuiltinSphere = {"sphere10K", nullptr};

// A unit sphere of about 10,000 triangles, as many as the smallest benchmark mesh.
mesh::TriangleMesh builtinSphere() {
  return mesh::sphere({1.0, Vec3::Zero(), 100});
}

// The case's mesh as a scene names it: its file's absolute path, or the built-in sphere.
session::MeshSpec sceneMesh(const MeshCase& c, const std::filesystem::path& meshDir) {
  return c.file != nullptr ? session::MeshSpec{std::filesystem::absolute(meshDir / c.file).string()}
                           : session::MeshSpec{"builtin:sphere", {{"resolution", 100}}};
}

// A loaded mesh with its query structures and a fixed set of camera rays.
struct Fixture {
  std::shared_ptr<const mesh::TriangleMesh> mesh;
  std::unique_ptr<scene::RayScene> scene;
  std::unique_ptr<BareEmbree> bare;
  std::vector<geometry::Ray> rays;
};

// Rays through random pixels of a 1280 x 800 camera framing the mesh (fixed seed).
std::vector<geometry::Ray> cameraRays(const mesh::TriangleMesh& m, std::size_t count) {
  const view::Camera camera = view::frameBounds(m.bounds(), 1280, 800);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(0.0, 1280.0);
  std::uniform_real_distribution<double> y(0.0, 800.0);
  std::vector<geometry::Ray> rays;
  rays.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    rays.push_back(camera.rayThroughPixel({x(rng), y(rng)}));
  }
  return rays;
}

// Processes this thread's share of the rays each iteration.
template <typename Query>
void queryLoop(benchmark::State& state, const Fixture& f, Query query) {
  const auto threads = static_cast<std::size_t>(state.threads());
  const auto index = static_cast<std::size_t>(state.thread_index());
  std::size_t count = 0;
  for (auto _ : state) {
    for (std::size_t i = index; i < f.rays.size(); i += threads) {
      query(f.rays[i]);
    }
    count += (f.rays.size() + threads - 1 - index) / threads;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(count));
}

// Registers a ray-query benchmark run on `threads` threads; makeQuery() gives each thread its own
// query callable (so that a baseline can keep per-thread scratch space).
template <typename MakeQuery>
void registerQuery(const std::string& name, const Fixture& f, int threads, MakeQuery makeQuery) {
  benchmark::RegisterBenchmark(
      name.c_str(), [&f, makeQuery](benchmark::State& s) { queryLoop(s, f, makeQuery()); })
      ->Threads(threads)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}

// Collects each run's throughput to compare Skein with bare Embree after the run.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const auto it = run.counters.find("items_per_second");
      if (it != run.counters.end()) {
        rates[run.benchmark_name()] = it->second.value;
      }
    }
  }
  std::map<std::string, double> rates;
};

long peakRssKiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      return std::stol(line.substr(6));
    }
  }
  return -1;
}

// The meshes to run on: all three for a full run (or an error); for a quick run, those present,
// or else a built-in sphere, so that the smoke run needs nothing downloaded.
std::vector<MeshCase> meshCases(const BenchOptions& options) {
  std::vector<MeshCase> cases;
  std::vector<std::string> missing;
  for (const MeshCase& c : kMeshes) {
    if (std::filesystem::is_regular_file(options.meshDir / c.file)) {
      cases.push_back(c);
    } else {
      missing.push_back((options.meshDir / c.file).string());
    }
  }
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) {
      list += "\n  " + m;
    }
    const std::string fetch =
        "\nfetch them with: scripts/fetch_bench_meshes.sh " + options.meshDir.string();
    if (!options.quick) {
      throw InputError("benchmark meshes not found:" + list + fetch);
    }
    std::cout << "skein bench --quick: skipping the benchmark meshes that are not there:" << list
              << fetch << '\n';
    if (cases.empty()) {
      std::cout << "running on the built-in sphere instead (" << kBuiltinSphere.label << ")\n";
      cases.push_back(kBuiltinSphere);
    }
  }
  return cases;
}

}  // namespace

int runBenchmarks(const BenchOptions& options) {
  const std::vector<MeshCase> cases = meshCases(options);
  const std::size_t rayCount = options.quick ? 20000 : 200000;
  // One device for the bare baseline, as RayScene keeps one for its lifetime.
  const std::unique_ptr<RTCDeviceTy, decltype(&rtcReleaseDevice)> device(rtcNewDevice(nullptr),
                                                                         &rtcReleaseDevice);
  std::map<std::string, Fixture> fixtures;
  for (const MeshCase& c : cases) {
    Fixture f;
    f.mesh = std::make_shared<const mesh::TriangleMesh>(
        c.file != nullptr ? mesh::importMesh(options.meshDir / c.file) : builtinSphere());
    f.scene = std::make_unique<scene::RayScene>();
    f.scene->add(f.mesh);
    f.bare = std::make_unique<BareEmbree>(device.get(), *f.mesh);
    f.rays = cameraRays(*f.mesh, rayCount);
    fixtures.emplace(c.label, std::move(f));
  }
  const long fixtureRss = peakRssKiB();

  for (const MeshCase& c : cases) {
    const std::string label = c.label;
    const Fixture& f = fixtures.at(label);
    if (c.file != nullptr) {
      const std::filesystem::path path = options.meshDir / c.file;
      benchmark::RegisterBenchmark(("Import/" + label).c_str(), [path](benchmark::State& state) {
        for (auto _ : state) {
          benchmark::DoNotOptimize(mesh::importMesh(path));
        }
        state.counters["triangles"] = static_cast<double>(mesh::importMesh(path).triangles.size());
      })->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark(("BuildBVH/Skein/" + label).c_str(), [&f](
                                                                          benchmark::State& state) {
      scene::RayScene scene;
      for (auto _ : state) {
        const scene::ObjectId id = scene.add(f.mesh);
        state.PauseTiming();
        scene.remove(id);
        state.ResumeTiming();
      }
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BuildBVH/Embree/" + label).c_str(),
                                 [&f, &device](benchmark::State& state) {
                                   for (auto _ : state) {
                                     BareEmbree bare(device.get(), *f.mesh);
                                     benchmark::DoNotOptimize(&bare);
                                   }
                                 })
        ->Unit(benchmark::kMillisecond);
    // Adding a small object beside a big one must not rebuild the big one's BVH.
    benchmark::RegisterBenchmark(("AddSmallObject/Skein/" + label).c_str(),
                                 [&f](benchmark::State& state) {
                                   const auto small = std::make_shared<const mesh::TriangleMesh>(
                                       mesh::sphere({0.1, f.mesh->bounds().center(), 32}));
                                   for (auto _ : state) {
                                     const scene::ObjectId id = f.scene->add(small);
                                     state.PauseTiming();
                                     f.scene->remove(id);
                                     state.ResumeTiming();
                                   }
                                 })
        ->Unit(benchmark::kMillisecond);
    for (const int threads : {1, 2}) {
      registerQuery("FirstHit/Skein/" + label, f, threads, [&f] {
        return [&f](const geometry::Ray& r) { benchmark::DoNotOptimize(f.scene->firstHit(r)); };
      });
      registerQuery("FirstHit/Embree/" + label, f, threads, [&f] {
        return [&f](const geometry::Ray& r) { benchmark::DoNotOptimize(f.bare->firstHit(r)); };
      });
      registerQuery("AllHits/Skein/" + label, f, threads, [&f] {
        return [&f](const geometry::Ray& r) { benchmark::DoNotOptimize(f.scene->allHits(r)); };
      });
      registerQuery("AllHits/Embree/" + label, f, threads, [&f] {
        return [&f, scratch = std::vector<float>()](const geometry::Ray& r) mutable {
          benchmark::DoNotOptimize(f.bare->allHits(r, scratch));
        };
      });
    }
  }

  for (const MeshCase& c : cases) {
    registerFrameBenchmarks(c.label, fixtures.at(c.label).mesh);
    for (const char* tool : {"auto", "shell"}) {
      registerInkLatencyBenchmark(c.label, sceneMesh(c, options.meshDir), tool);
    }
  }
  registerToolBenchmarks();
  registerCurveBenchmarks();
  registerMethods3dBenchmarks();
  registerShellInferenceBenchmarks();
  registerShellBenchmarks();

  std::vector<std::string> argStorage = {"skein-bench"};
  argStorage.emplace_back(options.quick ? "--benchmark_min_time=0.05" : "--benchmark_min_time=0.5");
  if (options.jsonOut) {
    argStorage.push_back("--benchmark_out=" + options.jsonOut->string());
    argStorage.emplace_back("--benchmark_out_format=json");
  }
  std::vector<char*> argv;
  for (std::string& a : argStorage) {
    argv.push_back(a.data());
  }
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  benchmark::AddCustomContext("cores", std::to_string(std::thread::hardware_concurrency()));
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::cout << "\nPeak memory with "
            << (cases.size() == kMeshes.size() ? "all three meshes" : "the meshes")
            << " loaded, BVHs built: " << fixtureRss / 1024 << " MiB\n"
            << "Skein query throughput as a share of bare Embree's (target >= 80 %), "
            << std::thread::hardware_concurrency() << " cores"
            << (options.quick ? "; a quick run is too short to check it" : "") << ":\n";
  bool ok = true;
  for (const auto& [name, rate] : reporter.rates) {
    const auto pos = name.find("/Skein/");
    if (pos == std::string::npos || name.rfind("BuildBVH", 0) == 0) {
      continue;
    }
    std::string bareName = name;
    bareName.replace(pos, 7, "/Embree/");
    const auto bare = reporter.rates.find(bareName);
    if (bare == reporter.rates.end() || bare->second <= 0.0) {
      continue;
    }
    const double share = rate / bare->second;
    ok = ok && share >= 0.8;
    std::cout << "  " << std::left << std::setw(40) << name << std::right << std::fixed
              << std::setprecision(1) << std::setw(7) << 100.0 * share << " %  ("
              << std::setprecision(2) << rate / 1e6 << " vs " << bare->second / 1e6 << " Mrays/s)"
              << (share >= 0.8 ? "" : "  BELOW TARGET") << '\n';
  }
  // Shares from a quick run's few, short repetitions are noise on a loaded machine.
  return ok || options.quick ? 0 : 1;
}

int runStrokeBenchmarks(const BenchOptions& options) {
  std::vector<EngineStrokeResult> strokes;
  for (const MeshCase& c : meshCases(options)) {
    const std::vector<EngineStrokeResult> more = runEngineStrokes(
        c.label, sceneMesh(c, options.meshDir), options.quick ? 5 : 40, options.only);
    strokes.insert(strokes.end(), more.begin(), more.end());
  }
  const bool ok = reportEngineStrokes(strokes);
  // A quick run's five repetitions make no p95; it checks that every edit runs.
  for (const EngineStrokeResult& r : strokes) {
    if (!r.error.empty()) {
      return 1;
    }
  }
  return ok || options.quick ? 0 : 1;
}

}  // namespace skein::bench
