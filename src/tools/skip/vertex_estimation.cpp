#include "skein/tools/skip/vertex_estimation.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"
#include "skein/geometry/slab_clip.h"
#include "skein/scene/level_set_ray.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace skein::tools::skip {

namespace {

constexpr double kMax = std::numeric_limits<double>::max();

// The far end of the rays: beyond every object of the workspace.
double farT(const SkipScene& scene, const geometry::Ray& ray) {
  if (scene.workspace.empty()) {
    return 0.0;
  }
  return (scene.workspace.center() - ray.origin).norm() + scene.workspace.diagonal();
}

// The part of [0, tFar] of the ray within `grow` of the box (of every object): where its points'
// distances can be below `grow` (an upper bound of the ray's minimum distance). The box grown by
// grow and a margin for the fields' error (5 % of grow, and 2 % of the box's diagonal, over two
// voxels of any object's field at the default resolution), by slabs; all of [0, tFar] when that
// part is empty.
std::pair<double, double> rayNear(const geometry::BoundingBox& box, const geometry::Ray& ray,
                                  double grow, double tFar) {
  const double margin = 0.05 * grow + 0.02 * box.diagonal();
  const Vec3 lo = box.min - Vec3::Constant(grow + margin);
  const Vec3 hi = box.max + Vec3::Constant(grow + margin);
  const auto near = std::isfinite(grow)
                        ? geometry::clipLineToBox<3>(ray.origin, ray.direction, lo, hi, 0.0, tFar)
                        : std::nullopt;
  return near.value_or(std::pair<double, double>(0.0, tFar));
}

// Heights below this use the exact hits instead of the isosurface march (the unsigned field is
// not accurate within about a voxel of the surface).
double exactHeightLimit(const SkipScene& scene) {
  const double voxel = scene.voxelSize();
  return voxel > 0.0 ? 2.0 * voxel : 1e-3 * scene.unitScale();
}

}  // namespace

std::vector<Vec2> resampleStroke(const std::vector<Vec2>& pixels, double spacingPx) {
  if (!std::isfinite(spacingPx) || spacingPx <= 0.0) {
    throw InputError("skip: expected a sample spacing > 0 px, got " + std::to_string(spacingPx));
  }
  std::vector<Vec2> distinct;
  for (const Vec2& p : pixels) {
    if (!allFinite(p)) {
      throw InputError("skip: stroke point " + std::to_string(distinct.size()) + " is not finite");
    }
    if (distinct.empty() || (p - distinct.back()).norm() > 1e-9) {
      distinct.push_back(p);
    }
  }
  if (distinct.size() < 2) {
    throw InputError("skip: expected a stroke of at least 2 distinct points, got " +
                     std::to_string(distinct.size()));
  }
  const std::vector<double> arc = geometry::cumulativeArcLength<2>(distinct);
  const double length = arc.back();
  std::vector<Vec2> out;
  for (double s = 0.0; s < length; s += spacingPx) {
    out.push_back(geometry::pointAtArcLength<2>(distinct, arc, s));
  }
  const double last = spacingPx * static_cast<double>(out.size() - 1);
  if (out.size() == 1 || length - last > 0.5 * spacingPx) {
    out.push_back(distinct.back());
  } else {
    out.back() = distinct.back();
  }
  return out;
}

std::pair<double, double> rayDistance(const geometry::Ray& ray, double tMin, double tMax,
                                      const std::function<double(const Vec3&)>& distance,
                                      double tolerance) {
  // Branch and bound on the 1-Lipschitz f(t) = distance(ray.at(t)): on [a, b] the minimum is at
  // least (f(a) + f(b) - (b - a)) / 2. Refine the interval of lowest bound until no interval can
  // beat the best value by more than the tolerance, or 2 % of it far from the geometry (an off
  // sequence's height: 2 % of a curve's clearance is not visible, and it saves a fifth of the
  // lookups).
  struct Interval {
    double a, b, fa, fb, bound;  // bound: at least the minimum over [a, b]
  };
  const auto make = [](double a, double b, double fa, double fb) {
    return Interval{a, b, fa, fb, 0.5 * (fa + fb - (b - a))};
  };
  const auto lowest = [](const Interval& x, const Interval& y) { return x.bound > y.bound; };
  auto f = [&](double t) { return distance(ray.at(t)); };
  tMin = std::max(tMin, 0.0);
  tMax = std::max(tMax, tMin);
  double best = f(tMin);
  double bestT = tMin;
  if (tMax == tMin) {
    return {best, bestT};
  }
  // A min-heap by bound, on this thread's scratch vector (no allocation a ray once it has grown).
  thread_local std::vector<Interval> heap;
  heap.clear();
  constexpr int kInitial = 16;
  double prevT = tMin;
  double prevF = best;
  for (int k = 1; k <= kInitial; ++k) {
    const double t = tMin + (tMax - tMin) * k / kInitial;
    const double ft = f(t);
    if (ft < best) {
      best = ft;
      bestT = t;
    }
    heap.push_back(make(prevT, t, prevF, ft));
    prevT = t;
    prevF = ft;
  }
  std::make_heap(heap.begin(), heap.end(), lowest);
  for (int iteration = 0; iteration < 4096 && !heap.empty(); ++iteration) {
    const Interval top = heap.front();
    const double tol = std::max(tolerance, 2e-2 * best);
    if (top.bound >= best - tol) {
      break;
    }
    std::pop_heap(heap.begin(), heap.end(), lowest);
    heap.pop_back();
    const double mid = 0.5 * (top.a + top.b);
    const double fm = f(mid);
    if (fm < best) {
      best = fm;
      bestT = mid;
    }
    heap.push_back(make(top.a, mid, top.fa, fm));
    std::push_heap(heap.begin(), heap.end(), lowest);
    heap.push_back(make(mid, top.b, fm, top.fb));
    std::push_heap(heap.begin(), heap.end(), lowest);
  }
  return {best, bestT};
}

