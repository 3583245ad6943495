#pragma once
// Benchmarks of the curve geometry (stroke fitting, multi-stroke averaging), registered with
// Google Benchmark by `skein bench` and by the skein_curve_bench executable.

namespace skein::bench {

// Registers CurveFit/* and StrokeAverage/* (synthetic pen strokes, fixed seeds).
void registerCurveBenchmarks();

}  // namespace skein::bench
