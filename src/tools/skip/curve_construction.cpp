#include "skein/tools/skip/curve_construction.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"

#include <algorithm>
#include <cmath>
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
  const std::size_t n = input.points.size();
  if (m < 3 || iterations <= 0 || curve.spacing <= 0.0) {
    return 0.0;
  }
  const bool closed = input.closed;
  // Each vertex's sketch ray and height, fixed while smoothing.
  std::vector<geometry::Ray> rays(m);
  std::vector<double> heights(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Bracket br = bracket(curve.sampleParameter[i], n, closed);
    const Vec2 pixel = (1.0 - br.w) * input.pixels[br.a] + br.w * input.pixels[br.b];
    rays[i] = camera.rayThroughPixel(pixel);
    heights[i] = (1.0 - br.w) * input.heights[br.a] + br.w * input.heights[br.b];
  }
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
      // Each vertex on its own (the distance is safe to query from several threads), so the
      // values do not depend on the thread count; small curves stay serial.
      const auto linearize = [&](std::size_t i) {
        const double d = distance(v[i]);
        baseDistance[i] = d;
        baseGradient[i] = gradientFn ? gradientFn(v[i])
                                     : Vec3((distance(v[i] + Vec3(h, 0, 0)) - d) / h,
                                            (distance(v[i] + Vec3(0, h, 0)) - d) / h,
                                            (distance(v[i] + Vec3(0, 0, h)) - d) / h);
      };
      constexpr std::size_t kGrain = 32;
      if (m < 2 * kGrain) {
        for (std::size_t i = 0; i < m; ++i) {
          linearize(i);
        }
      } else {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, kGrain),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                              linearize(i);
                            }
                          });
      }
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
      if ((i == 0 && input.pinFirst && !closed) || (i + 1 == m && input.pinLast && !closed)) {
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
