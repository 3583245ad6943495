#include "skein/tools/skip/curve_construction.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"
#include "skein/geometry/banded_cholesky.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace skein::tools::skip {

namespace {

// The knot interval of the centripetal parametrization (|q - p|^0.5), or 0 for coincident points.
double knotInterval(const Vec3& p, const Vec3& q) {
  return std::sqrt((q - p).norm());
}

void requireFinite(const Vec3& v, const std::string& what) {
  if (!v.allFinite()) {
    throw InputError(what + ": expected finite coordinates, found a NaN or infinity");
  }
}

// The sample index range of a fractional parameter and its weight: value = (1-w) a + w b.
struct Bracket {
  std::size_t a = 0;
  std::size_t b = 0;
  double w = 0.0;
};

Bracket bracket(double parameter, std::size_t n, bool closed) {
  const double top = closed ? static_cast<double>(n) : static_cast<double>(n - 1);
  const double p = std::clamp(parameter, 0.0, top);
  auto a = static_cast<std::size_t>(std::floor(p));
  double w = p - static_cast<double>(a);
  if (!closed && a >= n - 1) {
    a = n - 1;
    w = 0.0;
  }
  const std::size_t b = closed ? (a + 1) % n : std::min(a + 1, n - 1);
  return {a % n, b, w};
}

// Each vertex's sketch ray and height (interpolated from the input samples at its parameter),
// fixed while smoothing.
struct SketchFrame {
  std::vector<geometry::Ray> rays;
  std::vector<double> heights;
};

SketchFrame sketchFrame(const ConstructedCurve& curve, const CurveConstructionInput& input,
                        const view::Camera& camera) {
  const std::size_t m = curve.points.size();
  const std::size_t n = input.points.size();
  SketchFrame frame;
  frame.rays.resize(m);
  frame.heights.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Bracket br = bracket(curve.sampleParameter[i], n, input.closed);
    const Vec2 pixel = (1.0 - br.w) * input.pixels[br.a] + br.w * input.pixels[br.b];
    frame.rays[i] = camera.rayThroughPixel(pixel);
    frame.heights[i] = (1.0 - br.w) * input.heights[br.a] + br.w * input.heights[br.b];
  }
  return frame;
}

// Runs body(i) for i in [0, m): in parallel for large m, each index on its own (so the results
// do not depend on the thread count).
template <typename Body>
void forEachVertex(std::size_t m, const Body& body) {
  constexpr std::size_t kGrain = 32;
  if (m < 2 * kGrain) {
    for (std::size_t i = 0; i < m; ++i) {
      body(i);
    }
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        body(i);
                      }
                    });
}

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// The distance at each vertex and (when `gradients` is given) its gradient: both from the
// scene's function in one query (given `reach`, a likely upper bound of each vertex's
// distance), or the distance and forward differences of step h. `closest`, when given, gets each
// vertex's exact closest point where the query made one.
void sampleDistance(const Polyline3& v, const scene::DistanceFunction& distance,
                    const GradientFunction& gradientFn, double h, std::vector<double>& values,
                    std::vector<Vec3>* gradients, const std::vector<double>* reach = nullptr,
                    std::vector<std::optional<Vec3>>* closest = nullptr) {
  values.resize(v.size());
  if (gradients != nullptr) {
    gradients->resize(v.size());
  }
  if (closest != nullptr) {
    closest->assign(v.size(), std::nullopt);
  }
  forEachVertex(v.size(), [&](std::size_t i) {
    if (gradients != nullptr && gradientFn) {
      double bound = kUnbounded;
      if (reach != nullptr) {
        bound = (*reach)[i];
      }
      const scene::DistanceAndGradient both = gradientFn(v[i], bound);
      values[i] = both.distance;
      (*gradients)[i] = both.gradient;
      if (closest != nullptr) {
        (*closest)[i] = both.closest;
      }
      return;
    }
    const double d = distance(v[i]);
    values[i] = d;
    if (gradients != nullptr) {
      (*gradients)[i] =
          Vec3((distance(v[i] + Vec3(h, 0, 0)) - d) / h, (distance(v[i] + Vec3(0, h, 0)) - d) / h,
               (distance(v[i] + Vec3(0, 0, h)) - d) / h);
    }
  });
}

