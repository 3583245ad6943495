#pragma once
// `skein bench`: mesh import and BVH build times for the benchmark meshes, and ray-query
// throughput (first hit, all hits; 1 and 2 threads) of Skein's query layer side by side with a
// bare Embree loop on the same rays.

#include <filesystem>
#include <optional>
#include <string>

namespace skein::bench {

struct BenchOptions {
  std::filesystem::path meshDir = "build/bench_meshes";  // where fetch_bench_meshes.sh puts them
  bool quick = false;  // fewer rays, shorter runs, missing meshes skipped, shares not checked
  std::optional<std::filesystem::path> jsonOut;  // Google Benchmark JSON report
  std::string only;  // strokes: only the edits whose names start with this ("shell/")
};

// Runs the benchmarks and prints a summary. A full run returns 1 when a query benchmark keeps
// less than 80 % of bare Embree's throughput, 0 otherwise, and throws InputError when meshes are
// missing. A quick run (a smoke test) skips the missing meshes, runs on a built-in sphere when
// none is there, and returns 0 whatever the shares.
int runBenchmarks(const BenchOptions& options);

// Every engine's stroke on each benchmark mesh once its fields exist (engine_stroke_bench.h),
// printed as a table. A full run returns 1 when a p95 misses the 5 ms target; any run returns 1
// when an edit fails. Missing meshes as runBenchmarks.
int runStrokeBenchmarks(const BenchOptions& options);

}  // namespace skein::bench
