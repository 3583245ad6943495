#include "skein/tools/solid/curve_graph.h"

#include "skein/error.h"
#include "skein/geometry/bounding_box.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>

namespace skein::tools::solid {
namespace {

std::string formatPoint(const Vec3& p) {
  std::ostringstream out;
  out.precision(4);
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

std::string formatNumber(double x) {
  std::ostringstream out;
  out.precision(4);
  out << x;
  return out.str();
}

// The nodes of a graph being built, with a hash grid over them: an end point joins the first
// node (lowest index) within the tolerance, as a scan of every node in order would find, but
// looks only at the nodes of 8 cells. Cells are 3 * tolerance wide, so the nodes within the
// tolerance of a point are within a third of a cell of it on each axis: in its own cell or the
// neighbour on the side of the cell's middle it lies on, with a sixth of a cell to spare for
// rounding. Points whose cell is out of range (not finite, or huge over the tolerance) and a
// tolerance that is not finite and positive go through a plain scan (`loose_` holds the nodes
// not in the grid), so the result is always that of the scan.
class NodeIndex {
 public:
  // `points`: how many end points will come (a capacity hint).
  NodeIndex(std::vector<Vec3>& nodes, double tolerance, std::size_t points)
      : nodes_(nodes),
        tolerance_(tolerance),
        cell_(3.0 * tolerance),
        hashed_(std::isfinite(tolerance) && tolerance > 0.0) {
    grid_.reserve(points);
    next_.reserve(points);
  }

  // The node of p: the first node within the tolerance, or a new one at p.
  std::size_t nodeFor(const Vec3& p) {
    const std::optional<Cell> cell = hashed_ ? cellOf(p) : std::nullopt;
    if (!cell) {
      return scanAll(p);
    }
    std::size_t best = kNone;
    for (const std::size_t n : loose_) {
      if (n < best && (nodes_[n] - p).norm() <= tolerance_) {
        best = n;
      }
    }
    // The neighbour to look at on each axis: towards the nearer side of the cell.
    Cell side{};
    for (std::size_t k = 0; k < 3; ++k) {
      const double f = p[static_cast<Eigen::Index>(k)] / cell_ - static_cast<double>((*cell)[k]);
      side[k] = f < 0.5 ? -1 : 1;
    }
    for (int corner = 0; corner < 8; ++corner) {
      const Cell c{(*cell)[0] + ((corner & 1) != 0 ? side[0] : 0),
                   (*cell)[1] + ((corner & 2) != 0 ? side[1] : 0),
                   (*cell)[2] + ((corner & 4) != 0 ? side[2] : 0)};
      const auto it = grid_.find(c);
      if (it == grid_.end()) {
        continue;
      }
      for (std::size_t n = it->second; n != kNone; n = next_[n]) {
        if (n < best && (nodes_[n] - p).norm() <= tolerance_) {
          best = n;
        }
      }
    }
    if (best != kNone) {
      return best;
    }
    nodes_.push_back(p);
    next_.resize(nodes_.size(), kNone);
    const auto [it, fresh] = grid_.try_emplace(*cell, nodes_.size() - 1);
    if (!fresh) {  // the cell's list, newest first
      next_.back() = it->second;
      it->second = nodes_.size() - 1;
    }
    return nodes_.size() - 1;
  }

 private:
  using Cell = std::array<std::int64_t, 3>;
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      std::size_t h = std::hash<std::int64_t>{}(c[0]);
      h = h * 1000003U ^ std::hash<std::int64_t>{}(c[1]);
      return h * 1000003U ^ std::hash<std::int64_t>{}(c[2]);
    }
  };
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  std::optional<Cell> cellOf(const Vec3& p) const {
    // Cell coordinates below 1e12 are exact to 1e-4 of a cell (well within the sixth to spare).
    constexpr double kRange = 1e12;
    Cell c{};
    for (int k = 0; k < 3; ++k) {
      const double x = std::floor(p[k] / cell_);
      if (!(std::abs(x) < kRange)) {
        return std::nullopt;
      }
      c[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(x);
    }
    return c;
  }

  // The plain scan of every node in order (the definition), for points off the grid.
  std::size_t scanAll(const Vec3& p) {
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      if ((nodes_[n] - p).norm() <= tolerance_) {
        return n;
      }
    }
    nodes_.push_back(p);
    loose_.push_back(nodes_.size() - 1);
    return nodes_.size() - 1;
  }