namespace {

// One sample's ray and what it meets.
RaySample castRay(const SkipScene& scene, const view::Camera& camera, const Vec2& pixel,
                  const SkipOptions& options, const std::function<double(const Vec3&)>& distance,
                  double tolerance) {
  RaySample s;
  s.pixel = pixel;
  s.ray = camera.rayThroughPixel(pixel);
  if (scene.rays != nullptr && !options.noIntersect) {
    for (const scene::Hit& hit : scene.rays->allHits(s.ray)) {
      s.hitT.push_back(hit.t);
      s.hitFront.push_back(hit.frontFacing);
      s.hitNormal.push_back(hit.normal);
    }
  }
  if (!s.hitT.empty()) {
    s.rayDistance = 0.0;
    s.closestT = s.hitT.front();
  } else if (scene.workspace.empty()) {
    s.rayDistance = kMax;
    s.closestT = 0.0;
  } else {
    // First with the fields' lower bound beyond their far levels (no exact queries there: the
    // bound of an interval stays a bound, and values at least the reach never win); exactly
    // only when the ray stays beyond the reach.
    const double reach = scene.farReach();
    const double tFar = farT(scene, s.ray);
    const auto bounded = [&scene](const Vec3& p) { return scene.distance(p, 0.0); };
    // Where the ray comes nearest the workspace's centre: its value there bounds the minimum.
    const double tCentre =
        std::clamp((scene.workspace.center() - s.ray.origin).dot(s.ray.direction), 0.0, tFar);
    std::pair<double, double> found(kMax, 0.0);
    if (reach > 0.0) {
      // A bounded value below the reach is exact; else the minimum, if below the reach, is too.
      const double bound = std::min(bounded(s.ray.at(tCentre)), reach);
      const auto [t0, t1] = rayNear(scene.workspace, s.ray, bound, tFar);
      found = rayDistance(s.ray, t0, t1, bounded, tolerance);
    }
    if (!(found.first < reach)) {
      const auto [t0, t1] = rayNear(scene.workspace, s.ray, distance(s.ray.at(tCentre)), tFar);
      found = rayDistance(s.ray, t0, t1, distance, tolerance);
    }
    s.rayDistance = found.first;
    s.closestT = found.second;
  }
  return s;
}

}  // namespace

std::vector<RaySample> castRays(const SkipScene& scene, const view::Camera& camera,
                                const std::vector<Vec2>& pixels, const SkipOptions& options) {
  std::vector<RaySample> out(pixels.size());
  const auto distance = scene.distanceFunction();
  const double tolerance = 1e-3 * scene.unitScale();
  // Each sample's ray on its own (Embree and the fields are safe to query from several threads;
  // every result goes to its own slot, so the output does not depend on the scheduling).
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels.size(), 8),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        out[i] = castRay(scene, camera, pixels[i], options, distance, tolerance);
                      }
                    });
  return out;
}

