#include "skein/tools/skip/segment_graph.h"

#include "skein/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace skein::tools::skip {

double curvatureVariation(const Polyline3& points) {
  // Menger curvature at interior vertices: 2 sin(turn) / |v[k+1] - v[k-1]|.
  if (points.size() < 4) {
    return 0.0;
  }
  std::vector<double> kappa;
  kappa.reserve(points.size() - 2);
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const Vec3 a = points[k] - points[k - 1];
    const Vec3 b = points[k + 1] - points[k];
    const double chord = (points[k + 1] - points[k - 1]).norm();
    const double la = a.norm();
    const double lb = b.norm();
    if (la < 1e-12 || lb < 1e-12 || chord < 1e-12) {
      kappa.push_back(kappa.empty() ? 0.0 : kappa.back());  // a repeated vertex: no change
      continue;
    }
    const double sinTurn = a.cross(b).norm() / (la * lb);
    const double cosTurn = a.dot(b) / (la * lb);
    // A reversal (turn > 90 degrees) counts as the full 2 / chord and more.
    const double s = cosTurn >= 0.0 ? sinTurn : 2.0 - sinTurn;
    kappa.push_back(2.0 * s / chord);
  }
  double total = 0.0;
  for (std::size_t k = 1; k < kappa.size(); ++k) {
    total += std::abs(kappa[k] - kappa[k - 1]);
  }
  return total;
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Eq. 1: the sigmoid from 0 to 1 made of two quarter circles.
double sigmoid(double t) {
  t = std::clamp(t, 0.0, 1.0);
  if (t <= 0.5) {
    return -0.5 * std::sqrt(std::max(0.0, 1.0 - (2.0 * t) * (2.0 * t))) + 0.5;
  }
  const double u = 2.0 * t - 2.0;
  return 0.5 * std::sqrt(std::max(0.0, 1.0 - u * u)) + 0.5;
}

// The depth of a vertex along its sample's ray.
double depthOn(const RaySample& s, const Vec3& p) {
  return (p - s.ray.origin).dot(s.ray.direction);
}

// True when the straight piece a -> b crosses scene geometry.
bool crosses(const SkipScene& scene, const Vec3& a, const Vec3& b) {
  if (scene.rays == nullptr) {
    return false;
  }
  const Vec3 d = b - a;
  const double len = d.norm();
  if (len < 1e-12) {
    return false;
  }
  return scene.rays->firstHit(geometry::Ray{a, d / len}, len).has_value();
}

// True when depth t along the sample's ray is inside a closed object (odd hits before it).
bool insideAt(const RaySample& s, double t) {
  std::size_t before = 0;
  for (double h : s.hitT) {
    before += h < t ? 1 : 0;
  }
  return before % 2 == 1;
}

// How many corners the 2D stroke has strictly between samples i and j (runs of turns sharper
// than the threshold, measured over +-2 samples).
std::size_t cornersBetween(const VertexEstimate& est, std::size_t i, std::size_t j,
                           double cornerDeg) {
  const std::size_t n = est.samples.size();
  const double limit = std::cos(cornerDeg * std::numbers::pi / 180.0);
  std::size_t corners = 0;
  bool inCorner = false;
  for (std::size_t q = i + 1; q < j; ++q) {
    const std::size_t lo = q >= 2 ? q - 2 : 0;
    const std::size_t hi = std::min(n - 1, q + 2);
    const Vec2 a = est.samples[q].pixel - est.samples[lo].pixel;
    const Vec2 b = est.samples[hi].pixel - est.samples[q].pixel;
    bool sharp = false;
    if (a.norm() > 1e-9 && b.norm() > 1e-9) {
      sharp = a.normalized().dot(b.normalized()) < limit;
    }
    if (sharp && !inCorner) {
      ++corners;
    }
    inCorner = sharp;
  }
  return corners;
}

struct Builder {
  const SkipScene& scene;
  const view::Camera& camera;
  const VertexEstimate& est;
  const SkipOptions& options;
  SegmentGraph graph;
  std::vector<const Sequence*> onSequences;
  std::vector<std::vector<std::size_t>> nodesOf;  // per on segment: its node indices
  std::vector<bool> reachable;                    // per node: some start reaches it

