#include "skein/scene/silhouette.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace skein::scene {
namespace {

using Edge = std::pair<int, int>;  // (smaller, larger) vertex index

// +1 when the triangle faces the eye, -1 when it faces away, 0 when seen edge-on (or degenerate).
int facing(const mesh::TriangleMesh& m, const Vec3i& t, const view::Camera& camera) {
  const Vec3& a = m.vertices[static_cast<std::size_t>(t[0])];
  const Vec3& b = m.vertices[static_cast<std::size_t>(t[1])];
  const Vec3& c = m.vertices[static_cast<std::size_t>(t[2])];
  const Vec3 n = (b - a).cross(c - a);
  const Vec3 toEye = camera.projection == view::Projection::Orthographic
                         ? Vec3(-camera.forward())
                         : Vec3(camera.eye - (a + b + c) / 3.0);
  const double d = n.dot(toEye);
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

}  // namespace

std::vector<Polyline3> occludingContours(const mesh::TriangleMesh& mesh,
                                         const view::Camera& camera) {
  // Every edge with the facing of the triangles on it.
  struct EdgeFace {
    Edge edge;
    int facing;
  };
  std::vector<EdgeFace> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const Vec3i& t : mesh.triangles) {
    const int f = facing(mesh, t, camera);
    for (int k = 0; k < 3; ++k) {
      const int u = t[k];
      const int v = t[(k + 1) % 3];
      if (u != v) {
        edges.push_back({{std::min(u, v), std::max(u, v)}, f});
      }
    }
  }
  std::sort(edges.begin(), edges.end(), [](const EdgeFace& x, const EdgeFace& y) {
    return x.edge < y.edge || (x.edge == y.edge && x.facing < y.facing);
  });
  std::vector<Edge> contour;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    bool front = false;
    bool back = false;
    while (j < edges.size() && edges[j].edge == edges[i].edge) {
      front = front || edges[j].facing > 0;
      back = back || edges[j].facing < 0;
      ++j;
    }
    const bool boundary = j - i == 1;
    if ((front && back) || (boundary && front)) {
      contour.push_back(edges[i].edge);
    }
    i = j;
  }
  // Chain the contour edges into polylines through vertices of degree 2.
  std::vector<std::pair<int, std::size_t>> ends;  // (vertex, edge index), sorted by vertex
  for (std::size_t e = 0; e < contour.size(); ++e) {
    ends.emplace_back(contour[e].first, e);
    ends.emplace_back(contour[e].second, e);
  }
  std::sort(ends.begin(), ends.end());
  auto incident = [&ends](int v) {
    const auto lo = std::lower_bound(ends.begin(), ends.end(), std::make_pair(v, std::size_t{0}));
    auto hi = lo;
    while (hi != ends.end() && hi->first == v) {
      ++hi;
    }
    return std::make_pair(lo, hi);
  };
  auto degree = [&incident](int v) {
    const auto [lo, hi] = incident(v);
    return hi - lo;
  };
  std::vector<bool> used(contour.size(), false);
  std::vector<Polyline3> out;
  auto walk = [&](std::size_t startEdge, int from) {
    Polyline3 line{mesh.vertices[static_cast<std::size_t>(from)]};
    std::size_t e = startEdge;
    int at = from;
    while (true) {
      used[e] = true;
      at = contour[e].first == at ? contour[e].second : contour[e].first;
      line.push_back(mesh.vertices[static_cast<std::size_t>(at)]);
      if (degree(at) != 2) {
        break;
      }
      const auto [lo, hi] = incident(at);
      std::size_t next = contour.size();
      for (auto it = lo; it != hi; ++it) {
        if (!used[it->second]) {
          next = it->second;
        }
      }
      if (next == contour.size()) {
        break;  // closed the loop
      }
      e = next;
    }
    out.push_back(std::move(line));
  };
  // Open chains first (from vertices whose degree is not 2), then the closed loops.
  for (const auto& [v, e] : ends) {
    if (!used[e] && degree(v) != 2) {
      walk(e, v);
    }
  }
  for (std::size_t e = 0; e < contour.size(); ++e) {
    if (!used[e]) {
      walk(e, contour[e].first);
    }
  }
  return out;
}

}  // namespace skein::scene
