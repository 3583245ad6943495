#include "skein/cache/derived_cache.h"

#include "skein/error.h"
#include "skein/scene/background.h"
#include "skein/scene/silhouette.h"

#include <chrono>
#include <memory>
#include <stdexcept>
#include <utility>

namespace skein::cache {
namespace {

// A surface or volume of the document as a mesh for ray queries; nullptr when it has none.
std::shared_ptr<const mesh::TriangleMesh> asMesh(const std::vector<Vec3>& vertices,
                                                 const std::vector<Vec3i>& triangles) {
  if (vertices.empty() || triangles.empty()) {
    return nullptr;
  }
  auto m = std::make_shared<mesh::TriangleMesh>();
  m->vertices = vertices;
  m->triangles = triangles;
  return m;
}

// The meshes of `layers`: scene meshes, then (with `sketched`) the surfaces and volumes sketched
// there, layer by layer in document order.
std::vector<std::shared_ptr<const mesh::TriangleMesh>> layerMeshes(
    const document::Document& doc, const std::vector<std::string>& layers, bool sketched) {
  std::vector<std::shared_ptr<const mesh::TriangleMesh>> out;
  for (const std::string& name : layers) {
    const document::Layer& l = doc.layer(name);
    for (const document::SceneMesh& m : l.meshes) {
      out.push_back(m.mesh);
    }
    if (!sketched) {
      continue;
    }
    for (const document::Surface& s : l.surfaces) {
      if (auto m = asMesh(s.vertices, s.triangles)) {
        out.push_back(std::move(m));
      }
    }
    for (const document::Volume& v : l.volumes) {
      if (auto m = asMesh(v.vertices, v.triangles)) {
        out.push_back(std::move(m));
      }
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> layersAbove(const document::Document& doc, const std::string& baseLayer) {
  std::vector<std::string> out;
  for (std::size_t i = doc.layerIndex(baseLayer) + 1; i < doc.layers.size(); ++i) {
    if (doc.layers[i].visible) {
      out.push_back(doc.layers[i].name);
    }
  }
  return out;
}

std::vector<std::string> layersUpTo(const document::Document& doc, const std::string& baseLayer) {
  const std::size_t last = doc.layerIndex(baseLayer);
  std::vector<std::string> out;
  for (std::size_t i = 0; i <= last; ++i) {
    out.push_back(doc.layers[i].name);
  }
  return out;
}

void DerivedCache::checkType(const std::string& key, std::type_index stored,
                             std::type_index wanted) {
  if (stored != wanted) {
    throw std::logic_error("DerivedCache: key '" + key + "' holds a " + stored.name() + ", not a " +
                           wanted.name());
  }
}

const scene::RayScene& DerivedCache::layerScene(const document::Document& doc,
                                                const LayerSceneSpec& spec) {
  const std::vector<std::string> layers = layersUpTo(doc, spec.baseLayer);
  const std::string key = std::string("cache.layer_scene:") +
                          (spec.sketchedGeometry ? "all:" : "meshes:") + spec.baseLayer;
  const std::function<scene::RayScene()> build = [&doc, &layers, &spec] {
    scene::RayScene rays;
    for (auto& m : layerMeshes(doc, layers, spec.sketchedGeometry)) {
      rays.add(std::move(m));
    }
    return rays;
  };
  return require<scene::RayScene>(key, Dependencies{layers, false, false, {}}, build);
}

const scene::RayScene& DerivedCache::aboveScene(const document::Document& doc,
                                                const std::string& baseLayer) {
  const std::vector<std::string> layers = layersAbove(doc, baseLayer);
  // Visibility is not an edit that invalidates: the key names the visible layers.
  std::string key = "cache.above_scene:" + baseLayer;
  for (const std::string& name : layers) {
    key += ":" + name;
  }
  std::vector<std::string> all;
  for (std::size_t i = doc.layerIndex(baseLayer) + 1; i < doc.layers.size(); ++i) {
    all.push_back(doc.layers[i].name);
  }
  const std::function<scene::RayScene()> build = [&doc, &layers] {
    scene::RayScene rays;
    for (auto& m : layerMeshes(doc, layers, true)) {
      rays.add(std::move(m));
    }
    return rays;
  };
  return require<scene::RayScene>(key, Dependencies{all, false, false, {}}, build);
}

const std::vector<Polyline3>& DerivedCache::occludingContours(const document::Document& doc,
                                                              const std::string& baseLayer,
                                                              const view::Camera& camera) {
  const std::vector<std::string> layers = layersUpTo(doc, baseLayer);
  const std::function<std::vector<Polyline3>()> build = [&doc, &layers, &camera] {
    std::vector<Polyline3> out;
    for (const auto& m : layerMeshes(doc, layers, true)) {
      std::vector<Polyline3> c = scene::occludingContours(*m, camera);
      out.insert(out.end(), std::make_move_iterator(c.begin()), std::make_move_iterator(c.end()));
    }
    return out;
  };
  // One value per base layer, for the camera it was computed for: a preview camera that is not
  // the session's replaces it.
  const std::string key = "cache.contours:" + baseLayer;
  if (auto it = contourCamera_.find(key); it != contourCamera_.end() && !(it->second == camera)) {
    if (entries_.erase(key) != 0) {
      ++stats_.invalidated;
    }
  }
  contourCamera_[key] = camera;
  return require<std::vector<Polyline3>>(key, Dependencies{layers, true, false, {}}, build);
}

const scene::DistanceField& DerivedCache::distanceField(const document::Document& doc,
                                                        const document::Id& meshId) {
  const document::SceneMesh* found = nullptr;
  for (const document::Layer& l : doc.layers) {
    for (const document::SceneMesh& m : l.meshes) {
      if (m.id == meshId) {
        found = &m;
      }
    }
  }
  if (found == nullptr) {
    throw InputError("distance field: no scene mesh with id '" + meshId + "'");
  }
  const std::string key = "cache.distance_field:" + meshId;
  const Dependencies deps{{}, false, false, {meshId}};
  if (const auto p = pending_.find(key); p != pending_.end() && !entries_.contains(key)) {
    if (!wait_ && p->second.field.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      throw NotReady("the distance field of " + found->source + " is still being built");
    }
    // Built in the background: waited for, and kept as the build made it.
    std::shared_ptr<const void> built = p->second.field.get();
    pending_.erase(p);
    entries_.insert_or_assign(
        key, Entry{std::move(built), std::type_index(typeid(scene::DistanceField)), deps});
    ++stats_.computed;
    ++stats_.prefetched;
  }
  const std::function<scene::DistanceField()> build = [found] {
    return scene::DistanceField(*found->mesh);
  };
  return require<scene::DistanceField>(key, deps, build);
}

std::size_t DerivedCache::prefetchDistanceFields(const document::Document& doc) {
  std::erase_if(retired_, [](const PendingField& f) {
    return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  });
  std::size_t started = 0;
  for (const document::Layer& l : doc.layers) {
    for (const document::SceneMesh& m : l.meshes) {
      const std::string key = "cache.distance_field:" + m.id;
      if (!m.mesh || entries_.contains(key) || pending_.contains(key)) {
        continue;
      }
      // The thread holds the mesh (immutable, shared) and its progress, nothing of the document.
      std::shared_ptr<const mesh::TriangleMesh> mesh = m.mesh;
      auto progress = std::make_shared<Progress>();
      pending_[key] = {std::async(std::launch::async,
                                  [mesh, progress] {
                                    std::shared_ptr<scene::DistanceField> field;
                                    scene::runLeavingOneCore([&] {
                                      field = std::make_shared<scene::DistanceField>(
                                          *mesh, scene::DistanceFieldOptions{}, progress.get());
                                    });
                                    return field;
                                  })
                           .share(),
                       m.id, m.source, progress};
      ++started;
    }
  }
  return started;
}

std::vector<document::Id> DerivedCache::fieldsInProgress() const {
  std::vector<document::Id> out;
  for (const auto& [key, p] : pending_) {
    if (p.field.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      out.push_back(p.meshId);
    }
  }
  return out;
}

std::vector<DerivedCache::FieldBuild> DerivedCache::fieldBuilds() const {
  std::vector<FieldBuild> out;
  for (const auto& [key, p] : pending_) {
    out.push_back({p.meshId, p.source, p.progress});
  }
  return out;
}

void DerivedCache::retire(Pending pending) {
  pending.progress->cancel();
  retired_.push_back(std::move(pending.field));
}

DerivedCache::~DerivedCache() {
  for (auto& [key, p] : pending_) {
    p.progress->cancel();
  }
  // The futures' destructors wait for their threads, which stop at their next check.
}

void DerivedCache::invalidate(const DocumentChange& change) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (change.items.contains(it->second.meshId)) {
      retire(std::move(it->second));
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
  for (auto it = entries_.begin(); it != entries_.end();) {
    const Dependencies& deps = it->second.deps;
    bool drop = change.layerList && !deps.layers.empty();
    for (const std::string& l : deps.layers) {
      drop = drop || change.geometryLayers.contains(l) ||
             (deps.curves && change.curveLayers.contains(l));
    }
    for (const document::Id& id : deps.items) {
      drop = drop || change.items.contains(id);
    }
    if (drop) {
      ++stats_.invalidated;
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
}

void DerivedCache::invalidateCamera() {
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (it->second.deps.camera) {
      ++stats_.invalidated;
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
}

void DerivedCache::clear() {
  stats_.invalidated += entries_.size();
  entries_.clear();
  for (auto& [key, p] : pending_) {
    retire(std::move(p));
  }
  pending_.clear();
}

}  // namespace skein::cache