  // Consecutive candidates u (sample i) and v (sample i + 1) may connect (Sec. 5.1).
  bool connects(std::size_t i, const CandidateVertex& u, const CandidateVertex& v) const {
    const double depthStep = std::abs(u.t - v.t) / est.unitScale;
    const double screenStep =
        (est.samples[i + 1].pixel - est.samples[i].pixel).norm() / est.screenScale;
    if (depthStep > options.connectDepthRatio * screenStep) {
      return false;
    }
    if (!u.gradient.isZero() && !v.gradient.isZero() &&
        u.gradient.dot(v.gradient) <
            std::cos(options.maxGradientAngleDeg * std::numbers::pi / 180.0)) {
      return false;
    }
    return !crosses(scene, u.point, v.point);
  }

  // The on segments of one on sequence: full-length paths through connected candidates, nearest
  // the camera first; a fallback of nearest-depth vertices when none spans it.
  std::vector<Polyline3> onSegments(const Sequence& seq, std::size_t budget) {
    const std::size_t len = seq.end - seq.begin;
    std::vector<std::vector<const CandidateVertex*>> kept(len);
    for (std::size_t r = 0; r < len; ++r) {
      for (const CandidateVertex& c : est.candidates[seq.begin + r]) {
        if (!c.discarded) {
          kept[r].push_back(&c);
        }
      }
    }
    // next[r][a] = the candidates of sample r + 1 that a connects to and that reach the end.
    std::vector<std::vector<std::vector<std::size_t>>> next(len);
    std::vector<std::vector<bool>> reachesEnd(len);
    reachesEnd[len - 1].assign(kept[len - 1].size(), true);
    for (std::size_t r = len - 1; r-- > 0;) {
      next[r].resize(kept[r].size());
      reachesEnd[r].assign(kept[r].size(), false);
      for (std::size_t a = 0; a < kept[r].size(); ++a) {
        for (std::size_t b = 0; b < kept[r + 1].size(); ++b) {
          if (reachesEnd[r + 1][b] && connects(seq.begin + r, *kept[r][a], *kept[r + 1][b])) {
            next[r][a].push_back(b);
            reachesEnd[r][a] = true;
          }
        }
      }
    }
    std::vector<Polyline3> out;
    std::vector<std::size_t> path;
    // Depth-first, in order of depth; only through vertices that reach the end.
    const auto visit = [&](auto&& self, std::size_t r, std::size_t a) -> void {
      if (out.size() >= budget) {
        ++graph.stats.droppedAlternatives;
        return;
      }
      path.push_back(a);
      if (r + 1 == len) {
        Polyline3 points;
        for (std::size_t q = 0; q < len; ++q) {
          points.push_back(kept[q][path[q]]->point);
        }
        out.push_back(std::move(points));
      } else {
        for (std::size_t b : next[r][a]) {
          self(self, r + 1, b);
        }
      }
      path.pop_back();
    };
    for (std::size_t a = 0; a < kept[0].size(); ++a) {
      if (reachesEnd[0][a]) {
        visit(visit, 0, a);
      }
    }
    if (out.empty()) {
      // No candidate chain spans the sequence: the nearest-depth chain from the front vertex
      // (or the surface itself where a ray kept no candidate).
      Polyline3 points;
      double prevT = -1.0;
      for (std::size_t r = 0; r < len; ++r) {
        const RaySample& s = est.samples[seq.begin + r];
        double t = s.hitT.empty() ? s.closestT : s.hitT.front();
        if (!kept[r].empty()) {
          const CandidateVertex* best = kept[r].front();
          if (prevT >= 0.0) {
            for (const CandidateVertex* c : kept[r]) {
              best = std::abs(c->t - prevT) < std::abs(best->t - prevT) ? c : best;
            }
          }
          t = best->t;
        }
        points.push_back(s.ray.at(t));
        prevT = t;
      }
      out.push_back(std::move(points));
    }
    return out;
  }

