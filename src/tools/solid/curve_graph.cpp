#include "skein/tools/solid/curve_graph.h"

#include "skein/error.h"
#include "skein/geometry/bounding_box.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <set>
#include <sstream>
#include <string>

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

std::size_t nodeFor(std::vector<Vec3>& nodes, const Vec3& p, double tolerance) {
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if ((nodes[n] - p).norm() <= tolerance) {
      return n;
    }
  }
  nodes.push_back(p);
  return nodes.size() - 1;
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
  for (const document::Curve* c : curves) {
    CurveGraph::Edge e;
    e.id = c->id;
    e.start = nodeFor(g.nodes, c->points.front(), tolerance);
    e.end = c->closed ? e.start : nodeFor(g.nodes, c->points.back(), tolerance);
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
  std::deque<std::size_t> queue = {first.end};
  reached[first.end] = true;
  while (!queue.empty() && !reached[first.start]) {
    const std::size_t at = queue.front();
    queue.pop_front();
    for (std::size_t e : g.edgesAt(at)) {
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
