#include "skein/io/glb_export.h"

#include "skein/mesh/weld.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>

namespace skein::io {
namespace {

constexpr int kFloat = 5126;        // componentType FLOAT
constexpr int kUnsignedInt = 5125;  // componentType UNSIGNED_INT
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kTriangles = 4;
constexpr int kLineStrip = 3;

// Builds the JSON and the binary buffer item by item.
class GlbBuilder {
 public:
  GlbBuilder() {
    json_["asset"] = {{"version", "2.0"}, {"generator", "Skein"}};
    json_["scene"] = 0;
    json_["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array()}}});
    json_["nodes"] = nlohmann::json::array();
    json_["meshes"] = nlohmann::json::array();
    json_["accessors"] = nlohmann::json::array();
    json_["bufferViews"] = nlohmann::json::array();
  }

  // Adds a root node for a layer; returns its index.
  std::size_t addLayer(const std::string& name) {
    const std::size_t node = json_["nodes"].size();
    json_["nodes"].push_back({{"name", name}, {"children", nlohmann::json::array()}});
    json_["scenes"][0]["nodes"].push_back(node);
    return node;
  }

  // Adds an item under a layer node: a mesh of one primitive with these positions and indices.
  void addItem(std::size_t layerNode, const std::string& name, const std::vector<Vec3>& vertices,
               const std::vector<std::uint32_t>& indices, int mode) {
    if (vertices.empty() || indices.empty()) {
      return;
    }
    const std::size_t positions = addPositions(vertices);
    const std::size_t elements = addIndices(indices);
    const std::size_t mesh = json_["meshes"].size();
    json_["meshes"].push_back(
        {{"name", name},
         {"primitives",
          {{{"attributes", {{"POSITION", positions}}}, {"indices", elements}, {"mode", mode}}}}});
    const std::size_t node = json_["nodes"].size();
    json_["nodes"].push_back({{"name", name}, {"mesh", mesh}});
    json_["nodes"][layerNode]["children"].push_back(node);
  }

  std::string finish() {
    for (auto& node : json_["nodes"]) {
      if (node.contains("children") && node["children"].empty()) {
        node.erase("children");
      }
    }
    if (json_["meshes"].empty()) {
      json_.erase("meshes");
      json_.erase("accessors");
      json_.erase("bufferViews");
    } else {
      json_["buffers"] = nlohmann::json::array({{{"byteLength", bin_.size()}}});
    }
    // Names that are not valid UTF-8 get U+FFFD rather than an exception.
    std::string text = json_.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    text.append((4 - text.size() % 4) % 4, ' ');
    bin_.append((4 - bin_.size() % 4) % 4, '\0');
    const std::size_t total = 12 + 8 + text.size() + (bin_.empty() ? 0 : 8 + bin_.size());
    std::string out;
    out.reserve(total);
    append(out, 0x46546C67U);  // "glTF"
    append(out, 2U);
    append(out, static_cast<std::uint32_t>(total));
    append(out, static_cast<std::uint32_t>(text.size()));
    append(out, 0x4E4F534AU);  // "JSON"
    out += text;
    if (!bin_.empty()) {
      append(out, static_cast<std::uint32_t>(bin_.size()));
      append(out, 0x004E4942U);  // "BIN\0"
      out += bin_;
    }
    return out;
  }

 private:
  static void append(std::string& out, std::uint32_t value) {  // little-endian
    for (int b = 0; b < 4; ++b) {
      out += static_cast<char>((value >> (8 * b)) & 0xFFU);
    }
  }
  static void appendFloat(std::string& out, float value) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    append(out, bits);
  }

  // A buffer view over the bytes appended from `offset` (4-byte aligned: every element is 4 bytes).
  std::size_t addView(std::size_t offset, int target) {
    const std::size_t view = json_["bufferViews"].size();
    json_["bufferViews"].push_back({{"buffer", 0},
                                    {"byteOffset", offset},
                                    {"byteLength", bin_.size() - offset},
                                    {"target", target}});
    return view;
  }

  std::size_t addPositions(const std::vector<Vec3>& vertices) {
    const std::size_t offset = bin_.size();
    std::array<float, 3> lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::max()};
    std::array<float, 3> hi{-lo[0], -lo[1], -lo[2]};
    for (const Vec3& v : vertices) {
      for (int k = 0; k < 3; ++k) {
        const auto f = static_cast<float>(v[k]);
        appendFloat(bin_, f);
        lo[static_cast<std::size_t>(k)] = std::min(lo[static_cast<std::size_t>(k)], f);
        hi[static_cast<std::size_t>(k)] = std::max(hi[static_cast<std::size_t>(k)], f);
      }
    }
    const std::size_t view = addView(offset, kArrayBuffer);
    const std::size_t accessor = json_["accessors"].size();
    json_["accessors"].push_back({{"bufferView", view},
                                  {"componentType", kFloat},
                                  {"count", vertices.size()},
                                  {"type", "VEC3"},
                                  {"min", lo},
                                  {"max", hi}});
    return accessor;
  }

  std::size_t addIndices(const std::vector<std::uint32_t>& indices) {
    const std::size_t offset = bin_.size();
    for (const std::uint32_t i : indices) {
      append(bin_, i);
    }
    const std::size_t view = addView(offset, kElementArrayBuffer);
    const std::size_t accessor = json_["accessors"].size();
    json_["accessors"].push_back({{"bufferView", view},
                                  {"componentType", kUnsignedInt},
                                  {"count", indices.size()},
                                  {"type", "SCALAR"}});
    return accessor;
  }

  nlohmann::json json_;
  std::string bin_;
};

std::vector<std::uint32_t> triangleIndices(const std::vector<Vec3i>& triangles) {
  std::vector<std::uint32_t> out;
  out.reserve(3 * triangles.size());
  for (const Vec3i& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      out.push_back(static_cast<std::uint32_t>(t[k]));
    }
  }
  return out;
}

}  // namespace

std::string glbBytes(const document::Document& doc) {
  GlbBuilder glb;
  for (const document::Layer& layer : doc.layers) {
    const std::size_t layerNode = glb.addLayer(layer.name);
    for (const document::SceneMesh& m : layer.meshes) {
      glb.addItem(layerNode, m.id, m.mesh->vertices, triangleIndices(m.mesh->triangles),
                  kTriangles);
    }
    for (const document::Surface& s : layer.surfaces) {
      const mesh::WeldedMesh welded = mesh::weldCoincident(s.vertices, s.triangles);
      glb.addItem(layerNode, s.id, welded.vertices, triangleIndices(welded.triangles), kTriangles);
    }
    for (const document::Volume& v : layer.volumes) {
      glb.addItem(layerNode, v.id, v.vertices, triangleIndices(v.triangles), kTriangles);
    }
    for (const document::Curve& c : layer.curves) {
      std::vector<std::uint32_t> strip(c.points.size());
      for (std::size_t i = 0; i < strip.size(); ++i) {
        strip[i] = static_cast<std::uint32_t>(i);
      }
      if (c.closed && !strip.empty()) {
        strip.push_back(0);
      }
      glb.addItem(layerNode, c.id, c.points, strip, kLineStrip);
    }
  }
  return glb.finish();
}

}  // namespace skein::io