  std::size_t addNode(SegmentNode node) {
    node.weight = curvatureVariation(node.points);
    graph.nodes.push_back(std::move(node));
    reachable.push_back(false);
    return graph.nodes.size() - 1;
  }

  double depthAt(std::size_t sample, const Vec3& p) const {
    return depthOn(est.samples[sample], p);
  }

  Vec3 atDepth(std::size_t sample, double t) const {
    const double minDepth = std::max(camera.nearClip, 1e-6 * est.unitScale);
    return est.samples[sample].ray.at(std::max(t, minDepth));
  }

  // The vertices of an edge between nodes `from` and `to` (Sec. 5.2): interpolation between two
  // on segments, extrapolation (Eq. 2) from a zero-length end node.
  Polyline3 edgePoints(const SegmentNode& from, const SegmentNode& to, bool& sigmoidUsed) const {
    Polyline3 out;
    const std::size_t first = from.end;  // first sample of the edge
    const std::size_t last = to.begin;   // one past its last sample
    sigmoidUsed = false;
    if (first >= last) {
      return out;
    }
    const bool fromEnd = from.points.empty();
    const bool toEnd = to.points.empty();
    if (fromEnd && toEnd) {
      // No on segment at all: a constant view depth, that of the rays' closest approaches.
      double sum = 0.0;
      std::size_t count = 0;
      for (const RaySample& s : est.samples) {
        if (s.rayDistance < std::numeric_limits<double>::max()) {
          sum += camera.viewDepth(s.ray.at(s.closestT));
          ++count;
        }
      }
      const double viewDepth =
          count > 0 ? sum / static_cast<double>(count)
                    : (scene.workspace.empty() ? 1.0 : camera.viewDepth(scene.workspace.center()));
      for (std::size_t q = first; q < last; ++q) {
        out.push_back(camera.unproject(est.samples[q].pixel, std::max(viewDepth, camera.nearClip)));
      }
      return out;
    }
    if (fromEnd || toEnd) {
      // Extrapolate the depth slope of up to extrapolationVertices vertices of the on segment.
      const SegmentNode& on = fromEnd ? to : from;
      const std::size_t len = on.points.size();
      const std::size_t m = std::min(options.extrapolationVertices, len - 1);
      const std::size_t anchor = fromEnd ? on.begin : on.end - 1;
      const double d0 = depthAt(anchor, fromEnd ? on.points.front() : on.points.back());
      double slope = 0.0;  // depth change per sample away from the on segment
      if (m > 0) {
        const std::size_t inner = fromEnd ? on.begin + m : on.end - 1 - m;
        const double dm = depthAt(inner, fromEnd ? on.points[m] : on.points[len - 1 - m]);
        slope = (d0 - dm) / static_cast<double>(m);
      }
      for (std::size_t q = first; q < last; ++q) {
        const double steps =
            fromEnd ? static_cast<double>(anchor - q) : static_cast<double>(q - anchor);
        out.push_back(atDepth(q, d0 + steps * slope));
      }
      return out;
    }
    // Between two on segments: linear depth, or Eq. 1 where the stroke has one corner.
    const std::size_t i = from.end - 1;
    const std::size_t j = to.begin;
    const double di = depthAt(i, from.points.back());
    const double dj = depthAt(j, to.points.front());
    sigmoidUsed = cornersBetween(est, i, j, options.cornerAngleDeg) == 1;
    std::vector<double> arc(j - i + 1, 0.0);
    for (std::size_t q = i + 1; q <= j; ++q) {
      arc[q - i] = arc[q - i - 1] + (est.samples[q].pixel - est.samples[q - 1].pixel).norm();
    }
    for (std::size_t q = first; q < last; ++q) {
      const double u = arc.back() > 0.0 ? arc[q - i] / arc.back() : 0.5;
      const double w = sigmoidUsed ? sigmoid(u) : u;
      out.push_back(atDepth(q, di * (1.0 - w) + dj * w));
    }
    return out;
  }

