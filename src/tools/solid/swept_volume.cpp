#include "skein/tools/solid/swept_volume.h"

#include "skein/error.h"

#include <array>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace skein::tools::solid {
namespace {

using Key = std::tuple<double, double, double>;

}  // namespace

SweptVolume sweptVolume(const document::Surface& top, const Footprint& footprint,
                        const SweptVolumeOptions& options) {
  if (top.triangles.empty() || top.vertices.empty()) {
    throw InputError("surface '" + top.id +
                     "': expected triangles to make a volume from, found "
                     "none");
  }
  if (options.layers < 1) {
    throw InputError("layers: expected at least 1, found " + std::to_string(options.layers));
  }
  const int k = options.layers;
  // Weld exactly coincident vertices.
  std::map<Key, int> welded;
  std::vector<int> weldOf(top.vertices.size());
  std::vector<Vec3> unique;
  for (std::size_t v = 0; v < top.vertices.size(); ++v) {
    const Vec3& p = top.vertices[v];
    const auto [it, added] =
        welded.try_emplace(Key{p.x(), p.y(), p.z()}, static_cast<int>(unique.size()));
    if (added) {
      unique.push_back(p);
    }
    weldOf[v] = it->second;
  }
  std::vector<Vec3i> tris;
  for (const Vec3i& t : top.triangles) {
    const Vec3i w(weldOf[static_cast<std::size_t>(t[0])], weldOf[static_cast<std::size_t>(t[1])],
                  weldOf[static_cast<std::size_t>(t[2])]);
    if (w[0] != w[1] && w[1] != w[2] && w[2] != w[0]) {
      tris.push_back(w);
    }
  }
  std::vector<Vec3> base;
  base.reserve(unique.size());
  for (const Vec3& p : unique) {
    const Vec3 f = footprint(p);
    if (!allFinite(f)) {
      throw InputError("surface '" + top.id + "': a vertex has no footprint on the base geometry");
    }
    base.push_back(f);
  }
  // Directed boundary edges of the top: those whose reverse no triangle uses.
  std::set<std::pair<int, int>> directed;
  for (const Vec3i& t : tris) {
    for (int e = 0; e < 3; ++e) {
      directed.insert({t[e], t[(e + 1) % 3]});
    }
  }
  std::vector<std::pair<int, int>> boundaryEdges;
  for (const Vec3i& t : tris) {
    for (int e = 0; e < 3; ++e) {
      const int a = t[e];
      const int b = t[(e + 1) % 3];
      if (!directed.contains({b, a})) {
        boundaryEdges.emplace_back(a, b);
      }
    }
  }
  // Vertices: the top (level k) and the footprint (level 0) of every vertex, and the levels in
  // between for the vertices on the boundary.
  SweptVolume out;
  auto& verts = out.boundary.vertices;
  const int n = static_cast<int>(unique.size());
  verts = unique;
  verts.insert(verts.end(), base.begin(), base.end());
  std::map<std::pair<int, int>, int> middle;  // (vertex, level) -> index
  const auto at = [&](int v, int level) -> int {
    if (level == k) {
      return v;
    }
    if (level == 0) {
      return n + v;
    }
    const auto [it, added] = middle.try_emplace({v, level}, static_cast<int>(verts.size()));
    if (added) {
      const double t = static_cast<double>(level) / static_cast<double>(k);
      const auto uv = static_cast<std::size_t>(v);
      verts.emplace_back((1.0 - t) * base[uv] + t * unique[uv]);
    }
    return it->second;
  };
  auto& faces = out.boundary.triangles;
  for (const Vec3i& t : tris) {
    faces.push_back(t);
    faces.emplace_back(n + t[0], n + t[2], n + t[1]);
  }
  for (const auto& [a, b] : boundaryEdges) {
    for (int level = k; level > 0; --level) {
      const int a1 = at(a, level);
      const int b1 = at(b, level);
      const int a0 = at(a, level - 1);
      const int b0 = at(b, level - 1);
      faces.emplace_back(b1, a1, a0);
      faces.emplace_back(b1, a0, b0);
    }
  }
  out.topology = mesh::meshTopology(out.boundary);
  const bool flip = out.topology.signedVolume < 0.0;
  if (flip) {
    for (Vec3i& f : faces) {
      std::swap(f[1], f[2]);
    }
    out.topology = mesh::meshTopology(out.boundary);
  }
  if (top.grid.structured() &&
      static_cast<std::size_t>(top.grid.rows) * top.grid.columns == top.vertices.size()) {
    const std::uint32_t rows = top.grid.rows;
    const std::uint32_t cols = top.grid.columns;
    const auto layerSize = rows * cols;
    for (int level = 0; level <= k; ++level) {
      const double t = static_cast<double>(level) / static_cast<double>(k);
      for (std::size_t v = 0; v < top.vertices.size(); ++v) {
        const auto w = static_cast<std::size_t>(weldOf[v]);
        out.hex.vertices.emplace_back((1.0 - t) * base[w] + t * unique[w]);
      }
    }
    const auto index = [&](std::uint32_t i, std::uint32_t j, int level) {
      return static_cast<std::uint32_t>(level) * layerSize + i * cols + j;
    };
    for (int level = 0; level < k; ++level) {
      for (std::uint32_t i = 0; i + 1 < rows; ++i) {
        for (std::uint32_t j = 0; j + 1 < cols; ++j) {
          // Counter-clockwise seen from the top: along u then v when du x dv points away from
          // the footprint (the unflipped case), else along v then u.
          std::array<std::pair<std::uint32_t, std::uint32_t>, 4> quad = {
              std::pair{i, j}, std::pair{i, j + 1}, std::pair{i + 1, j + 1}, std::pair{i + 1, j}};
          if (flip) {
            std::swap(quad[1], quad[3]);
          }
          std::array<std::uint32_t, 8> cell{};
          for (std::size_t c = 0; c < 4; ++c) {
            cell[c] = index(quad[c].first, quad[c].second, level);
            cell[c + 4] = index(quad[c].first, quad[c].second, level + 1);
          }
          out.hex.cells.push_back(cell);
        }
      }
    }
  }
  return out;
}

}  // namespace skein::tools::solid
