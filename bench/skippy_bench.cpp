#include "skippy_bench.h"

#include "gate_case.h"
#include "quantile.h"

#include "skein/error.h"
#include "skein/mesh/decimate.h"
#include "skein/mesh/mesh_import.h"
#include "skein/mesh/primitives.h"
#include "skein/scene/ambient_occlusion.h"
#include "skein/scene/distance_field.h"
#include "skein/session/session.h"
#include "skein/view/framing.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace skein::bench {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 800;
constexpr double kSpacingPx = 10.0;  // the skip tool's default sample spacing (paper: 5-15 px)
constexpr std::array<const char*, 3> kStages = {"vertex_estimation", "segment_graph",
                                                "curve_construction"};
constexpr std::size_t kStageCount = kStages.size();

// One row of the paper's Table 1 and the analogue scene that stands in for it.
struct SceneCase {
  const char* paperScene;         // Table 1's model
  std::size_t paperTriangles;     // Table 1's mesh triangles
  std::size_t points;             // Table 1's input points, over all curves
  std::size_t curves;             // Table 1's number of curves
  std::array<double, 3> paperMs;  // vertex estimation, segment graph, curve construction
  double paperTotalMs;
  const char* file;          // in the mesh folder (decimated: the cache file written)
  const char* decimateFrom;  // nullptr, or the file decimated to paperTriangles
  const char* builtin;       // quick runs: "sphere" or "torus" instead of a file
};