// Whether vertex i is held where it is (a pinned end of an open curve).
bool pinned(std::size_t i, std::size_t m, const CurveConstructionInput& input) {
  return !input.closed && ((i == 0 && input.pinFirst) || (i + 1 == m && input.pinLast));
}

// The smoothing energy of vertices v given their distances (empty: no height term).
double energyOf(const Polyline3& v, const SketchFrame& frame, const std::vector<double>& dist,
                const SmoothingOptions& options, bool closed) {
  const std::size_t m = v.size();
  const std::size_t edges = closed ? m : m - 1;
  const auto next = [&](std::size_t i) { return i + 1 == m ? 0 : i + 1; };
  const auto prev = [&](std::size_t i) { return i == 0 ? m - 1 : i - 1; };
  std::vector<double> length(edges);
  double mean = 0.0;
  for (std::size_t e = 0; e < edges; ++e) {
    length[e] = (v[next(e)] - v[e]).norm();
    mean += length[e];
  }
  mean /= static_cast<double>(edges);
  double continuity = 0.0;
  for (std::size_t e = 0; e < edges; ++e) {
    continuity += (length[e] - mean) * (length[e] - mean);
  }
  double smoothness = 0.0;
  double sketch = 0.0;
  double height = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    if (closed || (i > 0 && i + 1 < m)) {
      smoothness += (v[prev(i)] - 2.0 * v[i] + v[next(i)]).squaredNorm();
    }
    const Vec3 rel = v[i] - frame.rays[i].origin;
    sketch += (rel - rel.dot(frame.rays[i].direction) * frame.rays[i].direction).squaredNorm();
    if (!dist.empty()) {
      height += (dist[i] - frame.heights[i]) * (dist[i] - frame.heights[i]);
    }
  }
  return 0.5 * (options.alpha * continuity + options.beta * smoothness + options.gamma * sketch +
                options.delta * height);
}

}  // namespace

Vec3 catmullRomPoint(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double t) {
  // Barry-Goldman evaluation of the centripetal Catmull-Rom span p1..p2.
  const double d01 = knotInterval(p0, p1);
  const double d12 = knotInterval(p1, p2);
  const double d23 = knotInterval(p2, p3);
  constexpr double kTiny = 1e-12;
  if (d12 < kTiny) {
    return p1 + t * (p2 - p1);
  }
  // A coincident neighbour gives a zero interval: use the middle one instead (no division by 0).
  const double t0 = 0.0;
  const double t1 = t0 + (d01 < kTiny ? d12 : d01);
  const double t2 = t1 + d12;
  const double t3 = t2 + (d23 < kTiny ? d12 : d23);
  const double u = t1 + t * (t2 - t1);
  const Vec3 a1 = ((t1 - u) * p0 + (u - t0) * p1) / (t1 - t0);
  const Vec3 a2 = ((t2 - u) * p1 + (u - t1) * p2) / (t2 - t1);
  const Vec3 a3 = ((t3 - u) * p2 + (u - t2) * p3) / (t3 - t2);
  const Vec3 b1 = ((t2 - u) * a1 + (u - t0) * a2) / (t2 - t0);
  const Vec3 b2 = ((t3 - u) * a2 + (u - t1) * a3) / (t3 - t1);
  return ((t2 - u) * b1 + (u - t1) * b2) / (t2 - t1);
}

