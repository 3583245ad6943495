#pragma once
// Data derived from the document and the camera, computed on demand and kept until an edit or a
// camera event that affects it (geometry-central's `require` style). The session owns one cache
// and passes it to tools in their context; tools never keep derived data of their own.
//
// Ready-made entries: ray queries restricted to the layers up to a base layer (scene meshes plus,
// optionally, the sketched surfaces and volumes there, as ray-queryable triangles), ray queries on
// the visible layers above a base layer, the occluding contours of the meshes, surfaces and
// volumes up to a base layer per camera, and a distance field per scene mesh (which can be built
// in the background ahead of need: prefetchDistanceFields). Engines add their own with require(),
// naming what the value depends on.

#include "skein/document/document.h"
#include "skein/scene/distance_field.h"
#include "skein/scene/ray_scene.h"
#include "skein/view/camera.h"

#include <cstddef>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <typeindex>
#include <vector>

namespace skein::cache {

// What a derived value depends on. An edit that changes what it reads drops it: an item it names,
// the geometry (meshes, surfaces, volumes) of one of its layers, or, with `curves`, the curves of
// one of its layers; a change of the layer list drops every value that names layers. With
// `camera`, every camera event drops it too.
struct Dependencies {
  std::vector<std::string> layers;  // layer names whose content the value reads
  bool camera = false;              // the value is for the current camera only
  bool curves = true;               // it reads the curves of `layers`, not only their geometry
  std::vector<document::Id> items;  // single items it reads (a mesh, a surface)
};

// What an edit changed, for invalidation.
struct DocumentChange {
  std::set<std::string> curveLayers;     // layers whose curves changed
  std::set<std::string> geometryLayers;  // layers whose meshes, surfaces or volumes changed
  std::set<document::Id> items;          // every added, replaced or removed item
  bool layerList = false;                // layers were added or removed
};

// Which geometry a restricted ray scene holds.
struct LayerSceneSpec {
  std::string baseLayer;         // layers from the bottom up to and including this one
  bool sketchedGeometry = true;  // also the surfaces and volumes sketched on those layers
};

// What the cache did, for tests and benchmarks.
struct CacheStats {
  std::size_t computed = 0;     // values computed
  std::size_t reused = 0;       // require() calls answered from the cache
  std::size_t invalidated = 0;  // values dropped by edits and camera events
  std::size_t prefetched = 0;   // of the computed, those taken from a background build
};

class DerivedCache {
 public:
  // The value under `key`, computing it with `compute()` when absent. The key must always name
  // the same type T (std::logic_error otherwise). The reference stays valid until the value is
  // invalidated (the next edit or camera event that affects it), so do not keep it across events.
  template <typename T>
  const T& require(const std::string& key, const Dependencies& deps,
                   const std::function<T()>& compute) {
    if (auto it = entries_.find(key); it != entries_.end()) {
      checkType(key, it->second.type, typeid(T));
      ++stats_.reused;
      return *static_cast<const T*>(it->second.value.get());
    }
    auto value = std::make_shared<T>(compute());
    ++stats_.computed;
    const T& ref = *value;
    entries_.insert_or_assign(key, Entry{std::move(value), std::type_index(typeid(T)), deps});
    return ref;
  }

  // Ray queries on the layers up to spec.baseLayer (see LayerSceneSpec); the layer must exist.
  const scene::RayScene& layerScene(const document::Document& doc, const LayerSceneSpec& spec);
  // Ray queries on the visible layers above `baseLayer` (layersAbove: scene meshes, sketched
  // surfaces and volumes), the layer must exist; empty when there are none.
  const scene::RayScene& aboveScene(const document::Document& doc, const std::string& baseLayer);
  // The occluding contours (scene::occludingContours) of every scene mesh, sketched surface and
  // sketched volume on the layers up to `baseLayer`, seen by `camera`, in layer order (per layer
  // its meshes, then its surfaces, then its volumes).
  const std::vector<Polyline3>& occludingContours(const document::Document& doc,
                                                  const std::string& baseLayer,
                                                  const view::Camera& camera);

  // The distance field of one scene mesh (by its id), built once; see scene::DistanceField.
  // A build started by prefetchDistanceFields() is waited for, not started again. Throws
  // InputError when there is no such mesh.
  const scene::DistanceField& distanceField(const document::Document& doc,
                                            const document::Id& meshId);
  // Starts building the distance field of every scene mesh of `doc` that has none and none under
  // way, each on a thread of its own, so that the first stroke that needs one finds it built (or
  // waits for the build under way). The fields are those distanceField() would build; only the
  // threads touch them until distanceField() takes them. Returns how many builds it started.
  std::size_t prefetchDistanceFields(const document::Document& doc);
  // The scene meshes whose distance field is being built in the background and is not ready.
  std::vector<document::Id> fieldsInProgress() const;

  // Drops the values that depend on what the change touched.
  void invalidate(const DocumentChange& change);
  // Drops the values that depend on the camera.
  void invalidateCamera();
  // Drops everything.
  void clear();

  std::size_t size() const { return entries_.size(); }
  bool contains(const std::string& key) const { return entries_.contains(key); }
  const CacheStats& stats() const { return stats_; }

 private:
  struct Entry {
    std::shared_ptr<const void> value;
    std::type_index type;
    Dependencies deps;
  };
  static void checkType(const std::string& key, std::type_index stored, std::type_index wanted);

  using PendingField = std::shared_future<std::shared_ptr<scene::DistanceField>>;
  struct Pending {
    PendingField field;
    document::Id meshId;
  };
  // Drops a pending build (an edit removed its mesh): kept in retired_ until it ends (a future of
  // std::async waits for its thread when destroyed), then forgotten.
  void retire(PendingField field);

  std::map<std::string, Entry> entries_;
  std::map<std::string, Pending> pending_;  // background builds, by the key of their entry
  std::vector<PendingField> retired_;
  std::map<std::string, view::Camera> contourCamera_;  // the camera of each contour entry
  CacheStats stats_;
};

// The visible layers above `baseLayer`, bottom first (throws InputError when it is unknown).
std::vector<std::string> layersAbove(const document::Document& doc, const std::string& baseLayer);

// The layers from the bottom up to and including `baseLayer` (throws InputError when unknown).
std::vector<std::string> layersUpTo(const document::Document& doc, const std::string& baseLayer);

}  // namespace skein::cache
