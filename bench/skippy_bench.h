#pragma once
// `skein bench skippy`: Skippy's Table 1 (skippy.txt, Sec. 7) on analogue scenes of the same
// triangle counts: wrapping strokes with the paper's input point counts, timed per stage
// (vertex_estimation, segment_graph, curve_construction), per stroke and per scene, against the
// paper's totals; the one-time per-object distance field (time and memory) separately; peak
// memory. See docs/skippy.md, "Benchmark".

#include <filesystem>
#include <optional>
#include <string>

namespace skein::bench {

struct SkippyBenchOptions {
  std::filesystem::path meshDir = "build/bench_meshes";  // fetch_bench_meshes.sh's cache
  // Built-in meshes only (nothing downloaded), one repetition, targets not checked.
  bool quick = false;
  // A full run without the fetched meshes skips with a message (true) or throws (false).
  bool skipWhenMissing = false;
  std::optional<std::filesystem::path> jsonOut;  // the measured table as JSON
  // Only the scene of this name (Table 1's, e.g. "Tree"; case-insensitive); empty: every scene.
  // A filtered run checks only that scene's targets.
  std::string scene;
};

// Runs the scenes and prints the table. Returns 1 when a full run misses a target (per-stroke
// median <= 16 ms and p95 <= 33 ms on scenes up to 140K triangles, every scene's total >= 10x
// below the paper's, the 477K distance field <= 2 s and <= 1 GB), else 0. A full run throws
// InputError naming the missing meshes and the fetch command, unless skipWhenMissing. Writes the
// decimated dragons (dragon140k.off, dragon477k.off) into meshDir the first time.
int runSkippyBench(const SkippyBenchOptions& options);

}  // namespace skein::bench
