#include "curve_bench.h"

#include "skein/geometry/curve_fit.h"
#include "skein/geometry/stroke_average.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace skein::bench {
namespace {

using geometry::Polyline2;

// A pen stroke of n samples along a 400 px S-curve (one sine period, 120 px high) with sigma =
// 1 px noise (fixed seed); reversed when asked.
Polyline2 penStroke(int n, unsigned seed, bool reversed = false) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Polyline2 out;
  for (int i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) / (n - 1);
    out.emplace_back(50 + 400 * u + noise(rng),
                     200 + 60 * std::sin(2 * std::numbers::pi * u) + noise(rng));
  }
  if (reversed) {
    std::reverse(out.begin(), out.end());
  }
  return out;
}

// A 400 px V (two legs meeting at 53 degrees) of n samples with sigma = 1 px noise.
Polyline2 penV(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Polyline2 out;
  for (int i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) / (n - 1);
    const double x = 100 + 300 * u;
    const double y = 400 - 600 * std::abs(u - 0.5);
    out.emplace_back(x + noise(rng), y + noise(rng));
  }
  return out;
}

}  // namespace

void registerCurveBenchmarks() {
  for (const int n : {100, 500, 2000}) {
    benchmark::RegisterBenchmark(("CurveFit/S/" + std::to_string(n)).c_str(),
                                 [n](benchmark::State& state) {
                                   const Polyline2 stroke = penStroke(n, 1);
                                   geometry::CurveFit<2> fit;
                                   for (auto _ : state) {
                                     fit = geometry::fitCurve(stroke);
                                     benchmark::DoNotOptimize(fit);
                                   }
                                   state.counters["control_points"] = fit.controlPointCount;
                                   state.counters["solves"] = fit.iterations;
                                 })
        ->Unit(benchmark::kMillisecond);
  }
  // A drawn wave, clean (sigma 0) and noisy (sigma 1 px): 1000 px long, 30 px high, 250 px
  // wavelength, 500 samples. The fairness is lowered where the waves need it.
  for (const double sigma : {0.0, 1.0}) {
    benchmark::RegisterBenchmark(
        (std::string("CurveFit/Wave/500/sigma") + (sigma > 0 ? "1" : "0")).c_str(),
        [sigma](benchmark::State& state) {
          std::mt19937 rng(7);
          std::normal_distribution<double> noise(0.0, 1.0);
          Polyline2 stroke;
          for (int i = 0; i < 500; ++i) {
            const double x = 1000.0 * i / 499;
            stroke.emplace_back(
                100 + x + sigma * noise(rng),
                300 + 30 * std::cos(2 * std::numbers::pi * x / 250) + sigma * noise(rng));
          }
          geometry::CurveFit<2> fit;
          for (auto _ : state) {
            fit = geometry::fitCurve(stroke);
            benchmark::DoNotOptimize(fit);
          }
          state.counters["control_points"] = fit.controlPointCount;
          state.counters["solves"] = fit.iterations;
        })
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("CurveFit/V/500", [](benchmark::State& state) {
    const Polyline2 stroke = penV(500, 2);
    geometry::CurveFit<2> fit;
    for (auto _ : state) {
      fit = geometry::fitCurve(stroke);
      benchmark::DoNotOptimize(fit);
    }
    state.counters["control_points"] = fit.controlPointCount;
    state.counters["corners"] = static_cast<double>(fit.corners.size());
  })->Unit(benchmark::kMillisecond);
  // One refinement: the new 500-sample stroke (drawn back to front) against a 3-stroke estimate.
  benchmark::RegisterBenchmark("StrokeAverage/Refine/500", [](benchmark::State& state) {
    const geometry::StrokeEstimate<2> estimate = geometry::averageStrokes<2>(
        {penStroke(500, 3), penStroke(500, 4, true), penStroke(500, 5)});
    const Polyline2 stroke = penStroke(500, 6, true);
    for (auto _ : state) {
      benchmark::DoNotOptimize(geometry::refineEstimate(estimate, stroke));
    }
  })->Unit(benchmark::kMillisecond);
}

}  // namespace skein::bench
