#include "skein/document/document.h"

#include "skein/error.h"

#include <algorithm>
#include <array>
#include <set>
#include <stdexcept>
#include <string>

namespace skein::document {
namespace {

constexpr std::array<const char*, 4> kPrefix = {"c", "s", "v", "m"};

// The counter value of an id like "c12" of the given prefix, or 0 when it is not of that form.
std::uint64_t idNumber(const Id& id, const char* prefix) {
  const std::string p(prefix);
  if (id.size() <= p.size() || id.compare(0, p.size(), p) != 0) {
    return 0;
  }
  std::uint64_t n = 0;
  for (std::size_t i = p.size(); i < id.size(); ++i) {
    if (id[i] < '0' || id[i] > '9') {
      return 0;
    }
    n = n * 10 + static_cast<std::uint64_t>(id[i] - '0');
  }
  return n;
}

template <typename Item>
void checkIds(const std::vector<Item>& items, const char* prefix, std::uint64_t next,
              std::set<Id>& seen) {
  for (const Item& item : items) {
    const std::uint64_t n = idNumber(item.id, prefix);
    if (n == 0 || n >= next) {
      throw std::logic_error("document: id '" + item.id + "' is not a valid " + prefix + "<n> id");
    }
    if (!seen.insert(item.id).second) {
      throw std::logic_error("document: duplicate id '" + item.id + "'");
    }
  }
}

void checkTriangles(const std::vector<Vec3>& vertices, const std::vector<Vec3i>& triangles,
                    const Id& id) {
  for (const Vec3& v : vertices) {
    if (!allFinite(v)) {
      throw std::logic_error("document: '" + id + "' has a non-finite vertex");
    }
  }
  const auto n = static_cast<int>(vertices.size());
  for (const Vec3i& t : triangles) {
    if ((t.array() < 0).any() || (t.array() >= n).any()) {
      throw std::logic_error("document: '" + id + "' has a triangle index out of range");
    }
  }
}

// The item with this id in one kind's lists (`list` of every layer), or nullptr.
template <typename T>
const T* findIn(const std::vector<Layer>& layers, std::vector<T> Layer::*list, const Id& id) {
  for (const Layer& l : layers) {
    for (const T& x : l.*list) {
      if (x.id == id) {
        return &x;
      }
    }
  }
  return nullptr;
}

}  // namespace

Layer& Document::layer(const std::string& name) {
  return const_cast<Layer&>(static_cast<const Document*>(this)->layer(name));
}

const Layer& Document::layer(const std::string& name) const {
  for (const Layer& l : layers) {
    if (l.name == name) {
      return l;
    }
  }
  std::string known;
  for (const Layer& l : layers) {
    known += (known.empty() ? "" : ", ") + l.name;
  }
  throw InputError("layer '" + name +
                   "' does not exist; layers are: " + (known.empty() ? "(none)" : known));
}

bool Document::hasLayer(const std::string& name) const {
  return std::ranges::any_of(layers, [&name](const Layer& l) { return l.name == name; });
}

Layer& Document::addLayer(const std::string& name) {
  if (name.empty()) {
    throw InputError("layer name: expected a non-empty string");
  }
  if (hasLayer(name)) {
    throw InputError("layer name: '" + name + "' is already used");
  }
  layers.push_back(Layer{name, {}, {}, {}, {}, true, false});
  return layers.back();
}

Id Document::allocateId(ItemKind kind) {
  const auto k = static_cast<std::size_t>(kind);
  return kPrefix[k] + std::to_string(nextId_[k]++);
}

Id Document::peekId(ItemKind kind, std::uint64_t k) const {
  const auto i = static_cast<std::size_t>(kind);
  return kPrefix[i] + std::to_string(nextId_[i] + k);
}

const Curve* Document::findCurve(const Id& id) const {
  return findIn(layers, &Layer::curves, id);
}

const Surface* Document::findSurface(const Id& id) const {
  return findIn(layers, &Layer::surfaces, id);
}

const Volume* Document::findVolume(const Id& id) const {
  return findIn(layers, &Layer::volumes, id);
}

const Layer* Document::layerOf(const Id& id) const {
  auto has = [&id](const auto& list) {
    return std::ranges::any_of(list, [&id](const auto& x) { return x.id == id; });
  };
  for (const Layer& l : layers) {
    if (has(l.curves) || has(l.surfaces) || has(l.volumes)) {
      return &l;
    }
  }
  return nullptr;
}

std::size_t Document::layerIndex(const std::string& name) const {
  const Layer& l = layer(name);
  return static_cast<std::size_t>(&l - layers.data());
}

std::size_t Document::curveCount() const {
  std::size_t n = 0;
  for (const Layer& l : layers) {
    n += l.curves.size();
  }
  return n;
}

void Document::validate() const {
  std::set<std::string> names;
  std::set<Id> ids;
  for (const Layer& l : layers) {
    if (l.name.empty() || !names.insert(l.name).second) {
      throw std::logic_error("document: empty or duplicate layer name '" + l.name + "'");
    }
    checkIds(l.curves, kPrefix[0], nextId_[0], ids);
    checkIds(l.surfaces, kPrefix[1], nextId_[1], ids);
    checkIds(l.volumes, kPrefix[2], nextId_[2], ids);
    checkIds(l.meshes, kPrefix[3], nextId_[3], ids);
    for (const Curve& c : l.curves) {
      if (c.points.size() < 2) {
        throw std::logic_error("document: curve '" + c.id + "' has fewer than 2 points");
      }
      for (const Vec3& p : c.points) {
        if (!allFinite(p)) {
          throw std::logic_error("document: curve '" + c.id + "' has a non-finite point");
        }
      }
    }
    for (const SceneMesh& m : l.meshes) {
      if (!m.mesh) {
        throw std::logic_error("document: mesh '" + m.id + "' has no geometry");
      }
    }
    for (const Surface& s : l.surfaces) {
      checkTriangles(s.vertices, s.triangles, s.id);
      if (s.grid.structured() &&
          static_cast<std::size_t>(s.grid.rows) * s.grid.columns != s.vertices.size()) {
        throw std::logic_error("document: surface '" + s.id + "' has a " +
                               std::to_string(s.grid.rows) + " x " +
                               std::to_string(s.grid.columns) + " grid but " +
                               std::to_string(s.vertices.size()) + " vertices");
      }
    }
    for (const Volume& v : l.volumes) {
      checkTriangles(v.vertices, v.triangles, v.id);
      for (const auto& cell : v.hex.cells) {
        for (const std::uint32_t k : cell) {
          if (k >= v.hex.vertices.size()) {
            throw std::logic_error("document: volume '" + v.id + "' has a hexahedron vertex " +
                                   std::to_string(k) + " of " +
                                   std::to_string(v.hex.vertices.size()));
          }
        }
      }
    }
  }
  auto checkRefs = [this](const std::vector<Id>& refs, const std::string& owner) {
    for (const Id& r : refs) {
      if (layerOf(r) == nullptr) {
        throw std::logic_error("document: " + owner + " refers to unknown item '" + r + "'");
      }
    }
  };
  for (const Layer& l : layers) {
    for (const Curve& c : l.curves) {
      for (const auto& [key, value] : c.data.values()) {
        checkRefs(value->references(), "curve '" + c.id + "' data '" + key + "'");
      }
    }
    for (const Surface& s : l.surfaces) {
      for (const auto& [key, value] : s.data.values()) {
        checkRefs(value->references(), "surface '" + s.id + "' data '" + key + "'");
      }
      for (const Id& b : s.boundary) {
        if (findCurve(b) == nullptr) {
          throw std::logic_error("document: surface '" + s.id + "' is bounded by unknown curve '" +
                                 b + "'");
        }
      }
    }
    for (const Volume& v : l.volumes) {
      for (const auto& [key, value] : v.data.values()) {
        checkRefs(value->references(), "volume '" + v.id + "' data '" + key + "'");
      }
      for (const Id& b : v.surfaces) {
        if (findSurface(b) == nullptr) {
          throw std::logic_error("document: volume '" + v.id + "' is made from unknown surface '" +
                                 b + "'");
        }
      }
    }
  }
  for (const auto& [key, value] : toolState.values()) {
    checkRefs(value->references(), "tool state '" + key + "'");
  }
}

double drawnPressure(const Curve& curve) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const DrawnStroke& s : curve.strokes) {
    if (!s.stroke.points.empty()) {
      sum += s.stroke.meanPressure();
      ++n;
    }
  }
  return n > 0 ? sum / static_cast<double>(n) : 1.0;
}

}  // namespace skein::document