Polyline3 catmullRom(const Polyline3& points, int samplesPerSpan, bool closed) {
  if (points.size() < 2) {
    throw InputError("catmullRom: expected at least 2 points, found " +
                     std::to_string(points.size()));
  }
  if (samplesPerSpan < 1) {
    throw InputError("catmullRom: samplesPerSpan: expected >= 1, found " +
                     std::to_string(samplesPerSpan));
  }
  const std::size_t n = points.size();
  const auto at = [&](std::ptrdiff_t i) -> Vec3 {
    const auto count = static_cast<std::ptrdiff_t>(n);
    if (closed) {
      return points[static_cast<std::size_t>(((i % count) + count) % count)];
    }
    if (i < 0) {
      return 2.0 * points[0] - points[1];
    }
    if (i >= count) {
      return 2.0 * points[n - 1] - points[n - 2];
    }
    return points[static_cast<std::size_t>(i)];
  };
  const std::size_t spans = closed ? n : n - 1;
  Polyline3 out;
  out.reserve(spans * static_cast<std::size_t>(samplesPerSpan) + 1);
  for (std::size_t s = 0; s < spans; ++s) {
    const auto i = static_cast<std::ptrdiff_t>(s);
    const Vec3 p0 = at(i - 1);
    const Vec3 p1 = at(i);
    const Vec3 p2 = at(i + 1);
    const Vec3 p3 = at(i + 2);
    out.push_back(p1);
    for (int k = 1; k < samplesPerSpan; ++k) {
      out.push_back(catmullRomPoint(p0, p1, p2, p3, static_cast<double>(k) / samplesPerSpan));
    }
  }
  if (!closed) {
    out.push_back(points[n - 1]);
  }
  return out;
}

double smoothCurve(ConstructedCurve& curve, const CurveConstructionInput& input,
                   const view::Camera& camera, const scene::DistanceFunction& distance,
                   const SmoothingOptions& options, int iterations,
                   const GradientFunction& gradientFn) {
  const std::size_t m = curve.points.size();
  if (m < 3 || iterations <= 0 || curve.spacing <= 0.0) {
    return 0.0;
  }
  const bool closed = input.closed;
  // Each vertex's sketch ray and height, fixed while smoothing.
  const SketchFrame frame = sketchFrame(curve, input, camera);
  const std::vector<geometry::Ray>& rays = frame.rays;
  const std::vector<double>& heights = frame.heights;
  const bool useHeight = options.delta > 0.0 && static_cast<bool>(distance);
  const double h = 0.25 * curve.spacing;      // forward-difference step of the distance gradient
  std::vector<Vec3> second(m, Vec3::Zero());  // v[i-1] - 2 v[i] + v[i+1] (zero at open ends)
  std::vector<Vec3> edge(m, Vec3::Zero());    // v[i+1] - v[i], then its continuity force
  std::vector<double> edgeLength(m, 0.0);     // |edge[i]|
  double lastMove = 0.0;
  // The distance and its gradient at each vertex, re-evaluated every iterationsPerFrame
  // iterations (4 distance queries a vertex) and linearized in between: the height term is small.
  std::vector<Vec3> base;
  std::vector<double> baseDistance(m, 0.0);
  std::vector<Vec3> baseGradient(m, Vec3::Zero());
  const int relinearize = std::max(1, options.iterationsPerFrame);
  const double shrink = 1.0 / (1.0 + options.step * options.gamma);  // the sketch term's step
  for (int iteration = 0; iteration < iterations; ++iteration) {
    const Polyline3& v = curve.points;
    if (useHeight && iteration % relinearize == 0) {
      base = v;
      // Each vertex on its own (the distance is safe to query from several threads).
      sampleDistance(v, distance, gradientFn, h, baseDistance, &baseGradient);
    }
    const auto prev = [&](std::size_t i) { return i == 0 ? m - 1 : i - 1; };
    const auto next = [&](std::size_t i) { return i + 1 == m ? 0 : i + 1; };
    double mean = 0.0;
    const std::size_t edges = closed ? m : m - 1;
    // Each edge's vector v[e + 1] - v[e] and length once an iteration (both of its vertices use
    // them; the same values as computing them at each vertex).
    for (std::size_t e = 0; e < edges; ++e) {
      edge[e] = v[next(e)] - v[e];
      edgeLength[e] = edge[e].norm();
      mean += edgeLength[e];
    }
    mean /= static_cast<double>(edges);
    // Each edge's continuity force once: alpha times the gradient at v[e + 1] of
    // (|v[e + 1] - v[e]| - mean)^2 / 2 (its negation at v[e]).
    for (std::size_t e = 0; e < edges; ++e) {
      const double len = edgeLength[e];
      edge[e] = len > 1e-15 ? Vec3(options.alpha * ((len - mean) / len) * edge[e]) : Vec3::Zero();
    }
    for (std::size_t i = 0; i < m; ++i) {
      const bool interior = closed || (i > 0 && i + 1 < m);
      second[i] = interior ? Vec3(v[prev(i)] - 2.0 * v[i] + v[next(i)]) : Vec3::Zero();
    }
    // The gradient and the step in one pass: vertex i's gradient reads only edge[], second[] (of
    // the previous iterate) and its own v[i], which the step of vertex i alone overwrites.
    lastMove = 0.0;  // the largest squared move, then its root
    for (std::size_t i = 0; i < m; ++i) {
      Vec3 g = Vec3::Zero();
      const bool hasPrev = closed || i > 0;
      const bool hasNext = closed || i + 1 < m;
      // Continuity: sum over edges (|v[j+1] - v[j]| - mean edge)^2, equal spacing (Williams and
      // Shah's form of the snake's first-order term: it does not shrink the curve).
      if (hasPrev) {
        g += edge[prev(i)];
      }
      if (hasNext) {
        g -= edge[i];
      }
      // Smoothness: sum over interior vertices |second difference|^2.
      g += options.beta * (-2.0 * second[i]);
      if (hasPrev) {
        g += options.beta * second[prev(i)];
      }
      if (hasNext) {
        g += options.beta * second[next(i)];
      }
      // Height: (d(v) - h) times the distance's gradient, d linearized about base[i].
      if (useHeight) {
        const double d = baseDistance[i] + baseGradient[i].dot(v[i] - base[i]);
        g += options.delta * (d - heights[i]) * baseGradient[i];
      }
      if (pinned(i, m, input)) {
        continue;
      }
      // The explicit step of the soft terms, then the stiff sketch term's implicit step: the
      // offset from the sketch ray's line shrinks by 1 / (1 + step gamma).
      const Vec3 moved = curve.points[i] - options.step * g;
      const Vec3 rel = moved - rays[i].origin;
      const Vec3 along = rel.dot(rays[i].direction) * rays[i].direction;
      const Vec3 target = rays[i].origin + along + shrink * (rel - along);
      lastMove = std::max(lastMove, (target - curve.points[i]).squaredNorm());
      curve.points[i] = target;
    }
    lastMove = std::sqrt(lastMove);
    ++curve.iterations;
  }
  return lastMove;
}