  // The off vertices round the seam of a closed stroke, from the last vertex of `from` (on the
  // last on segment) to the first of `to` (on the first): linear depth in 2D arc length.
  Polyline3 wrapPoints(const SegmentNode& from, const SegmentNode& to) const {
    const std::size_t n = est.samples.size();
    std::vector<std::size_t> order;
    for (std::size_t q = from.end - 1; q < n; ++q) {
      order.push_back(q);
    }
    for (std::size_t q = 0; q <= to.begin; ++q) {
      order.push_back(q);
    }
    std::vector<double> arc(order.size(), 0.0);
    for (std::size_t k = 1; k < order.size(); ++k) {
      arc[k] = arc[k - 1] + (est.samples[order[k]].pixel - est.samples[order[k - 1]].pixel).norm();
    }
    const double di = depthAt(from.end - 1, from.points.back());
    const double dj = depthAt(to.begin, to.points.front());
    Polyline3 out;
    for (std::size_t k = 1; k + 1 < order.size(); ++k) {
      const double u = arc.back() > 0.0 ? arc[k] / arc.back() : 0.5;
      out.push_back(atDepth(order[k], di * (1.0 - u) + dj * u));
    }
    return out;
  }

  // The edge's polyline with up to 3 vertices of each adjacent node, for its weight.
  static Polyline3 withNeighbours(const SegmentNode& from, const Polyline3& points,
                                  const SegmentNode& to) {
    Polyline3 out;
    const std::size_t nf = from.points.size();
    for (std::size_t k = nf - std::min<std::size_t>(3, nf); k < nf; ++k) {
      out.push_back(from.points[k]);
    }
    out.insert(out.end(), points.begin(), points.end());
    for (std::size_t k = 0; k < std::min<std::size_t>(3, to.points.size()); ++k) {
      out.push_back(to.points[k]);
    }
    return out;
  }

