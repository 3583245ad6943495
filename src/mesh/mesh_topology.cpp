#include "skein/mesh/mesh_topology.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

namespace skein::mesh {
namespace {

// Union-find over the triangles around one vertex.
int findRoot(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    auto& p = parent[static_cast<std::size_t>(x)];
    p = parent[static_cast<std::size_t>(p)];
    x = p;
  }
  return x;
}

}  // namespace

MeshTopology meshTopology(const TriangleMesh& mesh) {
  MeshTopology out;
  // Directed edge (a, b) -> how many triangles traverse it.
  std::map<std::pair<int, int>, int> directed;
  // Triangles around each vertex, and for each undirected edge the triangles using it.
  std::vector<std::vector<int>> around(mesh.vertices.size());
  std::map<std::pair<int, int>, std::vector<int>> edgeTriangles;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3i& tri = mesh.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      ++out.degenerateTriangles;
      continue;
    }
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
    const Vec3& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
    const Vec3& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    out.signedVolume += a.dot(b.cross(c)) / 6.0;
    for (int k = 0; k < 3; ++k) {
      const int u = tri[k];
      const int v = tri[(k + 1) % 3];
      ++directed[{u, v}];
      edgeTriangles[{std::min(u, v), std::max(u, v)}].push_back(static_cast<int>(t));
      around[static_cast<std::size_t>(u)].push_back(static_cast<int>(t));
    }
  }
  for (const auto& [edge, tris] : edgeTriangles) {
    if (tris.size() == 1) {
      ++out.boundaryEdges;
    } else if (tris.size() > 2) {
      ++out.nonManifoldEdges;
    } else {
      const int forward = directed.contains(edge) ? directed.at(edge) : 0;
      const std::pair<int, int> reverse{edge.second, edge.first};
      const int backward = directed.contains(reverse) ? directed.at(reverse) : 0;
      if (forward != 1 || backward != 1) {
        ++out.misorientedEdges;
      }
    }
  }
  // A vertex is manifold when its triangles, joined across the edges at it that two of them
  // share, form one fan.
  for (std::size_t v = 0; v < around.size(); ++v) {
    const std::vector<int>& tris = around[v];
    if (tris.size() <= 1) {
      continue;
    }
    std::vector<int> parent(tris.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto local = [&tris](int t) {
      return static_cast<int>(std::find(tris.begin(), tris.end(), t) - tris.begin());
    };
    for (std::size_t k = 0; k < tris.size(); ++k) {
      const Vec3i& tri = mesh.triangles[static_cast<std::size_t>(tris[k])];
      for (int e = 0; e < 3; ++e) {
        const int other = tri[e];
        if (other == static_cast<int>(v)) {
          continue;
        }
        const int lo = std::min(other, static_cast<int>(v));
        const int hi = std::max(other, static_cast<int>(v));
        for (int t : edgeTriangles.at({lo, hi})) {
          parent[static_cast<std::size_t>(findRoot(parent, local(t)))] =
              findRoot(parent, static_cast<int>(k));
        }
      }
    }
    std::set<int> roots;
    for (std::size_t k = 0; k < tris.size(); ++k) {
      roots.insert(findRoot(parent, static_cast<int>(k)));
    }
    if (roots.size() > 1) {
      ++out.nonManifoldVertices;
    }
  }
  return out;
}

}  // namespace skein::mesh
