#include "engine_stroke_bench.h"

#include "gate_case.h"
#include "quantile.h"

#include "skein/error.h"
#include "skein/geometry/bounding_box.h"
#include "skein/session/session.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <utility>

namespace skein::bench {
namespace {

// The transform that puts `from` (centre and largest side) onto `onto`.
Mat4 fitInto(const geometry::BoundingBox& from, const geometry::BoundingBox& onto) {
  const double side = (from.max - from.min).maxCoeff();
  const double target = (onto.max - onto.min).maxCoeff();
  const double scale = side > 0.0 ? target / side : 1.0;
  Mat4 m = Mat4::Identity();
  m.topLeftCorner<3, 3>() *= scale;
  m.topRightCorner<3, 1>() = onto.center() - scale * from.center();
  return m;
}

// The case's scene with its first layer's first mesh replaced by `meshSource`, fitted into that
// mesh's box (`meshBox`: the benchmark mesh's own box).
session::SceneSpec onMesh(const GateCase& c, const session::MeshSpec& benchmarkMesh,
                          const geometry::BoundingBox& meshBox) {
  const session::Session probe(c.scene);
  const geometry::BoundingBox box = probe.document().layers.front().meshes.front().mesh->bounds();
  session::SceneSpec spec = c.scene;
  spec.layers.front().meshes.front() = benchmarkMesh;
  spec.layers.front().meshes.front().transform = fitInto(meshBox, box);
  return spec;
}

double elapsedMs(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::vector<EngineStrokeResult> runEngineStrokes(const std::string& label,
                                                 const session::MeshSpec& benchmarkMesh,
                                                 std::size_t repetitions, const std::string& only) {
  if (repetitions == 0) {
    throw InputError("runEngineStrokes: expected at least one repetition, got 0");
  }
  std::vector<GateCase> cases = toolGateCases();
  for (std::vector<GateCase> more : {shellGateCases(), skippyGateCases()}) {
    cases.insert(cases.end(), std::make_move_iterator(more.begin()),
                 std::make_move_iterator(more.end()));
  }
  session::SceneSpec alone;
  alone.layers.push_back({"base", {benchmarkMesh}});
  const geometry::BoundingBox meshBox =
      session::Session(alone).document().layers.front().meshes.front().mesh->bounds();
  std::vector<EngineStrokeResult> results;
  for (const GateCase& c : cases) {
    if (c.name.rfind(only, 0) != 0) {
      continue;
    }
    EngineStrokeResult r;
    r.caseName = c.name;
    r.mesh = label;
    try {
      session::Session s(onMesh(c, benchmarkMesh, meshBox));
      for (const session::Event& e : c.setUp) {
        s.apply(e);
      }
      const session::Event undo = session::CommandEvent{"undo", nlohmann::json::object()};
      auto t0 = std::chrono::steady_clock::now();
      s.apply(c.timed);
      r.firstMs = elapsedMs(t0);
      std::vector<double> wall;
      std::map<std::string, std::vector<double>> stages;
      for (std::size_t k = 0; k < repetitions; ++k) {
        s.apply(undo);
        t0 = std::chrono::steady_clock::now();
        s.apply(c.timed);
        wall.push_back(elapsedMs(t0));
        // The tool's stages, when the timed event has them (a command may record none).
        if (!s.timings().empty() && s.timings().back().index + 1 == s.events().size()) {
          for (const auto& [stage, ms] : s.timings().back().stages) {
            stages[stage].push_back(ms);
          }
        }
      }
      r.medianMs = quantile(wall, 0.5);
      r.p95Ms = quantile(wall, 0.95);
      for (auto& [stage, ms] : stages) {
        r.stageMedianMs[stage] = quantile(std::move(ms), 0.5);
      }
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    results.push_back(std::move(r));
  }
  return results;
}

bool reportEngineStrokes(const std::vector<EngineStrokeResult>& results) {
  std::cout << "\nEvery engine's stroke once the mesh's fields exist (the gate's edits on each "
               "mesh; target p95 <= "
            << kEngineStrokeP95TargetMs << " ms):\n"
            << "  " << std::left << std::setw(32) << "edit" << std::setw(11) << "mesh" << std::right
            << std::setw(10) << "first ms" << std::setw(11) << "median ms" << std::setw(9)
            << "p95 ms"
            << "  slowest stage\n";
  bool ok = true;
  for (const EngineStrokeResult& r : results) {
    std::cout << "  " << std::left << std::setw(32) << r.caseName << std::setw(11) << r.mesh
              << std::right << std::fixed << std::setprecision(2);
    if (!r.error.empty()) {
      ok = false;
      std::cout << "  FAILED: " << r.error << '\n';
      continue;
    }
    std::pair<std::string, double> slowest = {"-", 0.0};
    for (const auto& [stage, ms] : r.stageMedianMs) {
      slowest = ms > slowest.second ? std::make_pair(stage, ms) : slowest;
    }
    const bool met = r.p95Ms <= kEngineStrokeP95TargetMs;
    ok = ok && met;
    std::cout << std::setw(10) << r.firstMs << std::setw(11) << r.medianMs << std::setw(9)
              << r.p95Ms << "  " << slowest.first << " " << slowest.second << " ms"
              << (met ? "" : "  MISSES THE TARGET") << '\n';
  }
  return ok;
}

}  // namespace skein::bench
