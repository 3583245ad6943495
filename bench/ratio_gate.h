#pragma once
// The benchmark gate: ratios of times measured in one process, which hold on a noisy or slower
// machine where absolute times do not, compared with a committed baseline (bench/baseline.json).
//   ray/<query>        Skein's ray layer (scene::RayScene) against a bare Embree loop on the same
//                      rays and mesh (the built-in 10K sphere);
//   <engine>/<case>    one engine edit's apply() (gate_case.h) against a fixed reference
//                      computation that no Skein code takes part in (referenceWork()).
// Each ratio is the median over rounds of (subject time / reference time); a round runs the two
// alternately, five times each, and takes the fastest of each. A ratio more than `tolerance` (the
// baseline's, 30 %) above its baseline value fails the gate; a lower one only passes.

#include <filesystem>
#include <map>
#include <string>

namespace skein::bench {

struct GateOptions {
  std::filesystem::path baseline = "bench/baseline.json";  // read, or written with write
  bool quick = false;  // 7 rounds a ratio instead of 21 (CI's smoke run)
  bool write = false;  // measure and write the baseline instead of checking it
  std::string only;    // only the ratios whose name starts with this (empty: all)
};

struct GateRatio {
  double ratio = 0.0;        // median of the rounds' subject / reference
  double spread = 0.0;       // (largest - smallest round) / median: how noisy the rounds were
  double subjectMs = 0.0;    // the subject's fastest run
  double referenceMs = 0.0;  // the reference's fastest run
};

// Measures every gate ratio (by name).
std::map<std::string, GateRatio> measureGateRatios(const GateOptions& options);

// Measures the ratios, prints them against the baseline, and returns 1 when one is more than the
// baseline's tolerance above its baseline value, when the baseline lacks a measured ratio or has
// one no longer measured; 0 otherwise. With options.write, writes the baseline and returns 0.
// Throws InputError when the baseline file is missing or malformed (naming it).
int runRatioGate(const GateOptions& options);

}  // namespace skein::bench