double smoothingEnergy(const ConstructedCurve& curve, const CurveConstructionInput& input,
                       const view::Camera& camera, const scene::DistanceFunction& distance,
                       const SmoothingOptions& options) {
  if (curve.points.size() < 2) {
    return 0.0;
  }
  const SketchFrame frame = sketchFrame(curve, input, camera);
  std::vector<double> dist;
  if (options.delta > 0.0 && static_cast<bool>(distance)) {
    sampleDistance(curve.points, distance, {}, 0.0, dist, nullptr);
  }
  return energyOf(curve.points, frame, dist, options, input.closed && curve.points.size() >= 3);
}

double solveCurve(ConstructedCurve& curve, const CurveConstructionInput& input,
                  const view::Camera& camera, const scene::DistanceFunction& distance,
                  const SmoothingOptions& options, int iterations, double settle,
                  const GradientFunction& gradientFn) {
  const std::size_t m = curve.points.size();
  if (m < 3 || iterations <= 0 || curve.spacing <= 0.0 || options.step <= 0.0) {
    return 0.0;
  }
  const bool closed = input.closed;
  const SketchFrame frame = sketchFrame(curve, input, camera);
  const bool useHeight = options.delta > 0.0 && static_cast<bool>(distance);
  const double h = 0.25 * curve.spacing;  // forward-difference step without a gradient function
  const auto prev = [&](std::size_t i) { return i == 0 ? m - 1 : i - 1; };
  const auto next = [&](std::size_t i) { return i + 1 == m ? 0 : i + 1; };
  const std::size_t edges = closed ? m : m - 1;

  std::vector<double> dist;
  std::vector<Vec3> grad;
  std::vector<std::optional<Vec3>> closest;  // each vertex's exact closest point, if queried
  if (useHeight) {
    sampleDistance(curve.points, distance, gradientFn, h, dist, &grad, nullptr, &closest);
  }
  double energy = energyOf(curve.points, frame, dist, options, closed);

  // Backward Euler over time T: (H + I / T) dx = -g, H the energy's Gauss-Newton Hessian, 3
  // unknowns a vertex. H couples vertices at most 2 apart along the curve: a band of 2 blocks in
  // curve order; a loop's wrap joins its ends, so a loop takes the order 0, m-1, 1, m-2, ...,
  // in which cyclic neighbours 2 apart are at most 4 places apart (a band of 4 blocks).
  std::vector<std::size_t> place(m);
  std::vector<char> held(m);
  for (std::size_t i = 0; i < m; ++i) {
    place[i] = !closed ? i : (2 * i < m ? 2 * i : 2 * (m - 1 - i) + 1);
    held[i] = pinned(i, m, input) ? 1 : 0;
  }
  geometry::BandedCholesky system(3 * m, closed ? 3 * 4 + 2 : 3 * 2 + 2);
  std::vector<double> gradient(3 * m);
  const int frameIterations = std::max(1, options.implicitFrameIterations);
  int perFrame = std::min(frameIterations, iterations);   // this frame's descent iterations
  double frameDamping = 1.0 / (perFrame * options.step);  // 1 / T
  double damping = frameDamping;
  constexpr int kMaxRetries = 8;  // a frame over T / 4^8 is nearly a single explicit step
  int retries = 0;
  double lastMove = 0.0;
  const int startIterations = curve.iterations;
  curve.settled = false;
  std::vector<double> trialDist;
  std::vector<Vec3> trialGrad;
  std::vector<std::optional<Vec3>> trialClosest;
  std::vector<double> reach;
  Polyline3 trial(m);
  while (curve.iterations < startIterations + iterations) {
    const Polyline3& v = curve.points;
    system.setZero();
    std::fill(gradient.begin(), gradient.end(), 0.0);
    // Adds a block of the symmetric H (every block is added, so only its lower triangle is
    // kept); a pinned vertex's couplings are left out (its row becomes the identity below).
    const auto addBlock = [&](std::size_t a, std::size_t b, const Mat3& block) {
      if (held[a] != 0 || held[b] != 0) {
        return;
      }
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          const std::size_t row = 3 * place[a] + static_cast<std::size_t>(r);
          const std::size_t col = 3 * place[b] + static_cast<std::size_t>(c);
          if (row >= col) {
            system.add(row, col, block(r, c));
          }
        }
      }
    };
    const auto addGradient = [&](std::size_t a, const Vec3& g) {
      for (int r = 0; r < 3; ++r) {
        gradient[3 * place[a] + static_cast<std::size_t>(r)] += g[r];
      }
    };
    // Continuity: (|e| - mean)^2 / 2 with the edge's direction u held (Gauss-Newton: u u^T).
    double mean = 0.0;
    for (std::size_t e = 0; e < edges; ++e) {
      mean += (v[next(e)] - v[e]).norm();
    }
    mean /= static_cast<double>(edges);
    for (std::size_t e = 0; e < edges; ++e) {
      const Vec3 d = v[next(e)] - v[e];
      const double len = d.norm();
      if (len <= 1e-15) {
        continue;
      }
      const Vec3 u = d / len;
      const Mat3 block = options.alpha * (u * u.transpose());
      addGradient(next(e), options.alpha * (len - mean) * u);
      addGradient(e, -options.alpha * (len - mean) * u);
      addBlock(e, e, block);
      addBlock(next(e), next(e), block);
      addBlock(e, next(e), -block);
      addBlock(next(e), e, -block);
    }
    // Smoothness: |v[p] - 2 v[i] + v[n]|^2 / 2 over interior vertices (exactly quadratic).
    for (std::size_t i = 0; i < m; ++i) {
      if (!closed && (i == 0 || i + 1 == m)) {
        continue;
      }
      const std::array<std::size_t, 3> idx = {prev(i), i, next(i)};
      constexpr std::array<double, 3> coef = {1.0, -2.0, 1.0};
      const Vec3 second = v[idx[0]] - 2.0 * v[i] + v[idx[2]];
      for (std::size_t a = 0; a < 3; ++a) {
        addGradient(idx[a], options.beta * coef[a] * second);
        for (std::size_t b = 0; b < 3; ++b) {
          // A multiple of the identity: its diagonal only.
          if (held[idx[a]] != 0 || held[idx[b]] != 0 || place[idx[a]] < place[idx[b]]) {
            continue;
          }
          for (std::size_t r = 0; r < 3; ++r) {
            system.add(3 * place[idx[a]] + r, 3 * place[idx[b]] + r,
                       options.beta * coef[a] * coef[b]);
          }
        }
      }
    }
    // Sketch (distance from the ray's line, a projector) and height (linearized distance), and
    // the damping; a pinned vertex's row is the identity (it does not move).
    for (std::size_t i = 0; i < m; ++i) {
      if (held[i] != 0) {
        for (std::size_t r = 0; r < 3; ++r) {
          system.add(3 * place[i] + r, 3 * place[i] + r, 1.0);
        }
        continue;
      }
      const Vec3& dir = frame.rays[i].direction;
      const Mat3 projector = Mat3::Identity() - dir * dir.transpose();
      Mat3 block = options.gamma * projector + damping * Mat3::Identity();
      addGradient(i, options.gamma * (projector * (v[i] - frame.rays[i].origin)));
      if (useHeight) {
        addGradient(i, options.delta * (dist[i] - frame.heights[i]) * grad[i]);
        block += options.delta * (grad[i] * grad[i].transpose());
      }
      addBlock(i, i, block);
    }
    for (std::size_t i = 0; i < m; ++i) {
      if (held[i] != 0) {
        for (std::size_t r = 0; r < 3; ++r) {
          gradient[3 * place[i] + r] = 0.0;
        }
      }
    }
    if (!system.factorize()) {  // H + I / T is positive definite: not expected
      break;
    }
    for (double& g : gradient) {
      g = -g;
    }
    system.solve(gradient);  // now the step dx
    double move = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t k = 3 * place[i];
      const Vec3 step(gradient[k], gradient[k + 1], gradient[k + 2]);
      trial[i] = v[i] + step;
      move = std::max(move, step.squaredNorm());
    }
    move = std::sqrt(move) / perFrame;  // per descent iteration, as smoothCurve measures it
    if (!std::isfinite(move)) {
      break;
    }
    if (useHeight) {
      // A vertex's new distance is at most its distance to its old closest point, when that was
      // queried (an exact bound, but for rounding); else at most its old distance plus its move
      // (1-Lipschitz; the old one from the fields is off by a little: 1 % and a hair of slack).
      // The tighter the bound, the fewer triangles the exact query visits.
      reach.resize(m);
      for (std::size_t i = 0; i < m; ++i) {
        reach[i] = closest[i] ? (trial[i] - *closest[i]).norm() * (1.0 + 1e-9) + 1e-12
                              : 1.01 * (dist[i] + (trial[i] - v[i]).norm()) + 1e-9;
      }
      sampleDistance(trial, distance, gradientFn, h, trialDist, &trialGrad, &reach, &trialClosest);
    }
    const double trialEnergy = energyOf(trial, frame, trialDist, options, closed);
    const bool worse = !(trialEnergy <= energy);  // NaN (a failed distance) is worse too
    if (worse && move > settle && retries < kMaxRetries) {
      // The linearization was poor over this long a time: a shorter frame.
      damping *= 4.0;
      ++retries;
      continue;
    }
    if (worse) {
      // No descent even over a short time, or only a move below the settle distance: settled.
      curve.settled = move <= settle;
      lastMove = move;
      break;
    }
    curve.points.swap(trial);
    dist.swap(trialDist);
    grad.swap(trialGrad);
    closest.swap(trialClosest);
    energy = trialEnergy;
    retries = 0;
    lastMove = move;
    curve.iterations += perFrame;
    perFrame = std::min(frameIterations, startIterations + iterations - curve.iterations);
    frameDamping = perFrame > 0 ? 1.0 / (perFrame * options.step) : frameDamping;
    damping = frameDamping;
    if (move <= settle) {
      curve.settled = true;
      break;
    }
  }
  return lastMove;
}