  // A bridge or off edge is valid when no vertex is inside geometry and no piece crosses it.
  bool edgeIsFree(const SegmentNode& from, const Polyline3& points, const SegmentNode& to) const {
    for (std::size_t q = 0; q < points.size(); ++q) {
      const RaySample& s = est.samples[from.end + q];
      if (insideAt(s, depthOn(s, points[q]))) {
        return false;
      }
    }
    Polyline3 chain;
    if (!from.points.empty()) {
      chain.push_back(from.points.back());
    }
    chain.insert(chain.end(), points.begin(), points.end());
    if (!to.points.empty()) {
      chain.push_back(to.points.front());
    }
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      if (crosses(scene, chain[k], chain[k + 1])) {
        return false;
      }
    }
    return true;
  }

  void addEdge(std::size_t from, std::size_t to, Polyline3 points, bool bridge, bool sigmoidUsed) {
    SegmentEdge e;
    e.from = from;
    e.to = to;
    e.weight = curvatureVariation(withNeighbours(graph.nodes[from], points, graph.nodes[to]));
    e.points = std::move(points);
    e.bridge = bridge;
    e.sigmoid = sigmoidUsed;
    graph.edges.push_back(std::move(e));
    reachable[to] = reachable[to] || reachable[from];
  }

  // Edges from every node of `fromNodes` to every node of `toNodes`, within the edge budget
  // (`reserve` edges kept back for the pairs still to come). Off edges that cross geometry are
  // dropped unless that would drop them all; bridges must be free.
  void connect(const std::vector<std::size_t>& fromNodes, const std::vector<std::size_t>& toNodes,
               bool bridge, std::size_t reserve) {
    const std::size_t wanted = fromNodes.size() * toNodes.size();
    const bool full = graph.edges.size() + wanted + reserve <= options.maxEdges;
    if (!full) {
      graph.stats.droppedEdges += bridge ? wanted : wanted - 1;
      if (bridge) {
        return;
      }
      // Over budget: one edge, from the first reachable node to the first alternative.
      std::size_t from = fromNodes.front();
      for (std::size_t f : fromNodes) {
        if (reachable[f]) {
          from = f;
          break;
        }
      }
      bool sig = false;
      Polyline3 pts = edgePoints(graph.nodes[from], graph.nodes[toNodes.front()], sig);
      addEdge(from, toNodes.front(), std::move(pts), false, sig);
      return;
    }
    struct Pending {
      std::size_t from, to;
      Polyline3 points;
      bool sigmoid;
      bool free;
    };
    std::vector<Pending> pending;
    bool anyFree = false;
    for (std::size_t f : fromNodes) {
      for (std::size_t t : toNodes) {
        bool sig = false;
        Polyline3 pts = edgePoints(graph.nodes[f], graph.nodes[t], sig);
        const bool free = edgeIsFree(graph.nodes[f], pts, graph.nodes[t]);
        anyFree = anyFree || free;
        pending.push_back({f, t, std::move(pts), sig, free});
      }
    }
    for (Pending& p : pending) {
      if (p.free || (!bridge && !anyFree)) {
        addEdge(p.from, p.to, std::move(p.points), bridge, p.sigmoid);
      } else {
        ++graph.stats.droppedEdges;
      }
    }
  }

  SegmentGraph build() {
    const std::size_t n = est.samples.size();
    graph.sampleCount = n;
    graph.heights = est.heights;
    graph.closed = est.closed;
    for (const Sequence& s : est.sequences) {
      if (s.on) {
        onSequences.push_back(&s);
      }
    }
    graph.segmentCount = onSequences.size();
    nodesOf.resize(onSequences.size());

    const bool startsOff = !est.on.front();
    const bool endsOff = !est.on.back();
    std::size_t startNode = 0;
    if (startsOff || onSequences.empty()) {
      startNode = addNode(SegmentNode{-1, 0, 0, 0, {}, 0.0});
      reachable[startNode] = true;
    }
    for (std::size_t k = 0; k < onSequences.size(); ++k) {
      // Keep one node for every segment still to come, and the end node.
      const std::size_t reserve = onSequences.size() - k - 1 + 1;
      const std::size_t room = options.maxNodes > graph.nodes.size() + reserve
                                   ? options.maxNodes - graph.nodes.size() - reserve
                                   : 0;
      const std::size_t budget =
          std::max<std::size_t>(1, std::min(options.maxAlternativesPerSegment, room + 1));
      std::vector<Polyline3> segments = onSegments(*onSequences[k], budget);
      for (std::size_t a = 0; a < segments.size(); ++a) {
        SegmentNode node{static_cast<int>(k),    a,  onSequences[k]->begin, onSequences[k]->end,
                         std::move(segments[a]), 0.0};
        const std::size_t id = addNode(std::move(node));
        nodesOf[k].push_back(id);
        if (k == 0 && !startsOff) {
          reachable[id] = true;
        }
      }
    }
    std::size_t endNode = 0;
    if (endsOff || onSequences.empty()) {
      endNode = addNode(SegmentNode{-1, 0, n, n, {}, 0.0});
    }

    // Edges, in topological order of their start.
    const std::size_t pairs = onSequences.size() + 1;  // a lower bound on the edges to come
    std::size_t pairIndex = 0;
    if (onSequences.empty()) {
      connect({startNode}, {endNode}, false, 0);
      return std::move(graph);
    }
    if (startsOff) {
      connect({startNode}, nodesOf[0], false, pairs - ++pairIndex);
    }
    for (std::size_t k = 0; k < onSequences.size(); ++k) {
      if (k + 1 < onSequences.size()) {
        connect(nodesOf[k], nodesOf[k + 1], false, pairs > pairIndex + 1 ? pairs - ++pairIndex : 0);
      }
      // Bridges across on sequences at a depth discontinuity (Sec. 5.3).
      for (std::size_t skip = 1; skip <= options.maxBridgeSkip; ++skip) {
        const std::size_t m = k + 1 + skip;
        if (m >= onSequences.size()) {
          break;
        }
        bool allowed = true;
        for (std::size_t q = k + 1; q < m; ++q) {
          allowed = allowed &&
                    (onSequences[q]->discontinuityBefore || onSequences[q]->discontinuityAfter);
        }
        if (allowed) {
          connect(nodesOf[k], nodesOf[m], true, pairs > pairIndex ? pairs - pairIndex : 0);
        }
      }
    }
    if (endsOff) {
      connect(nodesOf.back(), {endNode}, false, 0);
    }
    if (graph.closed && startsOff && endsOff) {
      for (std::size_t from : nodesOf.back()) {
        for (std::size_t to : nodesOf.front()) {
          SegmentEdge e;
          e.from = from;
          e.to = to;
          e.points = wrapPoints(graph.nodes[from], graph.nodes[to]);
          e.weight =
              curvatureVariation(withNeighbours(graph.nodes[from], e.points, graph.nodes[to]));
          graph.wrapEdges.push_back(std::move(e));
        }
      }
    }
    std::stable_sort(graph.edges.begin(), graph.edges.end(),
                     [](const SegmentEdge& a, const SegmentEdge& b) {
                       return a.from != b.from ? a.from < b.from : a.to < b.to;
                     });
    return std::move(graph);
  }
};

}  // namespace

