#pragma once
// `skein bench`: mesh import and BVH build times for the benchmark meshes, and ray-query
// throughput (first hit, all hits; 1 and 2 threads) of Skein's query layer side by side with a
// bare Embree loop on the same rays.

#include <filesystem>
#include <optional>

namespace skein::bench {

struct BenchOptions {
  std::filesystem::path meshDir = "build/bench_meshes";  // where fetch_bench_meshes.sh puts them
  bool quick = false;  // fewer rays, shorter runs, missing meshes skipped, shares not checked
  std::optional<std::filesystem::path> jsonOut;  // Google Benchmark JSON report
};

// Runs the benchmarks and prints a summary. A full run returns 1 when a query benchmark keeps
// less than 80 % of bare Embree's throughput, 0 otherwise, and throws InputError when meshes are
// missing. A quick run (a smoke test) skips the missing meshes, runs on a built-in sphere when
// none is there, and returns 0 whatever the shares.
int runBenchmarks(const BenchOptions& options);

}  // namespace skein::bench