  std::vector<Vec3>& nodes_;
  double tolerance_;
  double cell_;
  bool hashed_;
  std::unordered_map<Cell, std::size_t, CellHash> grid_;  // the newest node of each cell
  std::vector<std::size_t> next_;   // per node, the next (older) node of its cell, or kNone
  std::vector<std::size_t> loose_;  // nodes not in the grid, in order
};

// The edges at each node of g, as CurveGraph::edgesAt lists them (edge order; a curve closed on
// itself twice), for every node at once.
std::vector<std::vector<std::size_t>> incidence(const CurveGraph& g) {
  std::vector<std::vector<std::size_t>> out(g.nodes.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    out[g.edges[e].start].push_back(e);
    out[g.edges[e].end].push_back(e);
  }
  return out;
}

const document::Curve& curveOrThrow(const document::Document& doc, const document::Id& id,
                                    const document::Curve* extra) {
  if (extra != nullptr && extra->id == id) {
    return *extra;
  }
  const document::Curve* c = doc.findCurve(id);
  if (c == nullptr) {
    throw InputError("curve '" + id + "': no such curve in the document");
  }
  return *c;
}

// Walks the loop of a graph in which every node has two edge ends, from edge 0 forward.
CurveLoop walk(const CurveGraph& g) {
  CurveLoop loop;
  std::size_t edge = 0;
  bool reversed = false;
  std::set<std::size_t> seen;
  while (!seen.contains(edge)) {
    seen.insert(edge);
    loop.curves.push_back({g.edges[edge].id, reversed});
    const std::size_t at = reversed ? g.edges[edge].start : g.edges[edge].end;
    const std::vector<std::size_t> here = g.edgesAt(at);
    const std::size_t next = here[0] == edge ? here[1] : here[0];
    reversed = g.edges[next].end == at && g.edges[next].start != at;
    edge = next;
  }
  return loop;
}

}  // namespace

std::vector<std::size_t> CurveGraph::edgesAt(std::size_t node) const {
  std::vector<std::size_t> out;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (edges[e].start == node) {
      out.push_back(e);
    }
    if (edges[e].end == node) {
      out.push_back(e);
    }
  }
  return out;
}

CurveGraph buildCurveGraph(const std::vector<const document::Curve*>& curves, double tolerance) {
  CurveGraph g;
  NodeIndex index(g.nodes, tolerance, 2 * curves.size());
  g.edges.reserve(curves.size());
  for (const document::Curve* c : curves) {
    CurveGraph::Edge e;
    e.id = c->id;
    e.start = index.nodeFor(c->points.front());
    e.end = c->closed ? e.start : index.nodeFor(c->points.back());
    g.edges.push_back(e);
  }
  return g;
}

double defaultTolerance(const std::vector<const document::Curve*>& curves) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const document::Curve* c : curves) {
    for (const Vec3& p : c->points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  constexpr double kFraction = 0.01;  // of the bounding box diagonal
  return curves.empty() ? 0.0 : kFraction * (hi - lo).norm();
}

CurveLoop loopOf(const document::Document& doc, const std::vector<document::Id>& ids,
                 std::optional<double> tolerance) {
  if (ids.empty()) {
    throw InputError("curves: expected the ids of the curves of a closed loop, found none");
  }
  std::vector<const document::Curve*> curves;
  std::set<document::Id> distinct;
  for (const document::Id& id : ids) {
    if (!distinct.insert(id).second) {
      throw InputError("curves: curve '" + id + "' is named twice");
    }
    curves.push_back(&curveOrThrow(doc, id, nullptr));
  }
  const double tol = tolerance ? *tolerance : defaultTolerance(curves);
  const CurveGraph g = buildCurveGraph(curves, tol);
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    const std::vector<std::size_t> here = g.edgesAt(n);
    if (here.size() == 1) {
      const CurveGraph::Edge& e = g.edges[here[0]];
      const bool atEnd = e.end == n;
      const Vec3& p = atEnd ? curves[here[0]]->points.back() : curves[here[0]]->points.front();
      // The nearest other end that meets no curve either, to name the gap (any other end when
      // there is none).
      double best = std::numeric_limits<double>::infinity();
      std::string nearest;
      for (int pass = 0; pass < 2 && nearest.empty(); ++pass) {
        for (std::size_t k = 0; k < curves.size(); ++k) {
          for (int side = 0; side < 2; ++side) {
            const std::size_t node = side == 0 ? g.edges[k].start : g.edges[k].end;
            if (node == n || (pass == 0 && g.edgesAt(node).size() != 1)) {
              continue;
            }
            const Vec3& q = side == 0 ? curves[k]->points.front() : curves[k]->points.back();
            if ((q - p).norm() < best) {
              best = (q - p).norm();
              nearest =
                  "the " + std::string(side == 0 ? "start" : "end") + " of '" + curves[k]->id + "'";
            }
          }
        }
      }
      throw InputError("curves: the loop is open: the " + std::string(atEnd ? "end" : "start") +
                       " of curve '" + e.id + "' at " + formatPoint(p) +
                       " meets no other curve; the nearest end is " + nearest + ", " +
                       formatNumber(best) + " away (tolerance " + formatNumber(tol) + ")");
    }
    if (here.size() > 2) {
      std::string names;
      for (std::size_t e : here) {
        names += (names.empty() ? "'" : ", '") + g.edges[e].id + "'";
      }
      throw InputError("curves: " + names + " meet at " + formatPoint(g.nodes[n]) +
                       ": a loop joins exactly two curve ends at each junction");
    }
  }
  CurveLoop loop = walk(g);
  if (loop.curves.size() != ids.size()) {
    throw InputError("curves: they form more than one closed loop; the loop through '" + ids[0] +
                     "' has " + std::to_string(loop.curves.size()) + " of the " +
                     std::to_string(ids.size()) + " curves");
  }
  return loop;
}

