#include "skein/tools/shell/shell_context.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

namespace skein::tools::shell {

double curveHeightAt(const document::Curve& curve, std::size_t index, double fraction,
                     const scene::RayScene& base) {
  const Polyline3& p = curve.points;
  const std::size_t next = std::min(index + 1, p.size() - 1);
  if (const auto* heights = curve.data.get<std::vector<double>>("shell.heights");
      heights != nullptr && heights->size() == p.size()) {
    return (1.0 - fraction) * (*heights)[index] + fraction * (*heights)[next];
  }
  if (const auto* height = curve.data.get<double>("shell.height")) {
    return *height;
  }
  const Vec3 point = (1.0 - fraction) * p[index] + fraction * p[next];
  const std::optional<scene::ClosestPoint> closest = base.closestPoint(point);
  return closest ? closest->distance : 0.0;
}

std::optional<Anchor> snapToCurves(const Vec2& pixel,
                                   const std::vector<const document::Curve*>& curves,
                                   const view::Camera& camera, const scene::RayScene& base,
                                   const ContextOptions& options) {
  // The pixel of a world point, or nullopt when it is not in front of the camera.
  auto seen = [&camera](const Vec3& p) -> std::optional<Vec2> {
    if (camera.viewDepth(p) <= 0.0) {
      return std::nullopt;
    }
    return camera.project(p).head<2>();
  };
  const double tolerance = options.snapPixels;
  // End points first: an end point within the tolerance wins over any edge.
  const document::Curve* bestCurve = nullptr;
  std::size_t bestIndex = 0;
  double bestFraction = 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const document::Curve* c : curves) {
    if (c->points.size() < 2) {
      continue;
    }
    for (const std::size_t i : {std::size_t{0}, c->points.size() - 1}) {
      const std::optional<Vec2> q = seen(c->points[i]);
      if (q && (*q - pixel).norm() <= tolerance && (*q - pixel).norm() < best) {
        best = (*q - pixel).norm();
        bestCurve = c;
        bestIndex = i;
        bestFraction = 0.0;
      }
    }
  }
  const bool atEnd = bestCurve != nullptr;
  if (!atEnd) {
    for (const document::Curve* c : curves) {
      for (std::size_t i = 0; i + 1 < c->points.size(); ++i) {
        const std::optional<Vec2> a = seen(c->points[i]);
        const std::optional<Vec2> b = seen(c->points[i + 1]);
        if (!a || !b) {
          continue;
        }
        const Vec2 ab = *b - *a;
        const double len2 = ab.squaredNorm();
        const double f = len2 > 0.0 ? std::clamp((pixel - *a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double d = (*a + f * ab - pixel).norm();
        if (d <= tolerance && d < best) {
          best = d;
          bestCurve = c;
          bestIndex = i;
          bestFraction = f;
        }
      }
    }
  }
  if (bestCurve == nullptr) {
    return std::nullopt;
  }
  const Polyline3& p = bestCurve->points;
  const std::size_t next = std::min(bestIndex + 1, p.size() - 1);
  Anchor out;
  out.point = (1.0 - bestFraction) * p[bestIndex] + bestFraction * p[next];
  out.height = curveHeightAt(*bestCurve, bestIndex, bestFraction, base);
  out.curve = bestCurve->id;
  out.atEnd = atEnd;
  out.pixels = best;
  return out;
}

std::optional<double> graphHeight(const std::vector<std::vector<std::size_t>>& adjacency,
                                  const std::vector<std::optional<double>>& known,
                                  std::size_t start) {
  if (known.size() != adjacency.size() || start >= adjacency.size()) {
    throw std::invalid_argument(
        "graphHeight: the graph and its heights differ in size, or the "
        "start node is not in it");
  }
  if (known[start]) {
    return known[start];
  }
  std::vector<int> edges(adjacency.size(), -1);
  edges[start] = 0;
  std::deque<std::size_t> queue{start};
  double weighted = 0.0;
  double weights = 0.0;
  while (!queue.empty()) {
    const std::size_t node = queue.front();
    queue.pop_front();
    for (const std::size_t next : adjacency[node]) {
      if (next >= adjacency.size()) {
        throw std::invalid_argument("graphHeight: an edge names a node that is not in the graph");
      }
      if (edges[next] >= 0) {
        continue;
      }
      edges[next] = edges[node] + 1;
      if (known[next]) {
        const double w = 1.0 / edges[next];
        weighted += w * *known[next];
        weights += w;
      } else {
        queue.push_back(next);  // the search passes through nodes without a height only
      }
    }
  }
  if (weights == 0.0) {
    return std::nullopt;
  }
  return weighted / weights;
}

HeightGraph curveHeightGraph(const std::vector<GraphCurve>& curves, double tolerance,
                             const scene::RayScene& base) {
  std::vector<const document::Curve*> list;
  list.reserve(curves.size());
  for (const GraphCurve& c : curves) {
    list.push_back(c.curve);
  }
  HeightGraph out;
  out.graph = solid::buildCurveGraph(list, tolerance);
  out.adjacency.resize(out.graph.nodes.size());
  out.heights.resize(out.graph.nodes.size());
  for (std::size_t e = 0; e < out.graph.edges.size(); ++e) {
    const solid::CurveGraph::Edge& edge = out.graph.edges[e];
    const GraphCurve& c = curves[e];
    if (edge.start != edge.end) {
      out.adjacency[edge.start].push_back(edge.end);
      out.adjacency[edge.end].push_back(edge.start);
    }
    const std::size_t last = c.curve->points.size() - 1;
    if (c.settledStart && !out.heights[edge.start]) {
      out.heights[edge.start] = curveHeightAt(*c.curve, 0, 0.0, base);
    }
    if (c.settledEnd && !out.heights[edge.end]) {
      out.heights[edge.end] = curveHeightAt(*c.curve, last, 0.0, base);
    }
  }
  return out;
}

}  // namespace skein::tools::shell