// Table 1 of skippy.txt, in its order, with the analogue meshes of issue 10.
const std::array<SceneCase, 7> kScenes = {{
    {"Kraken", 72'236, 606, 8, {71, 9, 18}, 98, "bunny70k.obj", nullptr, nullptr},
    {"Curve art", 41'328, 348, 3, {15, 9, 10}, 34, "armadillo52k.off", nullptr, "torus"},
    {"Medusa",
     477'280,
     1810,
     36,
     {1921, 176, 11},
     2108,
     "dragon477k.off",
     "dragon870k.ply",
     nullptr},
    {"Tree", 81'132, 3689, 35, {319, 53, 57}, 429, "elephant89k.off", nullptr, nullptr},
    {"City", 3'588, 192, 1, {12, 4, 2}, 16, "bunny3k.off", nullptr, "sphere"},
    {"Lucy", 139'940, 665, 1, {118, 305, 715}, 1138, "dragon140k.off", "dragon870k.ply", nullptr},
    {"Snake cup", 10'240, 615, 1, {49, 9, 15}, 73, "homer10k.off", nullptr, nullptr},
}};

constexpr std::size_t kTargetMaxTriangles = 140'000;  // stroke targets hold up to ~Lucy
constexpr double kMedianTargetMs = 16.0;
constexpr double kP95TargetMs = 33.0;
constexpr double kPaperSpeedup = 10.0;
constexpr double kFieldTargetMs = 2000.0;
constexpr double kFieldTargetBytes = 1024.0 * 1024.0 * 1024.0;

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

long peakRssKiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

void writeOff(const mesh::TriangleMesh& m, const std::filesystem::path& path) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << std::setprecision(17) << "OFF\n"
        << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
    for (const Vec3& v : m.vertices) {
      out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    }
    for (const Vec3i& t : m.triangles) {
      out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    }
    if (!out) {
      throw InputError("skippy bench: cannot write " + tmp.string());
    }
  }
  std::filesystem::rename(tmp, path);
}

// The scene's mesh file, decimating (once, deterministically) when it is a decimated dragon.
std::filesystem::path sceneFile(const SceneCase& c, const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / c.file;
  if (c.decimateFrom == nullptr || std::filesystem::is_regular_file(path)) {
    return path;
  }
  const auto start = std::chrono::steady_clock::now();
  const mesh::TriangleMesh source = mesh::importMesh(dir / c.decimateFrom);
  const mesh::DecimateResult r = mesh::decimate(source, {.targetTriangles = c.paperTriangles});
  writeOff(r.mesh, path);
  std::cout << "  decimated " << c.decimateFrom << " (" << source.triangles.size() << " tris) to "
            << c.file << " (" << r.mesh.triangles.size() << " tris, error " << std::setprecision(3)
            << r.error << ") in " << std::fixed << std::setprecision(0) << msSince(start) << " ms\n"
            << std::defaultfloat;
  return path;
}

// Quick runs: built-in meshes of about the scene's size, nothing downloaded.
session::MeshSpec builtinSpec(const SceneCase& c) {
  if (std::string(c.builtin) == "torus") {
    return {"builtin:torus", {{"resolution", 96}}, Mat4::Identity()};
  }
  return {"builtin:sphere", {{"resolution", 48}}, Mat4::Identity()};
}

// A point on curve k of `count` wrapping the box: a helix around its vertical (y) axis just
// outside the box (radius 1.05-1.25 half extents), over the middle 80 % of its height, `turns`
// turns, phase offsets by the golden angle so that the curves differ.
Vec3 wrapPoint(const geometry::BoundingBox& box, std::size_t k, double turns, double s) {
  const Vec3 c = box.center();
  const Vec3 half = 0.5 * (box.max - box.min);
  const double grow = 1.05 + 0.1 * static_cast<double>(k % 3);
  const double phase = 2.399963 * static_cast<double>(k);
  const double angle = phase + 2.0 * std::numbers::pi * turns * s;
  const double up = (k % 2 == 0) ? s : 1.0 - s;
  return {c.x() + grow * half.x() * std::cos(angle), box.min.y() + (0.1 + 0.8 * up) * 2 * half.y(),
          c.z() + grow * half.z() * std::sin(angle)};
}

// `n` stroke pixels exactly kSpacingPx apart along the projection of a wrapping curve (the
// tool's resampling keeps all n): as many turns as the length needs.
std::vector<Vec2> wrappingStroke(const geometry::BoundingBox& box, const view::Camera& camera,
                                 std::size_t k, std::size_t n) {
  for (double turns = 0.5;; turns *= 1.5) {
    const auto dense = static_cast<std::size_t>(2000.0 * turns) + 200;
    std::vector<Vec2> out;
    Vec2 prev = camera.project(wrapPoint(box, k, turns, 0.0)).head<2>();
    out.push_back(prev);
    double carried = 0.0;  // arc length since the last emitted point
    for (std::size_t i = 1; i <= dense && out.size() < n; ++i) {
      const double s = static_cast<double>(i) / static_cast<double>(dense);
      const Vec2 p = camera.project(wrapPoint(box, k, turns, s)).head<2>();
      double seg = (p - prev).norm();
      Vec2 from = prev;
      while (carried + seg >= kSpacingPx && out.size() < n) {
        const double take = kSpacingPx - carried;
        from = from + (p - from) * (take / seg);
        out.push_back(from);
        seg -= take;
        carried = 0.0;
      }
      carried += seg;
      prev = p;
    }
    if (out.size() == n || turns > 1000.0) {
      return out;
    }
  }
}

session::StrokeEvent strokeEvent(const std::vector<Vec2>& pixels) {
  session::StrokeEvent e;
  e.tool = "skip";
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    e.stroke.points.push_back({pixels[i], 4.0 * static_cast<double>(i), 1.0});
  }
  return e;
}

// What one scene measured.
struct SceneResult {
  const SceneCase* c = nullptr;
  std::string mesh;
  std::size_t triangles = 0;
  double loadMs = 0.0;
  double fieldMs = 0.0;
  std::size_t fieldBytes = 0;
  std::size_t fieldVoxels = 0;
  double voxelSize = 0.0;
  double occlusionMs = 0.0;    // the renderer's one-time ambient occlusion of the mesh
  double meanOpenShare = 0.0;  // its mean over the vertices
  bool strokesRun = false;
  std::vector<double> strokeMs;                  // per stroke: median over repetitions
  std::vector<std::size_t> strokePoints;         // per stroke
  std::array<double, kStageCount> stageMs = {};  // summed over strokes (of the medians' runs)
  double totalMs = 0.0;
  long peakRssKiB = 0;
  std::vector<std::string> failures;  // strokes the tool refused (InputError)
};

double stageTime(const tools::StageTimes& stages, const std::string& name) {
  double ms = 0.0;
  for (const auto& [stage, t] : stages) {
    if (stage == name) {
      ms += t;
    }
  }
  return ms;
}

SceneResult runScene(const SceneCase& c, const SkippyBenchOptions& options, bool haveTool) {
  SceneResult r;
  r.c = &c;
  session::SceneSpec spec;
  if (options.quick) {
    spec.layers.push_back({"base", {builtinSpec(c)}});
    r.mesh = spec.layers[0].meshes[0].source;
  } else {
    const std::filesystem::path file = sceneFile(c, options.meshDir);
    spec.layers.push_back({"base", {{file.string(), nlohmann::json::object(), Mat4::Identity()}}});
    r.mesh = c.file;
  }
  auto start = std::chrono::steady_clock::now();
  session::Session s(spec);
  r.loadMs = msSince(start);
  const document::SceneMesh& sceneMesh = s.document().layers.front().meshes.front();
  r.triangles = sceneMesh.mesh->triangles.size();

  // The one-time per-object distance field, timed on its own: the cache's build, and in a full
  // run two more of the same field (the median of the three; the machine may be shared).
  start = std::chrono::steady_clock::now();
  const scene::DistanceField& field = s.cache().distanceField(s.document(), sceneMesh.id);
  std::vector<double> fieldMs = {msSince(start)};
  for (int rep = 0; rep < (options.quick ? 0 : 2); ++rep) {
    start = std::chrono::steady_clock::now();
    const scene::DistanceField again(*sceneMesh.mesh);
    fieldMs.push_back(msSince(start));
  }
  r.fieldMs = quantile(fieldMs, 0.5);
  r.fieldBytes = field.memoryBytes();
  r.fieldVoxels = field.activeVoxels();
  r.voxelSize = field.voxelSize();
  start = std::chrono::steady_clock::now();
  const std::vector<float> open = scene::meshAmbientOcclusion(*sceneMesh.mesh);
  r.occlusionMs = msSince(start);
  for (const float a : open) {
    r.meanOpenShare += a / static_cast<double>(open.size());
  }

  if (haveTool) {
    const geometry::BoundingBox box = sceneMesh.mesh->bounds();
    const view::Camera camera = view::frameBounds(box, kWidth, kHeight);
    s.apply(session::CameraEvent{camera});
    const std::size_t reps = options.quick ? 1 : 3;
    const std::size_t points = options.quick ? std::min<std::size_t>(c.points, 200) : c.points;
    const std::size_t curves = std::min(c.curves, points / 8);
    for (std::size_t k = 0; k < curves; ++k) {
      const std::size_t n = points / curves + (k < points % curves ? 1 : 0);
      const session::StrokeEvent e = strokeEvent(wrappingStroke(box, camera, k, n));
      std::vector<std::pair<double, tools::StageTimes>> runs;
      for (std::size_t rep = 0; rep < reps; ++rep) {
        if (rep > 0) {
          s.apply(session::CommandEvent{"undo", nlohmann::json::object()});
        }
        try {
          s.apply(e);
        } catch (const InputError& error) {
          r.failures.push_back("stroke " + std::to_string(k) + ": " + error.what());
          break;
        }
        runs.emplace_back(s.timings().back().wallMs, s.timings().back().stages);
      }
      if (runs.empty()) {
        continue;
      }
      std::sort(runs.begin(), runs.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      const auto& median = runs[runs.size() / 2];
      r.strokeMs.push_back(median.first);
      r.strokePoints.push_back(e.stroke.points.size());
      for (std::size_t st = 0; st < kStageCount; ++st) {
        r.stageMs[st] += stageTime(median.second, kStages[st]);
      }
      r.totalMs += median.first;
    }
    r.strokesRun = true;
  }
  r.peakRssKiB = peakRssKiB();
  return r;
}

}  // namespace

int runSkippyBench(const SkippyBenchOptions& options) {
  std::cout << "skein bench skippy: Skippy's Table 1 on analogue scenes, "
            << std::thread::hardware_concurrency() << " cores"
            << (options.quick ? " (quick: built-in meshes, one repetition, capped points)" : "")
            << '\n';
  std::vector<const SceneCase*> cases;
  if (options.quick) {
    for (const SceneCase& c : kScenes) {
      if (c.builtin != nullptr) {
        cases.push_back(&c);
      }
    }
  } else {
    std::vector<std::string> missing;
    for (const SceneCase& c : kScenes) {
      const char* needed = c.decimateFrom != nullptr ? c.decimateFrom : c.file;
      const std::string path = (options.meshDir / needed).string();
      if (!std::filesystem::is_regular_file(options.meshDir / needed) &&
          !std::filesystem::is_regular_file(options.meshDir / c.file) &&
          std::find(missing.begin(), missing.end(), path) == missing.end()) {
        missing.push_back(path);
      }
    }
    if (!missing.empty()) {
      std::string list;
      for (const std::string& m : missing) {
        list += "\n  " + m;
      }
      const std::string message = "benchmark meshes not found:" + list +
                                  "\nfetch them with: scripts/fetch_bench_meshes.sh " +
                                  options.meshDir.string();
      if (!options.skipWhenMissing) {
        throw InputError("skein bench skippy: " + message);
      }
      std::cout << "skipping skippy (" << message << ")\n";
      return 0;
    }
    for (const SceneCase& c : kScenes) {
      cases.push_back(&c);
    }
  }

  if (!options.scene.empty()) {
    const auto lower = [](std::string text) {
      std::transform(text.begin(), text.end(), text.begin(),
                     [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      return text;
    };
    std::string names;
    for (const SceneCase& c : kScenes) {
      names += std::string(names.empty() ? "" : ", ") + c.paperScene;
    }
    std::erase_if(cases,
                  [&](const SceneCase* c) { return lower(c->paperScene) != lower(options.scene); });
    if (cases.empty()) {
      throw InputError("skein bench skippy: --scene: expected one of " + names +
                       (options.quick ? " (quick runs have the built-in ones)" : "") +
                       ", found \"" + options.scene + "\"");
    }
  }

  const session::Session probe(session::SceneSpec{});
  const std::vector<std::string> tools = probe.tools().names();
  const bool haveTool = std::find(tools.begin(), tools.end(), "skip") != tools.end();
  if (!haveTool) {
    std::cout << "the skip tool is not in this build: timing the distance fields only\n";
  }

  std::vector<SceneResult> results;
  for (const SceneCase* c : cases) {
    std::cout << "  " << c->paperScene << " ..." << std::flush;
    results.push_back(runScene(*c, options, haveTool));
    std::cout << " done\n";
  }

  // The table.
  bool ok = true;
  nlohmann::json report = {{"cores", std::thread::hardware_concurrency()},
                           {"quick", options.quick},
                           {"skip_tool", haveTool},
                           {"scenes", nlohmann::json::array()}};
  std::cout << std::fixed;
  std::cout
      << "\n| scene (paper) | mesh | tris | points / curves | vertex est. | segment graph"
         " | curve constr. | total (paper) | per stroke median / p95 | field ms / MiB | AO ms |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const SceneResult& r : results) {
    const SceneCase& c = *r.c;
    const double median = quantile(r.strokeMs, 0.5);
    const double p95 = quantile(r.strokeMs, 0.95);
    const double fieldMiB = static_cast<double>(r.fieldBytes) / (1024.0 * 1024.0);
    std::size_t points = 0;
    for (const std::size_t p : r.strokePoints) {
      points += p;
    }
    std::ostringstream row;
    row << std::fixed << std::setprecision(1) << "| " << c.paperScene << " | " << r.mesh << " | "
        << r.triangles << " | " << points << " / " << r.strokePoints.size() << " | ";
    for (std::size_t st = 0; st < kStageCount; ++st) {
      row << r.stageMs[st] << " (" << std::setprecision(0) << c.paperMs[st] << std::setprecision(1)
          << ") | ";
    }
    row << r.totalMs << " (" << std::setprecision(0) << c.paperTotalMs << std::setprecision(1)
        << ") | " << median << " / " << p95 << " | " << r.fieldMs << " / " << fieldMiB << " | "
        << r.occlusionMs << " |";

    std::vector<std::string> misses;
    if (!options.quick && r.strokesRun) {
      if (r.triangles <= kTargetMaxTriangles && median > kMedianTargetMs) {
        misses.emplace_back("median > 16 ms");
      }
      if (r.triangles <= kTargetMaxTriangles && p95 > kP95TargetMs) {
        misses.emplace_back("p95 > 33 ms");
      }
      if (r.totalMs * kPaperSpeedup > c.paperTotalMs) {
        misses.emplace_back("total not 10x below the paper's");
      }
    }
    for (const std::string& f : r.failures) {
      misses.push_back("failed: " + f);
    }
    if (!options.quick && r.triangles > kTargetMaxTriangles &&
        (r.fieldMs > kFieldTargetMs || static_cast<double>(r.fieldBytes) > kFieldTargetBytes)) {
      misses.emplace_back("distance field > 2 s or > 1 GB");
    }
    ok = ok && misses.empty();
    std::cout << row.str();
    for (const std::string& m : misses) {
      std::cout << "  MISSED: " << m;
    }
    std::cout << '\n';

    nlohmann::json scene = {
        {"paper_scene", c.paperScene},
        {"mesh", r.mesh},
        {"triangles", r.triangles},
        {"paper_triangles", c.paperTriangles},
        {"load_ms", r.loadMs},
        {"distance_field",
         {{"ms", r.fieldMs},
          {"bytes", r.fieldBytes},
          {"active_voxels", r.fieldVoxels},
          {"voxel_size", r.voxelSize}}},
        {"ambient_occlusion", {{"ms", r.occlusionMs}, {"mean_open", r.meanOpenShare}}},
        {"paper_total_ms", c.paperTotalMs},
        {"peak_rss_kib", r.peakRssKiB},
        {"missed", misses}};
    if (r.strokesRun) {
      scene["strokes"] = {{"points", r.strokePoints}, {"ms", r.strokeMs}};
      scene["total_ms"] = r.totalMs;
      scene["stroke_median_ms"] = median;
      scene["stroke_p95_ms"] = p95;
      for (std::size_t st = 0; st < kStageCount; ++st) {
        scene["stages_ms"][kStages[st]] = r.stageMs[st];
        scene["paper_stages_ms"][kStages[st]] = c.paperMs[st];
      }
    }
    report["scenes"].push_back(scene);
  }
  const long peak = peakRssKiB();
  report["peak_rss_kib"] = peak;
  std::cout << "\nStage times are summed over a scene's strokes (the paper's in brackets); a"
               " stroke's time is the whole Session::apply (median of "
            << (options.quick ? 1 : 3) << " runs). Peak memory (getrusage): " << peak / 1024
            << " MiB.\n"
            << std::defaultfloat;
  if (options.jsonOut) {
    std::ofstream out(*options.jsonOut);
    out << report.dump(2) << '\n';
  }
  if (!options.quick && !ok) {
    std::cout << "skein bench skippy: some targets were missed\n";
    return 1;
  }
  return 0;
}

std::vector<GateCase> skippyGateCases() {
  // Curve art's quick-run stand-in: the built-in torus, framed, one wrapping stroke of 200
  // points (as its quick run caps them).
  const SceneCase& c = kScenes[1];
  session::SceneSpec spec;
  spec.layers.push_back({"base", {builtinSpec(c)}});
  const session::Session probe(spec);
  const geometry::BoundingBox box = probe.document().layers.front().meshes.front().mesh->bounds();
  const view::Camera camera = view::frameBounds(box, kWidth, kHeight);
  return {{"skip/wrapping_stroke_200",
           spec,
           {session::CameraEvent{camera}},
           strokeEvent(wrappingStroke(box, camera, 0, 200))}};
}

}  // namespace skein::bench
