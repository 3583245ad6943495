#include "ratio_gate.h"

#include "bare_embree.h"
#include "gate_case.h"

#include "skein/error.h"
#include "skein/mesh/primitives.h"
#include "skein/scene/ray_scene.h"
#include "skein/view/framing.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

namespace skein::bench {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// A measurement: runs the work once and returns the ms of its timed part.
using Timer = std::function<double()>;

// Times all of f.
Timer timed(const std::function<void()>& f) {
  return [f] {
    const auto start = Clock::now();
    f();
    return msSince(start);
  };
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The reference computation: the distances from 1,024 points to a closed polyline of 256
// segments, in plain C++ (no Skein or library code, so no change to Skein moves it), then a
// sort of the distances: floating point, branches and cache traffic, as the engines' work has.
// About 1 ms on a 2.1 GHz core.
double referenceWork() {
  constexpr std::size_t kSegments = 256;
  constexpr std::size_t kPoints = 1024;
  std::array<std::array<double, 3>, kSegments + 1> poly{};
  for (std::size_t i = 0; i <= kSegments; ++i) {
    const double t = 6.283185307179586 * static_cast<double>(i) / kSegments;
    poly[i] = {std::cos(t) * (1.0 + 0.3 * std::cos(5 * t)), std::sin(t), 0.2 * std::sin(3 * t)};
  }
  std::vector<double> d(kPoints);
  std::uint64_t state = 88172645463325252ULL;  // xorshift64: the same points every run
  const auto next = [&state] {
    state ^= state << 13U;
    state ^= state >> 7U;
    state ^= state << 17U;
    return static_cast<double>(state >> 11U) * 0x1.0p-53 * 3.0 - 1.5;
  };
  for (std::size_t k = 0; k < kPoints; ++k) {
    const std::array<double, 3> p = {next(), next(), next()};
    double best = 1e300;
    for (std::size_t i = 0; i < kSegments; ++i) {
      const auto& a = poly[i];
      const auto& b = poly[i + 1];
      const std::array<double, 3> ab = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const std::array<double, 3> ap = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
      const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
      const double t = std::clamp((ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / len2, 0.0, 1.0);
      const std::array<double, 3> q = {ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]};
      best = std::min(best, q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    }
    d[k] = std::sqrt(best);
  }
  std::sort(d.begin(), d.end());
  return d[kPoints / 2];
}

// Subject against reference over `rounds` rounds. A round runs the two `runs` times each,
// alternately, and takes the fastest of each: the time without another process's interruptions,
// measured under the same conditions for both (both are short, a millisecond or so).
GateRatio measurePair(const Timer& subject, const Timer& reference, int rounds, int runs) {
  std::vector<double> ratios;
  GateRatio r;
  r.subjectMs = 1e300;
  r.referenceMs = 1e300;
  for (int i = 0; i < rounds; ++i) {
    double s = 1e300;
    double ref = 1e300;
    for (int k = 0; k < runs; ++k) {
      s = std::min(s, subject());
      ref = std::min(ref, reference());
    }
    r.subjectMs = std::min(r.subjectMs, s);
    r.referenceMs = std::min(r.referenceMs, ref);
    ratios.push_back(s / ref);
  }
  r.ratio = median(ratios);
  const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
  r.spread = (*hi - *lo) / r.ratio;
  return r;
}

void measureRays(const GateOptions& options, int rounds, std::map<std::string, GateRatio>& out) {
  const bool firstHit =
      options.only.empty() || std::string("ray/first_hit").rfind(options.only, 0) == 0;
  const bool allHits =
      options.only.empty() || std::string("ray/all_hits").rfind(options.only, 0) == 0;
  if (!firstHit && !allHits) {
    return;
  }
  // The 10K sphere of skein bench --quick, 20,000 rays through random pixels of a framing view.
  const auto mesh =
      std::make_shared<const mesh::TriangleMesh>(mesh::sphere({1.0, Vec3::Zero(), 100}));
  scene::RayScene scene;
  scene.add(mesh);
  const std::unique_ptr<RTCDeviceTy, decltype(&rtcReleaseDevice)> device(rtcNewDevice(nullptr),
                                                                         &rtcReleaseDevice);
  const BareEmbree bare(device.get(), *mesh);
  const view::Camera camera = view::frameBounds(mesh->bounds(), 1280, 800);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(0.0, 1280.0);
  std::uniform_real_distribution<double> y(0.0, 800.0);
  std::vector<geometry::Ray> rays;
  for (int i = 0; i < 20000; ++i) {
    rays.push_back(camera.rayThroughPixel({x(rng), y(rng)}));
  }
  double sink = 0.0;
  if (firstHit) {
    out["ray/first_hit"] = measurePair(timed([&] {
                                         for (const geometry::Ray& r : rays) {
                                           const auto hit = scene.firstHit(r);
                                           sink += hit ? hit->t : 0.0;
                                         }
                                       }),
                                       timed([&] {
                                         for (const geometry::Ray& r : rays) {
                                           sink += bare.firstHit(r);
                                         }
                                       }),
                                       rounds, 5);
  }
  if (allHits) {
    std::vector<float> scratch;
    out["ray/all_hits"] = measurePair(timed([&] {
                                        for (const geometry::Ray& r : rays) {
                                          sink += static_cast<double>(scene.allHits(r).size());
                                        }
                                      }),
                                      timed([&] {
                                        for (const geometry::Ray& r : rays) {
                                          sink += static_cast<double>(bare.allHits(r, scratch));
                                        }
                                      }),
                                      rounds, 5);
  }
  benchmark::DoNotOptimize(sink);  // keeps the queries from being optimised away
}

void measureCase(const GateCase& c, int rounds, std::map<std::string, GateRatio>& out) {
  session::Session s(c.scene);
  for (const session::Event& e : c.setUp) {
    s.apply(e);
  }
  const session::CommandEvent undo{"undo", nlohmann::json::object()};
  // The first apply builds what the caches keep (ray scenes, distance fields, contours).
  s.apply(c.timed);
  s.apply(undo);
  double sink = 0.0;
  const Timer subject = [&] {
    const auto start = Clock::now();
    s.apply(c.timed);
    const double ms = msSince(start);
    s.apply(undo);  // untimed: back to the document the case set up
    return ms;
  };
  const Timer reference = timed([&sink] { sink += referenceWork(); });
  out[c.name] = measurePair(subject, reference, rounds, 5);
  benchmark::DoNotOptimize(sink);
}

nlohmann::json readBaseline(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError("benchmark gate: cannot read the baseline " + path.string() +
                     " (run from the checkout's root, pass --baseline FILE, or write one with "
                     "skein bench gate --write-baseline)");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("benchmark gate: " + path.string() + " is not JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("ratios") || !j["ratios"].is_object() ||
      !j.contains("tolerance") || !j["tolerance"].is_number()) {
    throw InputError("benchmark gate: " + path.string() +
                     " should be an object with \"tolerance\" (a number) and \"ratios\" (an "
                     "object of name: ratio)");
  }
  for (const auto& [name, value] : j["ratios"].items()) {
    if (!value.is_number() || !(value.get<double>() > 0.0)) {
      throw InputError("benchmark gate: " + path.string() + ": ratio \"" + name +
                       "\" should be a positive number, found " + value.dump());
    }
  }
  return j;
}

}  // namespace

std::map<std::string, GateRatio> measureGateRatios(const GateOptions& options) {
  const int rounds = options.quick ? 7 : 21;
  std::map<std::string, GateRatio> out;
  measureRays(options, rounds, out);
  std::vector<GateCase> cases = toolGateCases();
  for (auto* more : {&shellGateCases, &skippyGateCases}) {
    for (GateCase& c : more()) {
      cases.push_back(std::move(c));
    }
  }
  for (const GateCase& c : cases) {
    if (options.only.empty() || c.name.rfind(options.only, 0) == 0) {
      measureCase(c, rounds, out);
    }
  }
  return out;
}

int runRatioGate(const GateOptions& options) {
  nlohmann::json baseline;
  if (!options.write) {
    baseline = readBaseline(options.baseline);
  }
  const auto start = Clock::now();
  const std::map<std::string, GateRatio> measured = measureGateRatios(options);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const unsigned cores = std::thread::hardware_concurrency();
  if (options.write) {
    nlohmann::json j = {
        {"about",
         "skein bench's gate (bench/ratio_gate.h): each ratio is a time over one measured in the "
         "same process; a run fails when a ratio is more than `tolerance` above its value here. "
         "Rewrite with: skein bench gate --write-baseline (Release build, idle machine)."},
        {"machine", std::to_string(cores) + " cores"},
        {"tolerance", 0.30},
        {"ratios", nlohmann::json::object()}};
    if (std::filesystem::exists(options.baseline)) {
      const nlohmann::json old = readBaseline(options.baseline);
      j["tolerance"] = old["tolerance"];
      if (!options.only.empty()) {
        j["ratios"] = old["ratios"];  // a partial run rewrites only its own ratios
      }
    }
    for (const auto& [name, r] : measured) {
      j["ratios"][name] = std::round(r.ratio * 1e4) / 1e4;
    }
    std::ofstream out(options.baseline);
    out << j.dump(2) << '\n';
    if (!out) {
      throw InputError("benchmark gate: cannot write " + options.baseline.string());
    }
    std::cout << "benchmark gate: wrote " << measured.size() << " ratios to "
              << options.baseline.string() << " (" << std::fixed << std::setprecision(0) << seconds
              << " s, " << cores << " cores)\n";
    return 0;
  }

  const double tolerance = baseline["tolerance"].get<double>();
  const nlohmann::json& ratios = baseline["ratios"];
  std::cout << "Benchmark gate (" << (options.quick ? "quick" : "full") << ", " << cores
            << " cores, " << std::fixed << std::setprecision(0) << seconds
            << " s): ratio = time / time measured beside it; fails above baseline x "
            << std::setprecision(2) << 1.0 + tolerance << " (" << options.baseline.string() << ")\n"
            << "  " << std::left << std::setw(34) << "ratio" << std::right << std::setw(9)
            << "measured" << std::setw(10) << "baseline" << std::setw(8) << "change" << std::setw(8)
            << "spread" << std::setw(11) << "subject" << std::setw(11) << "reference\n";
  int failures = 0;
  for (const auto& [name, r] : measured) {
    std::ostringstream row;
    row << "  " << std::left << std::setw(34) << name << std::right << std::fixed
        << std::setprecision(3) << std::setw(9) << r.ratio;
    if (!ratios.contains(name)) {
      row << "   (none)  NO BASELINE: add it with skein bench gate --write-baseline";
      ++failures;
    } else {
      const double base = ratios[name].get<double>();
      const double change = r.ratio / base - 1.0;
      row << std::setw(10) << base << std::setw(7) << std::setprecision(0) << 100.0 * change << "%"
          << std::setw(7) << 100.0 * r.spread << "%" << std::setprecision(2) << std::setw(8)
          << r.subjectMs << " ms" << std::setw(8) << r.referenceMs << " ms";
      if (change > tolerance) {
        row << "  REGRESSION";
        ++failures;
      }
    }
    std::cout << row.str() << '\n';
  }
  for (const auto& [name, value] : ratios.items()) {
    if (!measured.contains(name) && (options.only.empty() || name.rfind(options.only, 0) == 0)) {
      std::cout << "  " << std::left << std::setw(34) << name
                << "   not measured: the baseline names a ratio no case measures\n";
      ++failures;
    }
  }
  std::cout << "benchmark gate: " << (failures == 0 ? "OK" : "FAILED") << " ("
            << measured.size() - std::min<std::size_t>(measured.size(), failures) << " of "
            << measured.size() << " ratios within " << std::setprecision(0) << 100.0 * tolerance
            << " % of the baseline)\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace skein::bench