SegmentGraph buildSegmentGraph(const SkipScene& scene, const view::Camera& camera,
                               const VertexEstimate& estimate, const SkipOptions& options) {
  options.validate();
  if (estimate.samples.size() < 2) {
    throw InputError("skip: expected an estimate of at least 2 samples, got " +
                     std::to_string(estimate.samples.size()));
  }
  Builder builder{scene, camera, estimate, options, {}, {}, {}, {}};
  return builder.build();
}

namespace {

// The lightest path with the given forced alternatives, or an empty path (cost = infinity).
// With `wrapStart`, the path starts at that node (a closed stroke's first on segment) and ends
// through a wrap edge into it.
SkipPath relax(const SegmentGraph& graph, const std::vector<int>& forced,
               std::size_t wrapStart = std::numeric_limits<std::size_t>::max()) {
  const bool wrap = wrapStart != std::numeric_limits<std::size_t>::max();
  const std::size_t count = graph.nodes.size();
  std::vector<std::size_t> alternatives(graph.segmentCount, 0);
  for (const SegmentNode& node : graph.nodes) {
    if (node.segment >= 0) {
      ++alternatives[static_cast<std::size_t>(node.segment)];
    }
  }
  const auto allowed = [&](const SegmentNode& node) {
    if (node.segment < 0) {
      return true;
    }
    const auto k = static_cast<std::size_t>(node.segment);
    if (k >= forced.size() || forced[k] < 0 || alternatives[k] == 0) {
      return true;
    }
    return node.alternative == static_cast<std::size_t>(forced[k]) % alternatives[k];
  };
  std::vector<double> dist(count, kInfinity);
  std::vector<std::size_t> viaEdge(count, std::numeric_limits<std::size_t>::max());
  for (std::size_t v = 0; v < count; ++v) {
    const bool start = wrap ? v == wrapStart : graph.nodes[v].begin == 0;
    if (start && allowed(graph.nodes[v])) {
      dist[v] = graph.nodes[v].weight;
    }
  }
  // Nodes are in topological order and edges sorted by their start, so one pass relaxes all.
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const SegmentEdge& edge = graph.edges[e];
    if (dist[edge.from] == kInfinity || !allowed(graph.nodes[edge.to])) {
      continue;
    }
    const double d = dist[edge.from] + edge.weight + graph.nodes[edge.to].weight;
    if (d < dist[edge.to]) {
      dist[edge.to] = d;
      viaEdge[edge.to] = e;
    }
  }
  std::size_t best = count;
  double bestCost = kInfinity;
  const SegmentEdge* closing = nullptr;
  if (wrap) {
    for (const SegmentEdge& e : graph.wrapEdges) {
      if (e.to == wrapStart && dist[e.from] + e.weight < bestCost) {
        best = e.from;
        bestCost = dist[e.from] + e.weight;
        closing = &e;
      }
    }
  } else {
    for (std::size_t v = 0; v < count; ++v) {
      if (graph.nodes[v].end == graph.sampleCount && dist[v] < bestCost) {
        best = v;
        bestCost = dist[v];
      }
    }
  }
  SkipPath path;
  path.cost = kInfinity;
  if (best == count) {
    return path;
  }
  path.cost = bestCost;
  path.closed = graph.closed;
  path.alternatives = alternatives;
  path.chosen.assign(graph.segmentCount, -1);
  path.points.assign(graph.sampleCount, Vec3::Zero());
  path.segment.assign(graph.sampleCount, -1);
  path.heights = graph.heights;
  if (closing != nullptr) {
    const std::size_t n = graph.sampleCount;
    for (std::size_t k = 0; k < closing->points.size(); ++k) {
      path.points[(graph.nodes[closing->from].end + k) % n] = closing->points[k];
    }
  }
  for (std::size_t v = best;;) {
    const SegmentNode& node = graph.nodes[v];
    for (std::size_t q = node.begin; q < node.end; ++q) {
      path.points[q] = node.points[q - node.begin];
      path.segment[q] = node.segment;
    }
    if (node.segment >= 0) {
      path.chosen[static_cast<std::size_t>(node.segment)] = static_cast<int>(node.alternative);
    }
    const std::size_t e = viaEdge[v];
    if (e == std::numeric_limits<std::size_t>::max()) {
      break;
    }
    const SegmentEdge& edge = graph.edges[e];
    for (std::size_t q = 0; q < edge.points.size(); ++q) {
      path.points[graph.nodes[edge.from].end + q] = edge.points[q];
    }
    v = edge.from;
  }
  return path;
}

