#include "skein/tools/skip/skip_scene.h"

#include "skein/scene/level_set_ray.h"
#include "skein/tools/tool_context.h"

#include <algorithm>
#include <limits>

namespace skein::tools::skip {

double SkipScene::unitScale() const {
  if (workspace.empty()) {
    return 1.0;
  }
  const double side = (workspace.max - workspace.min).maxCoeff();
  return side > 0.0 ? side : 1.0;
}

double SkipScene::voxelSize() const {
  double v = 0.0;
  for (const scene::DistanceField* f : fields) {
    v = v == 0.0 ? f->voxelSize() : std::min(v, f->voxelSize());
  }
  return v;
}

double SkipScene::distance(const Vec3& p) const {
  return scene::bandedDistance(fields, rays, p);
}

Vec3 SkipScene::gradient(const Vec3& p) const {
  // The nearest in-band field's gradient, else the direction from the exact closest point.
  const scene::DistanceField* nearest = nullptr;
  double best = std::numeric_limits<double>::max();
  for (const scene::DistanceField* f : fields) {
    const double d = f->distance(p);
    if (d < f->bandWidth() && d < best) {
      best = d;
      nearest = f;
    }
  }
  if (nearest != nullptr) {
    const Vec3 g = nearest->gradient(p);
    const double n = g.norm();
    if (n > 1e-12) {
      return g / n;
    }
  }
  if (rays != nullptr) {
    if (const auto closest = rays->closestPoint(p); closest && closest->distance > 1e-12) {
      return (p - closest->point) / closest->distance;
    }
  }
  return Vec3::Zero();
}

std::function<double(const Vec3&)> SkipScene::distanceFunction() const {
  return [this](const Vec3& p) { return distance(p); };
}

SkipScene skipScene(const ToolContext& context) {
  SkipScene out;
  out.rays = &context.scene;
  for (const document::Layer& layer : context.document.layers) {
    for (const document::SceneMesh& m : layer.meshes) {
      out.fields.push_back(&context.cache.distanceField(context.document, m.id));
    }
  }
  out.workspace = context.scene.bounds();
  return out;
}

}  // namespace skein::tools::skip
