#include "skein/mesh/weld.h"

#include <cstddef>
#include <map>
#include <tuple>

namespace skein::mesh {

WeldedMesh weldCoincident(const std::vector<Vec3>& vertices, const std::vector<Vec3i>& triangles) {
  WeldedMesh w;
  std::map<std::tuple<double, double, double>, int> index;
  w.weldOf.resize(vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const Vec3& p = vertices[v];
    const auto [it, added] =
        index.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(w.vertices.size()));
    if (added) {
      w.vertices.push_back(p);
    }
    w.weldOf[v] = it->second;
  }
  for (const Vec3i& t : triangles) {
    const Vec3i m(w.weldOf[static_cast<std::size_t>(t[0])],
                  w.weldOf[static_cast<std::size_t>(t[1])],
                  w.weldOf[static_cast<std::size_t>(t[2])]);
    if (m[0] != m[1] && m[1] != m[2] && m[2] != m[0]) {
      w.triangles.push_back(m);
    }
  }
  return w;
}

}  // namespace skein::mesh
