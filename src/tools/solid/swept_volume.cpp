#include "skein/tools/solid/swept_volume.h"

#include "skein/error.h"
#include "skein/geometry/arc_length.h"
#include "skein/mesh/weld.h"
#include "skein/scene/ray_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace skein::tools::solid {

Footprint footprintOn(const scene::RayScene& base) {
  return [&base](const Vec3& p) {
    const auto hit = base.closestPoint(p);
    return hit ? hit->point : Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  };
}
namespace {

// How many columns (level 0 to level k of each welded vertex) point to the other side of the
// surface (`tris` on the columns' level k) than the others: the fewer of those along and those
// against the area-weighted vertex normals. Columns up to 1e-3 of the longest are left out: a
// vertex on the base geometry has no side (its footprint is a closest point, in float).
std::size_t invertedColumns(const std::vector<Vec3i>& tris, const std::vector<Polyline3>& columns,
                            int k) {
  const auto uk = static_cast<std::size_t>(k);
  std::vector<Vec3> normals(columns.size(), Vec3::Zero());
  for (const Vec3i& t : tris) {
    const Vec3& a = columns[static_cast<std::size_t>(t[0])][uk];
    const Vec3& b = columns[static_cast<std::size_t>(t[1])][uk];
    const Vec3& c = columns[static_cast<std::size_t>(t[2])][uk];
    const Vec3 n = (b - a).cross(c - a);
    for (int e = 0; e < 3; ++e) {
      normals[static_cast<std::size_t>(t[e])] += n;
    }
  }
  double longest = 0.0;
  for (const Polyline3& c : columns) {
    longest = std::max(longest, (c[uk] - c[0]).norm());
  }
  std::size_t along = 0;
  std::size_t against = 0;
  for (std::size_t v = 0; v < columns.size(); ++v) {
    const Vec3 d = columns[v][uk] - columns[v][0];
    if (d.norm() <= 1e-3 * longest || normals[v].squaredNorm() == 0.0) {
      continue;
    }
    (d.dot(normals[v]) > 0.0 ? along : against) += 1;
  }
  return std::min(along, against);
}

// The volume swept by the welded surface (its `vertices` and `triangles`) along columns:
// columns[v][l] is vertex v at level l (0 .. k); `weldOf` maps the surface's grid vertices to
// the welded ones.
SweptVolume sweepColumns(const document::Surface& top, const std::vector<int>& weldOf,
                         const std::vector<Vec3i>& tris, const std::vector<Polyline3>& columns,
                         int k) {
  // Directed boundary edges of the surface: those whose reverse no triangle uses.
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
  // Vertices: level k and level 0 of every vertex, and the levels in between for the vertices
  // on the boundary.
  SweptVolume out;
  auto& verts = out.boundary.vertices;
  const int n = static_cast<int>(columns.size());
  const auto uk = static_cast<std::size_t>(k);
  for (const Polyline3& c : columns) {
    verts.push_back(c[uk]);
  }
  for (const Polyline3& c : columns) {
    verts.push_back(c[0]);
  }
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
      verts.push_back(columns[static_cast<std::size_t>(v)][static_cast<std::size_t>(level)]);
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
  out.invertedColumns = invertedColumns(tris, columns, k);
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
      for (std::size_t v = 0; v < top.vertices.size(); ++v) {
        out.hex.vertices.push_back(
            columns[static_cast<std::size_t>(weldOf[v])][static_cast<std::size_t>(level)]);
      }
    }
    const auto index = [&](std::uint32_t i, std::uint32_t j, int level) {
      return static_cast<std::uint32_t>(level) * layerSize + i * cols + j;
    };
    for (int level = 0; level < k; ++level) {
      for (std::uint32_t i = 0; i + 1 < rows; ++i) {
        for (std::uint32_t j = 0; j + 1 < cols; ++j) {
          // Counter-clockwise seen from level k: along u then v when du x dv points away from
          // level 0 (the unflipped case), else along v then u.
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

// The surface's vertices welded where they coincide exactly, and its triangles on them without
// the ones that collapse.
mesh::WeldedMesh weld(const document::Surface& top) {
  return mesh::weldCoincident(top.vertices, top.triangles);
}

void checkSweep(const document::Surface& top, int layers) {
  if (top.triangles.empty() || top.vertices.empty()) {
    throw InputError("surface '" + top.id +
                     "': expected triangles to make a volume from, found none");
  }
  if (layers < 1) {
    throw InputError("layers: expected at least 1, found " + std::to_string(layers));
  }
}

}  // namespace

SweptVolume sweptVolume(const document::Surface& top, const Footprint& footprint,
                        const SweptVolumeOptions& options) {
  checkSweep(top, options.layers);
  const int k = options.layers;
  const mesh::WeldedMesh w = weld(top);
  std::vector<Polyline3> columns;
  columns.reserve(w.vertices.size());
  for (const Vec3& p : w.vertices) {
    const Vec3 f = footprint(p);
    if (!allFinite(f)) {
      throw InputError("surface '" + top.id + "': a vertex has no footprint on the base geometry");
    }
    Polyline3 column;
    for (int level = 0; level <= k; ++level) {
      const double t = static_cast<double>(level) / static_cast<double>(k);
      column.emplace_back(level == k ? p : Vec3((1.0 - t) * f + t * p));
    }
    columns.push_back(std::move(column));
  }
  return sweepColumns(top, w.weldOf, w.triangles, columns, k);
}

SweptVolume extrudedVolume(const document::Surface& surface, const Polyline3& path,
                           const SweptVolumeOptions& options) {
  checkSweep(surface, options.layers);
  if (path.size() < 2) {
    throw InputError("extrusion path: expected at least 2 points, found " +
                     std::to_string(path.size()));
  }
  const std::vector<double> arc = geometry::cumulativeArcLength<3>(path);
  if (!(arc.back() > 0.0) || !std::isfinite(arc.back())) {
    throw InputError("extrusion path: expected a finite positive length");
  }
  const int k = options.layers;
  std::vector<Vec3> shift;
  for (int level = 0; level <= k; ++level) {
    const double s = arc.back() * static_cast<double>(level) / static_cast<double>(k);
    shift.emplace_back(geometry::pointAtArcLength<3>(path, arc, s) - path.front());
  }
  shift.front() = Vec3::Zero();
  const mesh::WeldedMesh w = weld(surface);
  std::vector<Polyline3> columns;
  columns.reserve(w.vertices.size());
  for (const Vec3& p : w.vertices) {
    Polyline3 column;
    for (const Vec3& d : shift) {
      column.emplace_back(p + d);
    }
    columns.push_back(std::move(column));
  }
  return sweepColumns(surface, w.weldOf, w.triangles, columns, k);
}

}  // namespace skein::tools::solid