// The seam's weight of a closed path: K across its last and first 3 vertices.
double seamWeight(const SkipPath& path) {
  const std::size_t n = path.points.size();
  if (n < 6) {
    return 0.0;
  }
  Polyline3 seam(path.points.end() - 3, path.points.end());
  seam.insert(seam.end(), path.points.begin(), path.points.begin() + 3);
  return curvatureVariation(seam);
}

SkipPath relaxClosed(const SegmentGraph& graph, const std::vector<int>& forced) {
  if (!graph.closed || graph.segmentCount == 0) {
    return relax(graph, forced);
  }
  // The first and last segments are weighted as one: try each first alternative, add the seam.
  std::size_t firstCount = 0;
  for (const SegmentNode& node : graph.nodes) {
    firstCount += node.segment == 0 ? 1 : 0;
  }
  SkipPath best;
  best.cost = kInfinity;
  if (!graph.wrapEdges.empty()) {
    // Starts and ends off: one off segment round the seam; start at each first-segment node.
    for (std::size_t v = 0; v < graph.nodes.size(); ++v) {
      if (graph.nodes[v].segment == 0) {
        SkipPath p = relax(graph, forced, v);
        if (p.cost < best.cost) {
          best = std::move(p);
        }
      }
    }
    return best;
  }
  for (std::size_t a = 0; a < firstCount; ++a) {
    if (!forced.empty() && forced[0] >= 0 &&
        static_cast<std::size_t>(forced[0]) % firstCount != a) {
      continue;
    }
    std::vector<int> f = forced;
    if (f.empty()) {
      f.assign(1, -1);
    }
    f[0] = static_cast<int>(a);
    SkipPath p = relax(graph, f);
    if (p.cost < kInfinity) {
      p.cost += seamWeight(p);
      if (p.cost < best.cost) {
        best = std::move(p);
      }
    }
  }
  return best;
}

}  // namespace

SkipPath bestPath(const SegmentGraph& graph, const std::vector<int>& forcedChoices) {
  if (graph.nodes.empty() || graph.sampleCount == 0) {
    throw InputError("skip: bestPath needs a segment graph with nodes, got an empty one");
  }
  std::vector<int> forced = forcedChoices;
  SkipPath path = relaxClosed(graph, forced);
  // A forced alternative that no path can use is dropped, the last first.
  for (std::size_t k = forced.size(); path.cost == kInfinity && k-- > 0;) {
    forced[k] = -1;
    path = relaxClosed(graph, forced);
  }
  if (path.cost == kInfinity) {
    throw InputError("skip: the segment graph has no path from the first to the last sample");
  }
  return path;
}

}  // namespace skein::tools::skip
