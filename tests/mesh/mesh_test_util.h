#pragma once
// Ground truth for the mesh tests, from the triangles alone: enclosed volume and closedness.

#include "skein/mesh/triangle_mesh.h"

#include <map>
#include <utility>

namespace skein::mesh::testing {

// Signed volume by the divergence theorem; positive for a closed outward-facing mesh.
inline double signedVolume(const TriangleMesh& m) {
  double v = 0.0;
  for (const Vec3i& t : m.triangles) {
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  }
  return v;
}

// Every directed edge appears once and its reverse once: closed, manifold, consistently wound.
inline bool isClosedManifold(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const Vec3i& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      ++directed[{t[k], t[(k + 1) % 3]}];
    }
  }
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) {
      return false;
    }
  }
  return true;
}

}  // namespace skein::mesh::testing
