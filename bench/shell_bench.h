#pragma once
// Benchmarks of the shell tool (SecondSkin): classification + inference of one stroke over a
// 100K-triangle base mesh, with its stages, registered by `skein bench` and skein_stroke_bench.

namespace skein::bench {

// Registers Shell/* (a tangent plane, a normal plane and a shell contour stroke of 120 samples).
void registerShellBenchmarks();

}  // namespace skein::bench