ConstructedCurve constructCurve(const CurveConstructionInput& input, const view::Camera& camera,
                                const scene::DistanceFunction& distance,
                                const SmoothingOptions& options, bool drawing,
                                const GradientFunction& gradient) {
  const std::size_t n = input.points.size();
  if (n < 2) {
    throw InputError("curve construction: expected at least 2 path points, found " +
                     std::to_string(n));
  }
  if (input.pixels.size() != n || input.heights.size() != n) {
    throw InputError("curve construction: expected as many pixels and heights as points (" +
                     std::to_string(n) + "), found " + std::to_string(input.pixels.size()) +
                     " pixels and " + std::to_string(input.heights.size()) + " heights");
  }
  for (std::size_t i = 0; i < n; ++i) {
    requireFinite(input.points[i], "curve construction: points[" + std::to_string(i) + "]");
    if (!input.pixels[i].allFinite() || !std::isfinite(input.heights[i])) {
      throw InputError("curve construction: sample " + std::to_string(i) +
                       ": expected a finite pixel and height");
    }
  }
  const bool closed = input.closed && n >= 3;
  const int perSpan = std::max(1, options.samplesPerSpan);
  const Polyline3 dense = catmullRom(input.points, perSpan, closed);
  std::vector<double> denseParameter(dense.size());
  for (std::size_t k = 0; k < dense.size(); ++k) {
    denseParameter[k] = static_cast<double>(k) / perSpan;
  }
  Polyline3 loop = dense;
  if (closed) {
    loop.push_back(dense.front());
    denseParameter.push_back(static_cast<double>(n));
  }
  const std::vector<double> arc = geometry::cumulativeArcLength<3>(loop);
  const double length = arc.back();

  ConstructedCurve curve;
  const std::size_t m = n;
  const double pieces = closed ? static_cast<double>(m) : static_cast<double>(m - 1);
  curve.spacing = length / pieces;
  curve.points.resize(m);
  curve.sampleParameter.resize(m);
  std::size_t piece = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const double s = length * static_cast<double>(k) / pieces;
    while (piece + 2 < loop.size() && arc[piece + 1] < s) {
      ++piece;
    }
    const double span = arc[piece + 1] - arc[piece];
    const double w = span > 0.0 ? std::clamp((s - arc[piece]) / span, 0.0, 1.0) : 0.0;
    curve.points[k] = (1.0 - w) * loop[piece] + w * loop[piece + 1];
    curve.sampleParameter[k] = (1.0 - w) * denseParameter[piece] + w * denseParameter[piece + 1];
  }
  if (!closed) {
    curve.points.front() = input.points.front();
    curve.points.back() = input.points.back();
    curve.sampleParameter.front() = 0.0;
    curve.sampleParameter.back() = static_cast<double>(n - 1);
  }
  const double settle = options.settleDistance > 0.0 ? options.settleDistance
                                                     : options.settleTolerance * curve.spacing;
  CurveConstructionInput effective = input;
  effective.closed = closed;
  if (options.solver == SmoothingSolver::ImplicitFlow) {
    const int iterations = drawing ? options.drawingIterations : options.maxIterations;
    solveCurve(curve, effective, camera, distance, options, iterations, settle, gradient);
    return curve;
  }
  if (drawing) {
    const double move = smoothCurve(curve, effective, camera, distance, options,
                                    options.drawingIterations, gradient);
    curve.settled = move <= settle;
    return curve;
  }
  while (curve.iterations < options.maxIterations) {
    const int round =
        std::min(options.iterationsPerFrame, options.maxIterations - curve.iterations);
    const double move = smoothCurve(curve, effective, camera, distance, options, round, gradient);
    if (move <= settle) {
      curve.settled = true;
      break;
    }
    if (round <= 0) {
      break;
    }
  }
  return curve;
}

}  // namespace skein::tools::skip
