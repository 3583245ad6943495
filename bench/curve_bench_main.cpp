// skein_curve_bench: the curve and 3D-method benchmarks on their own (no benchmark meshes
// needed). Takes Google Benchmark's flags (--benchmark_filter, --benchmark_min_time, ...).

#include "curve_bench.h"
#include "methods3d_bench.h"
#include "shell_inference_bench.h"

#include <benchmark/benchmark.h>

int main(int argc, char** argv) {
  skein::bench::registerCurveBenchmarks();
  skein::bench::registerMethods3dBenchmarks();
  skein::bench::registerShellInferenceBenchmarks();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
