#include "skein/io/obj_export.h"

#include "skein/mesh/weld.h"

#include "skein/io/atomic_file.h"

#include <array>
#include <cstdio>
#include <sstream>

namespace skein::io {
namespace {

// Writes vertices; returns the 1-based index of the first.
std::size_t writeVertices(std::ostream& out, const std::vector<Vec3>& vertices,
                          std::size_t& nextIndex) {
  const std::size_t first = nextIndex;
  std::array<char, 128> line{};
  for (const Vec3& v : vertices) {
    std::snprintf(line.data(), line.size(), "v %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
    out << line.data();
  }
  nextIndex += vertices.size();
  return first;
}

void writeFaces(std::ostream& out, const std::vector<Vec3i>& triangles, std::size_t first) {
  for (const Vec3i& t : triangles) {
    out << "f " << first + t[0] << ' ' << first + t[1] << ' ' << first + t[2] << '\n';
  }
}

}  // namespace

std::string objName(const std::string& name) {
  std::string out;
  out.reserve(name.size());
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c <= 0x20 || c == 0x7F || c == '%' || c == '#' || c == '\\') {
      std::array<char, 4> hex{};
      std::snprintf(hex.data(), hex.size(), "%%%02X", c);
      out += hex.data();
    } else {
      out += ch;
    }
  }
  return out;
}

void writeObj(const document::Document& doc, std::ostream& out) {
  out << "# Skein model export\n";
  std::size_t next = 1;
  for (const document::Layer& layer : doc.layers) {
    out << "g " << objName(layer.name) << '\n';
    for (const document::SceneMesh& m : layer.meshes) {
      out << "o " << objName(m.id) << '\n';
      writeFaces(out, m.mesh->triangles, writeVertices(out, m.mesh->vertices, next));
    }
    for (const document::Surface& s : layer.surfaces) {
      out << "o " << objName(s.id) << '\n';
      const mesh::WeldedMesh welded = mesh::weldCoincident(s.vertices, s.triangles);
      writeFaces(out, welded.triangles, writeVertices(out, welded.vertices, next));
    }
    for (const document::Volume& v : layer.volumes) {
      out << "o " << objName(v.id) << '\n';
      writeFaces(out, v.triangles, writeVertices(out, v.vertices, next));
    }
    for (const document::Curve& c : layer.curves) {
      out << "o " << objName(c.id) << '\n';
      const std::size_t first = writeVertices(out, c.points, next);
      out << 'l';
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        out << ' ' << first + i;
      }
      if (c.closed) {
        out << ' ' << first;
      }
      out << '\n';
    }
  }
}

std::string objText(const document::Document& doc) {
  std::ostringstream out;
  writeObj(doc, out);
  return out.str();
}

void writeObjFile(const document::Document& doc, const std::filesystem::path& path) {
  writeFileAtomically(path, objText(doc));
}

}  // namespace skein::io
