#pragma once
// Benchmarks of the 3D curve methods' geometry (symmetric and two-view epipolar reconstruction,
// projection onto sketch surfaces, sketchability, auto-tumble), registered by `skein bench` and
// by the skein_curve_bench executable.

namespace skein::bench {

// Registers Methods3d/* (500-sample strokes of known curves projected into fixed cameras).
void registerMethods3dBenchmarks();

}  // namespace skein::bench
