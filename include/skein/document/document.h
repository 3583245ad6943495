#pragma once
// The sketch model: ordered layers, each holding scene meshes and the curves, surfaces and volumes
// sketched on it. Every item has a stable id ("c1", "s1", "v1", "m1") that is never reused.

#include "skein/document/engine_data.h"
#include "skein/document/stroke.h"
#include "skein/mesh/triangle_mesh.h"
#include "skein/types.h"
#include "skein/view/camera.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace skein::document {

// A stroke as it was drawn: the pen samples and the camera they were drawn in.
struct DrawnStroke {
  Stroke stroke;
  view::Camera camera;

  bool operator==(const DrawnStroke&) const = default;
};

// A 3D curve: a world-space polyline plus the strokes it came from and how it was made.
struct Curve {
  Id id;
  Polyline3 points;
  bool closed = false;
  std::string tool;  // the tool that made it ("plane", "view_plane", ...)
  std::string type;  // the inferred curve type ("planar", ...)
  std::vector<DrawnStroke> strokes;
  DataMap data;  // the engine's typed data ("ink.spline", "shell.heights", ...)

  bool operator==(const Curve&) const = default;
};

// The pressure a curve was drawn with, for its width (the renderer's and the SVG export's): the
// mean over its strokes of their mean pressure, in [0, 1]; 1 for a curve with no strokes.
double drawnPressure(const Curve& curve);

// The rows x columns of a structured patch whose vertices are a row-major grid (a tessellated
// Coons patch: vertex (i, j) is vertices[i * columns + j]); 0 x 0 = an unstructured mesh.
struct PatchGrid {
  std::uint32_t rows = 0;
  std::uint32_t columns = 0;

  bool structured() const { return rows > 0 && columns > 0; }
  bool operator==(const PatchGrid&) const = default;
};

// A triangulated surface patch, world space, with the ids of the curves that bound it.
struct Surface {
  Id id;
  std::vector<Vec3> vertices;
  std::vector<Vec3i> triangles;
  std::vector<Id> boundary;
  PatchGrid grid;    // set when `vertices` is a structured grid (exported as a B-spline surface)
  std::string type;  // how it was made ("coons", "envelope", ...); "" = unspecified
  DataMap data;      // the engine's typed data

  bool operator==(const Surface&) const = default;
};

// Hexahedral elements, world space, for simulation: each cell names 8 vertices in VTK's
// VTK_HEXAHEDRON order (bottom face 0-1-2-3 counter-clockwise seen from the top, then 4-7 above).
struct HexMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 8>> cells;

  bool empty() const { return cells.empty(); }
  bool operator==(const HexMesh&) const = default;
};

// A solid bounded by a triangle mesh, world space, with the ids of the surfaces it was made from.
// `closed` is true only when the mesh was checked to be closed, manifold and consistently oriented.
struct Volume {
  Id id;
  std::vector<Vec3> vertices;
  std::vector<Vec3i> triangles;
  bool closed = true;
  std::vector<Id> surfaces;
  HexMesh hex;   // optional hexahedral elements of the same solid (the Coons grid swept)
  DataMap data;  // the engine's typed data

  bool operator==(const Volume&) const = default;
};

// A mesh of the scene, already in world space. Meshes are immutable and shared.
struct SceneMesh {
  Id id;
  std::string source;  // where it came from: "builtin:sphere" or a file path as written
  std::shared_ptr<const mesh::TriangleMesh> mesh;
  std::uint32_t sceneObject = 0;  // its object id in the session's scene::RayScene

  bool operator==(const SceneMesh& o) const {
    const bool sameMesh = mesh == o.mesh || (mesh && o.mesh && *mesh == *o.mesh);  // by value
    return id == o.id && source == o.source && sameMesh && sceneObject == o.sceneObject;
  }
};

// A layer; its name is unique in the document and is how events and models refer to it. Layers
// are ordered bottom first; a layer's geometry is the base for the layers above it.
struct Layer {
  std::string name;
  std::vector<SceneMesh> meshes;
  std::vector<Curve> curves;
  std::vector<Surface> surfaces;
  std::vector<Volume> volumes;
  bool visible = true;  // hidden layers are not drawn (they still count as base geometry)
  bool locked = false;  // a locked layer refuses strokes and deletions of its items

  bool operator==(const Layer&) const = default;
};

// Kinds of ids, with their prefixes.
enum class ItemKind { Curve, Surface, Volume, Mesh };

class Document {
 public:
  std::vector<Layer> layers;
  // Per-tool engine state, undoable like the items: keys "<tool>.<name>" ("ink.wet_curve").
  DataMap toolState;

  // The layer with this name; throws InputError naming the layer and listing the known ones.
  Layer& layer(const std::string& name);
  const Layer& layer(const std::string& name) const;
  bool hasLayer(const std::string& name) const;
  // Appends an empty layer; throws InputError when the name is empty or taken.
  Layer& addLayer(const std::string& name);

  // A fresh id of the given kind ("c7"); ids are never handed out twice.
  Id allocateId(ItemKind kind);
  // The id the k-th next allocateId(kind) will return (k = 0: the next one), without taking it.
  // The session gives new items of an edit their ids in the order of the additions, so a tool
  // can name, in the same edit's tool state, an item it adds.
  Id peekId(ItemKind kind, std::uint64_t k = 0) const;
  // The id counters, to restore them when an edit that allocated ids is abandoned.
  using IdCounters = std::array<std::uint64_t, 4>;
  IdCounters idCounters() const { return nextId_; }
  void restoreIdCounters(const IdCounters& counters) { nextId_ = counters; }

  // The curve (surface, volume) with this id, or nullptr.
  const Curve* findCurve(const Id& id) const;
  const Surface* findSurface(const Id& id) const;
  const Volume* findVolume(const Id& id) const;
  // The layer holding the curve, surface or volume with this id, or nullptr.
  const Layer* layerOf(const Id& id) const;
  // The index of a layer (bottom = 0); throws InputError like layer().
  std::size_t layerIndex(const std::string& name) const;
  // Total counts over all layers.
  std::size_t curveCount() const;

  // Throws std::logic_error when an invariant is broken: duplicate layer names or item ids, an id
  // without its kind's prefix or beyond the id counter, a curve with fewer than 2 points or a
  // non-finite point, a surface/volume index out of range, a reference to a missing item (a
  // surface's boundary curves, a volume's surfaces, the ids engine data and tool state refer to).
  void validate() const;

  bool operator==(const Document&) const = default;

 private:
  IdCounters nextId_ = {1, 1, 1, 1};
};

}  // namespace skein::document