namespace {

// Splits the runs of `on` into sequences, then on sequences at depth discontinuities.
std::vector<Sequence> buildSequences(const SkipScene& scene, const view::Camera& camera,
                                     const std::vector<RaySample>& samples,
                                     const std::vector<bool>& on, const SkipOptions& options,
                                     double unitScale, double screenScale) {
  std::vector<Sequence> out;
  const std::size_t n = samples.size();
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && on[j] == on[i]) {
      ++j;
    }
    if (!on[i]) {
      out.push_back({false, i, j});
    } else {
      std::size_t start = i;
      for (std::size_t k = i; k + 1 < j; ++k) {
        const double t0 = samples[k].hitT.front();
        const double t1 = samples[k + 1].hitT.front();
        const double depthStep = std::abs(t1 - t0) / unitScale;
        const double screenStep = (samples[k + 1].pixel - samples[k].pixel).norm() / screenScale;
        if (depthStep < options.discontinuityRatio * screenStep) {
          continue;
        }
        // A steep pair: the midpoint ray keeps it together when its depth is near the average.
        bool split = true;
        if (scene.rays != nullptr) {
          const Vec2 mid = 0.5 * (samples[k].pixel + samples[k + 1].pixel);
          const auto hit = scene.rays->firstHit(camera.rayThroughPixel(mid));
          split = !hit || std::abs(hit->t - 0.5 * (t0 + t1)) >
                              options.midpointRelativeDepth * std::abs(t1 - t0);
        }
        if (split) {
          Sequence s{true, start, k + 1};
          s.discontinuityBefore = !out.empty() && out.back().on && out.back().end == start;
          s.discontinuityAfter = true;
          out.push_back(s);
          start = k + 1;
        }
      }
      Sequence s{true, start, j};
      s.discontinuityBefore = !out.empty() && out.back().on && out.back().end == start;
      out.push_back(s);
    }
    i = j;
  }
  return out;
}

// The candidate vertices of one on sample at height h.
std::vector<CandidateVertex> candidatesOf(const SkipScene& scene, const RaySample& sample, double h,
                                          const SkipOptions& options, std::size_t& dropped) {
  std::vector<CandidateVertex> out;
  if (h < exactHeightLimit(scene)) {
    // Near the surface: the exact hits moved by h along the ray.
    for (std::size_t k = 0; k < sample.hitT.size(); ++k) {
      CandidateVertex c;
      c.entering = sample.hitFront[k];
      c.t = std::max(0.0, c.entering ? sample.hitT[k] - h : sample.hitT[k] + h);
      c.point = sample.ray.at(c.t);
      const Vec3 n = sample.hitNormal[k];
      // Away from the surface, on the side the vertex is.
      c.gradient = (n.dot(sample.ray.direction) < 0.0) == c.entering ? n : Vec3(-n);
      out.push_back(c);
    }
  } else {
    scene::LevelSetRayOptions march;
    march.tolerance = 1e-5 * scene.unitScale();
    const double tMax = farT(scene, sample.ray);
    // Beyond the fields' far levels, a lower bound above the level is all a march needs.
    const double enough = h * (1.0 + 1e-6) + 1e-9 * scene.unitScale();
    const auto distance = [&scene, enough](const Vec3& p) { return scene.distance(p, enough); };
    // March only the stretches outside the objects (before the first hit, between an exit and
    // the next entry, after the last exit): the unsigned distance also has level sets inside.
    std::vector<std::pair<double, double>> outside;
    double from = 0.0;
    std::size_t depthInside = 0;
    for (std::size_t k = 0; k < sample.hitT.size(); ++k) {
      if (depthInside == 0) {
        outside.emplace_back(from, sample.hitT[k]);
      }
      depthInside = k % 2 == 0 ? 1 : 0;
      from = sample.hitT[k];
    }
    // After the last hit even when the count is odd: a ray grazing a tessellated object's rim
    // meets it once (an entry with no exit), and its far side is outside all the same.
    if (from < tMax) {
      outside.emplace_back(from, tMax);
    }
    // Crossings of the level lie within h of the workspace: march only that part of the ray.
    const auto [near0, near1] = rayNear(scene.workspace, sample.ray, h, tMax);
    std::vector<scene::LevelCrossing> crossings;
    for (auto [a, b] : outside) {
      a = std::max(a, near0);
      b = std::min(b, near1);
      if (b <= a) {
        continue;
      }
      const geometry::Ray piece{sample.ray.at(a), sample.ray.direction};
      for (scene::LevelCrossing x : scene::levelCrossings(piece, b - a, h, distance, march)) {
        x.t += a;
        crossings.push_back(x);
      }
    }
    for (const scene::LevelCrossing& x : crossings) {
      CandidateVertex c;
      c.t = x.t;
      c.point = x.point;
      c.entering = x.entering;
      out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const CandidateVertex& a, const CandidateVertex& b) { return a.t < b.t; });
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].order = k;
    // Between two volumes: the exit of the first (near its back face) before the entry of the
    // next is discarded from the graph (Fig. 6, "in-between").
    out[k].discarded = !out[k].entering && k + 1 < out.size() && out[k + 1].entering;
  }
  if (out.size() > options.maxCandidatesPerRay) {
    dropped += out.size() - options.maxCandidatesPerRay;
    out.resize(options.maxCandidatesPerRay);
  }
  if (h >= exactHeightLimit(scene)) {
    for (CandidateVertex& c : out) {
      if (!c.discarded) {
        c.gradient = scene.gradient(c.point);
      }
    }
  }
  return out;
}

}  // namespace

