#include "skein/io/ply_export.h"

#include "skein/mesh/weld.h"

#include <array>
#include <cstdio>
#include <deque>
#include <sstream>

namespace skein::io {
namespace {

struct Item {
  std::string comment;  // "<id> <kind> layer <layer name>"
  const std::vector<Vec3>* vertices = nullptr;
  const std::vector<Vec3i>* triangles = nullptr;  // nullptr: a curve
  bool closed = false;
};

std::size_t edgeCount(const Item& item) {
  const std::size_t n = item.vertices->size();
  if (n < 2) {
    return 0;
  }
  return item.closed ? n : n - 1;
}

}  // namespace

std::string plyText(const document::Document& doc) {
  std::vector<Item> items;
  std::deque<mesh::WeldedMesh> welded;  // the surfaces' meshes, as written (stable addresses)
  for (const document::Layer& layer : doc.layers) {
    const std::string in = " layer " + layer.name;  // names may hold spaces: the layer goes last
    for (const document::SceneMesh& m : layer.meshes) {
      items.push_back({m.id + " mesh" + in, &m.mesh->vertices, &m.mesh->triangles, false});
    }
    for (const document::Surface& s : layer.surfaces) {
      const mesh::WeldedMesh& w =
          welded.emplace_back(mesh::weldCoincident(s.vertices, s.triangles));
      items.push_back({s.id + " surface" + in, &w.vertices, &w.triangles, false});
    }
    for (const document::Volume& v : layer.volumes) {
      items.push_back({v.id + " volume" + in, &v.vertices, &v.triangles, false});
    }
    for (const document::Curve& c : layer.curves) {
      items.push_back({c.id + " curve" + in, &c.points, nullptr, c.closed});
    }
  }
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t edges = 0;
  for (const Item& item : items) {
    vertices += item.vertices->size();
    if (item.triangles != nullptr) {
      faces += item.triangles->size();
    } else {
      edges += edgeCount(item);
    }
  }
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment Skein model export\n";
  std::size_t first = 0;
  for (const Item& item : items) {
    std::string comment = item.comment;
    for (char& ch : comment) {
      if (ch == '\n' || ch == '\r') {
        ch = ' ';
      }
    }
    // "comment item <id> <kind> vertices <first> <count> layer <name>"
    const std::size_t layerAt = comment.find(" layer ");
    out << "comment item " << comment.substr(0, layerAt) << " vertices " << first << ' '
        << item.vertices->size() << comment.substr(layerAt) << '\n';
    first += item.vertices->size();
  }
  out << "element vertex " << vertices << "\nproperty double x\nproperty double y\n"
      << "property double z\nelement face " << faces << "\nproperty list uchar int vertex_indices\n"
      << "element edge " << edges << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  std::array<char, 128> line{};
  for (const Item& item : items) {
    for (const Vec3& v : *item.vertices) {
      std::snprintf(line.data(), line.size(), "%.17g %.17g %.17g\n", v.x(), v.y(), v.z());
      out << line.data();
    }
  }
  first = 0;
  for (const Item& item : items) {
    if (item.triangles != nullptr) {
      for (const Vec3i& t : *item.triangles) {
        out << "3 " << first + t[0] << ' ' << first + t[1] << ' ' << first + t[2] << '\n';
      }
    }
    first += item.vertices->size();
  }
  first = 0;
  for (const Item& item : items) {
    if (item.triangles == nullptr) {
      const std::size_t n = item.vertices->size();
      for (std::size_t e = 0; e < edgeCount(item); ++e) {
        out << first + e << ' ' << first + (e + 1) % n << '\n';
      }
    }
    first += item.vertices->size();
  }
  return out.str();
}

}  // namespace skein::io