std::optional<CurveLoop> loopClosedBy(const document::Document& doc,
                                      const document::Curve& newCurve,
                                      std::optional<double> tolerance) {
  std::vector<const document::Curve*> curves = {&newCurve};
  for (const document::Layer& layer : doc.layers) {
    for (const document::Curve& c : layer.curves) {
      if (c.id != newCurve.id) {
        curves.push_back(&c);
      }
    }
  }
  const double tol = tolerance ? *tolerance : defaultTolerance(curves);
  const CurveGraph g = buildCurveGraph(curves, tol);
  const CurveGraph::Edge& first = g.edges[0];
  if (first.start == first.end) {
    return CurveLoop{{{newCurve.id, false}}};
  }
  // Breadth-first from the new curve's end to its start over the other curves.
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> viaEdge(g.nodes.size(), none);
  std::vector<std::size_t> fromNode(g.nodes.size(), none);
  std::vector<bool> reached(g.nodes.size(), false);
  const std::vector<std::vector<std::size_t>> edgesAt = incidence(g);
  std::deque<std::size_t> queue = {first.end};
  reached[first.end] = true;
  while (!queue.empty() && !reached[first.start]) {
    const std::size_t at = queue.front();
    queue.pop_front();
    for (std::size_t e : edgesAt[at]) {
      if (e == 0) {
        continue;
      }
      const std::size_t other = g.edges[e].start == at ? g.edges[e].end : g.edges[e].start;
      if (!reached[other]) {
        reached[other] = true;
        viaEdge[other] = e;
        fromNode[other] = at;
        queue.push_back(other);
      }
    }
  }
  if (!reached[first.start]) {
    return std::nullopt;
  }
  std::vector<LoopCurve> path;
  for (std::size_t at = first.start; at != first.end; at = fromNode[at]) {
    const CurveGraph::Edge& e = g.edges[viaEdge[at]];
    path.push_back({e.id, e.start == at && e.end != at});
  }
  std::reverse(path.begin(), path.end());
  CurveLoop loop{{{newCurve.id, false}}};
  loop.curves.insert(loop.curves.end(), path.begin(), path.end());
  return loop;
}

std::vector<Polyline3> loopPolylines(const document::Document& doc, const CurveLoop& loop,
                                     const document::Curve* extra) {
  std::vector<Polyline3> out;
  for (const LoopCurve& lc : loop.curves) {
    Polyline3 p = curveOrThrow(doc, lc.id, extra).points;
    if (lc.reversed) {
      std::reverse(p.begin(), p.end());
    }
    out.push_back(std::move(p));
  }
  return out;
}

geometry::Polyline2 loopPreview(const std::vector<Polyline3>& polylines,
                                const view::Camera& camera) {
  geometry::Polyline2 out;
  for (const Polyline3& p : polylines) {
    for (const Vec3& x : p) {
      out.push_back(camera.project(x).head<2>());
    }
  }
  if (!out.empty()) {
    out.push_back(out.front());
  }
  return out;
}

}  // namespace skein::tools::solid
