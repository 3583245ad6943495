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
#include "skein/progress.h"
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

// Thrown by DerivedCache::distanceField() while waiting is off (NoWaiting) and the field is not
// built yet: a stroke's live preview skips the reading until it is.
class NotReady : public InputError {
 public:
  using InputError::InputError;
};

class DerivedCache {
 public:
  DerivedCache() = default;
  // Cancels the background builds still running and waits for them to stop.
  ~DerivedCache();
  DerivedCache(const DerivedCache&) = delete;
  DerivedCache& operator=(const DerivedCache&) = delete;
  // The builds move with the cache (a session returned by value); the moved-from cache is empty.
  DerivedCache(DerivedCache&& other) noexcept = default;
  DerivedCache& operator=(DerivedCache&&) = delete;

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
  // InputError when there is no such mesh. While a NoWaiting is alive, a field whose background
  // build is under way is not waited for: NotReady is thrown (one with no build under way is
  // built here, as without it).
  const scene::DistanceField& distanceField(const document::Document& doc,
                                            const document::Id& meshId);
  // Starts building the distance field of every scene mesh of `doc` that has none and none under
  // way, each on a thread of its own, so that the first stroke that needs one finds it built (or
  // waits for the build under way). The fields are those distanceField() would build; only the
  // threads touch them until distanceField() takes them. Returns how many builds it started.
  std::size_t prefetchDistanceFields(const document::Document& doc);
  // While one is alive, distanceField() does not wait (a live preview on the drawing thread).
  class NoWaiting {
   public:
    explicit NoWaiting(DerivedCache& cache) : cache_(cache), before_(cache.wait_) {
      cache.wait_ = false;
    }
    ~NoWaiting() { cache_.wait_ = before_; }
    NoWaiting(const NoWaiting&) = delete;
    NoWaiting& operator=(const NoWaiting&) = delete;

   private:
    DerivedCache& cache_;
    bool before_;
  };

  // The scene meshes whose distance field is being built in the background and is not ready.
  std::vector<document::Id> fieldsInProgress() const;
  // A background build of a distance field: its mesh (id and source, as in the document) and its
  // progress, which other threads may read while the build runs (and after this cache changes).
  struct FieldBuild {
    document::Id meshId;
    std::string source;
    std::shared_ptr<const Progress> progress;
  };
  // The background builds not yet taken by distanceField(), ready or not, in key order.
  std::vector<FieldBuild> fieldBuilds() const;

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
    std::string source;
    std::shared_ptr<Progress> progress;
  };
  // Drops a pending build (an edit removed its mesh): cancelled, and kept in retired_ until it
  // ends (a future of std::async waits for its thread when destroyed), then forgotten.
  void retire(Pending pending);

  std::map<std::string, Entry> entries_;
  std::map<std::string, Pending> pending_;  // background builds, by the key of their entry
  std::vector<PendingField> retired_;
  bool wait_ = true;  // distanceField() waits for (or builds) a field not built yet
  std::map<std::string, view::Camera> contourCamera_;  // the camera of each contour entry
  CacheStats stats_;
};

// The visible layers above `baseLayer`, bottom first (throws InputError when it is unknown).
std::vector<std::string> layersAbove(const document::Document& doc, const std::string& baseLayer);

// The layers from the bottom up to and including `baseLayer` (throws InputError when unknown).
std::vector<std::string> layersUpTo(const document::Document& doc, const std::string& baseLayer);

}  // namespace skein::cache
