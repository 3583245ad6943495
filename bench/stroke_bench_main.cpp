// skein_stroke_bench: the whole-stroke tool benchmarks on their own (no benchmark meshes needed;
// `skein bench` runs them too). Takes Google Benchmark's flags (--benchmark_filter, ...).

#include "shell_bench.h"
#include "tool_benchmarks.h"

#include <benchmark/benchmark.h>

int main(int argc, char** argv) {
  skein::bench::registerToolBenchmarks();
  skein::bench::registerShellBenchmarks();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
