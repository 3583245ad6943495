#pragma once
// Benchmarks of SecondSkin's inference (tools/shell/shell_inference.h): one stroke piece of each
// curve type over a 100K-triangle sphere, registered by `skein bench` and skein_curve_bench.

namespace skein::bench {

// Registers ShellInference/<type>/<samples> (200-sample pieces of known curves over the sphere,
// perspective camera, no known ends) and ShellInference/Fitness/200.
void registerShellInferenceBenchmarks();

}  // namespace skein::bench