VertexEstimate estimateVertices(const SkipScene& scene, const view::Camera& camera,
                                std::vector<RaySample> samples, const SkipOptions& options) {
  options.validate();
  if (samples.size() < 2) {
    throw InputError("skip: expected at least 2 resampled stroke points, got " +
                     std::to_string(samples.size()));
  }
  VertexEstimate est;
  est.unitScale = scene.unitScale();
  est.screenScale = static_cast<double>(std::max(camera.width, camera.height));
  const std::size_t n = samples.size();

  // On and off, with short on runs (tiny geometry) ignored.
  est.on.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    est.on[i] = !options.noIntersect && !samples[i].hitT.empty();
  }
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && est.on[j] == est.on[i]) {
      ++j;
    }
    if (est.on[i] && j - i <= options.ignoredRays && !(i == 0 && j == n)) {
      std::fill(est.on.begin() + static_cast<std::ptrdiff_t>(i),
                est.on.begin() + static_cast<std::ptrdiff_t>(j), false);
    }
    i = j;
  }
  est.sequences =
      buildSequences(scene, camera, samples, est.on, options, est.unitScale, est.screenScale);

  // Heights: an off sequence's largest ray distance; on blocks interpolate linearly between the
  // neighbouring off heights, from / to zero at a stroke end that lies on a surface.
  est.heights.assign(n, 0.0);
  for (Sequence& s : est.sequences) {
    if (!s.on) {
      s.height = 0.0;
      for (std::size_t i = s.begin; i < s.end; ++i) {
        if (!est.on[i] || samples[i].hitT.empty()) {
          s.height = std::max(s.height, samples[i].rayDistance);
        }
      }
      if (s.height == kMax) {
        s.height = 0.0;  // nothing in the scene: no height
      }
      std::fill(est.heights.begin() + static_cast<std::ptrdiff_t>(s.begin),
                est.heights.begin() + static_cast<std::ptrdiff_t>(s.end), s.height);
    }
  }
  for (std::size_t k = 0; k < est.sequences.size();) {
    if (!est.sequences[k].on) {
      ++k;
      continue;
    }
    std::size_t m = k;
    while (m + 1 < est.sequences.size() && est.sequences[m + 1].on) {
      ++m;
    }
    const std::size_t b = est.sequences[k].begin;
    const std::size_t e = est.sequences[m].end;
    const bool hasLeft = k > 0;
    const bool hasRight = m + 1 < est.sequences.size();
    const double hl = hasLeft ? est.sequences[k - 1].height : 0.0;
    const double hr = hasRight ? est.sequences[m + 1].height : 0.0;
    const double a = hasLeft ? static_cast<double>(b) - 1.0 : static_cast<double>(b);
    const double z = hasRight ? static_cast<double>(e) : static_cast<double>(e) - 1.0;
    for (std::size_t i = b; i < e; ++i) {
      const double u = z > a ? (static_cast<double>(i) - a) / (z - a) : 0.0;
      est.heights[i] = hl + (hr - hl) * u;
    }
    k = m + 1;
  }

  // Candidate vertices of the on samples.
  est.candidates.assign(n, {});
  std::vector<std::size_t> dropped(n, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        if (est.on[i]) {
                          est.candidates[i] =
                              candidatesOf(scene, samples[i], est.heights[i], options, dropped[i]);
                        }
                      }
                    });
  for (std::size_t d : dropped) {
    est.droppedCandidates += d;
  }
  // A stroke that starts on a surface starts in front of it: the first on sequence's vertices
  // are not occluded (Sec. 4.2.1); the others stay for editing.
  if (est.on[0] && !est.sequences.empty()) {
    const Sequence& first = est.sequences.front();
    for (std::size_t i = first.begin; i < first.end; ++i) {
      for (CandidateVertex& c : est.candidates[i]) {
        c.discarded = c.discarded || c.order != 0;
      }
    }
  }
  est.closed = n >= 4 && (samples.front().pixel - samples.back().pixel).norm() <
                             options.closeLoopSpacings * options.sampleSpacingPx;
  est.samples = std::move(samples);
  return est;
}

VertexEstimate estimateVertices(const SkipScene& scene, const view::Camera& camera,
                                const std::vector<Vec2>& strokePixels, const SkipOptions& options) {
  options.validate();
  const std::vector<Vec2> pixels = resampleStroke(strokePixels, options.sampleSpacingPx);
  return estimateVertices(scene, camera, castRays(scene, camera, pixels, options), options);
}

}  // namespace skein::tools::skip
